#pragma once
// What the swaylab-cli commands share: option tables, help texts, option → settings.
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <QString>

#include "cli_args.h"
#include "swaylab/core/analysis.h"
#include "swaylab/devices/reader.h"

namespace swaylab::cli {

bool wantsHelp(const std::vector<std::string>& a);
std::vector<OptionSpec> readerOptions();
std::vector<OptionSpec> subjectOptions();
/// --com-estimators all|default: every COM estimator's measures (com_<method>.*) or only com.*.
std::vector<OptionSpec> scopeOptions();
std::vector<OptionSpec> conventionOptions();
template <class... V>
std::vector<OptionSpec> join(V... vs) {
    std::vector<OptionSpec> out;
    (out.insert(out.end(), vs.begin(), vs.end()), ...);
    return out;
}

/// `swaylab-cli --help`.
extern const char* const kMainHelp;
/// No command, help or --version: prints what is asked and returns the exit status; otherwise
/// returns -1 (a command to run).
int helpOrVersion(const std::vector<std::string>& args);
/// Runs a command: a UsageError is reported as exit 2, any other exception as exit 1, each as one
/// line on stderr.
int runReportingErrors(const std::function<int()>& command);
extern const char* const kConventionHelp;
extern const char* const kReaderHelp;
extern const char* const kImuFileHelp;

ReadOptions readOptionsFrom(const Parsed& p);
/// --imu FILE and --imu-offset S: a trunk IMU recorded apart from the plate.
std::vector<OptionSpec> imuFileOptions();
/// UsageError for --imu-offset without --imu, or --imu with other than one input.
void checkImuFileOptions(const Parsed& p, const std::string& command, std::size_t inputs);
/// With --imu, reads that IMU recording (the IMU input options apply to it, the others to `in`) and
/// attaches it to `rec` (devices/clock.h: by the two clocks, --imu-offset, or the first samples).
void attachImuFrom(const Parsed& p, Recording& rec, const std::string& in, const ReadOptions& ro);
AnalysisOptions analysisOptionsFrom(const Parsed& p);
std::string fmtValue(const Measure& m);
/// The plain-text table of `analyze` without --json.
/// The measures as a table; with `featureNames` (core/feature_names.h) also under those names.
std::string tableText(const std::string& input, const TrialResult& r, const std::string& featureNames = {});

/// Text from a file, a file name or a study, made safe for a terminal: every control byte (escape
/// sequences, tabs, line breaks, bells) becomes '?', so that it can neither drive the terminal nor
/// break a one-line message or a tab-separated listing.
std::string printable(std::string_view text);
inline std::string printable(const char* text) {
    return printable(std::string_view(text));
}
inline std::string printable(const std::string& text) {
    return printable(std::string_view(text));
}
inline std::string printable(const QString& text) {
    return printable(text.toUtf8().toStdString());
}

}  // namespace swaylab::cli
