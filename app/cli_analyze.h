#pragma once
#include <string>
#include <vector>

namespace swaylab::cli {
/// `swaylab-cli analyze` (Qt-free; see cli_analyze.cpp).
int cmdAnalyze(const std::vector<std::string>& args);

/// Thrown (not a std::exception) by cmdAnalyze when an input needs a reader this program lacks
/// (HDF5, in the lean swaylab-cli): nothing has been printed, and the caller hands the whole command
/// to swaylab-cli-full.
struct NeedsFullCli {
    std::string input;
};
}  // namespace swaylab::cli
