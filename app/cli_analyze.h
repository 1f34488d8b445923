#pragma once
#include <string>
#include <vector>

namespace swaylab::cli {
/// `swaylab-cli analyze` (cli_analyze.cpp).
int cmdAnalyze(const std::vector<std::string>& args);
/// `swaylab-cli measures`: the measure catalog (core/measure_catalog.h).
int cmdMeasures(const std::vector<std::string>& args);
/// `swaylab-cli report` (cli_report.cpp): needs a QGuiApplication.
int cmdReport(const std::vector<std::string>& args);
}  // namespace swaylab::cli
