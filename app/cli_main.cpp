// swaylab-cli: the headless interface (contract: shared architecture.md). Exit 0 on success, 2 on bad
// usage, 1 on a failure explained in one line on stderr.
//
// This program is deliberately lean: it links the analysis core and the file readers only, so that
// `analyze`, the command run over thousands of files, starts in about a millisecond instead of the
// ~25 ms it takes to load Qt, HDF5 and their dependencies. Every other command (and `analyze` of an
// HDF5 input) is handed, with the same arguments, to swaylab-cli-full beside this program.
#include <sys/stat.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "cli_analyze.h"
#include "cli_args.h"
#include "cli_common.h"
#include "swaylab/core/process_tuning.h"
#include "swaylab/core/version.h"
#include "swaylab/devices/reader.h"

namespace {

// `analyze` stays here unless its options need the HDF5 readers (APDM IMU files, trial files); an
// HDF5 input is recognised from the first block read for the analysis (no separate look at every
// input before it), and then the command goes to swaylab-cli-full (NeedsFullCli).
bool analyzeHere(const std::vector<std::string>& rest) {
    for (std::size_t i = 0; i < rest.size(); ++i) {
        const std::string& a = rest[i];
        if (a == "--imu-axes" || a == "--imu-sensor" || a.rfind("--imu-axes=", 0) == 0 ||
            a.rfind("--imu-sensor=", 0) == 0)
            return false;
        if ((a == "--format" && i + 1 < rest.size() && rest[i + 1] == "h5") || a == "--format=h5")
            return false;
    }
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    if (const int rc = swaylab::cli::helpOrVersion(args); rc >= 0) return rc;
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (args[0] != "analyze" || !analyzeHere(rest))
        return swaylab::cli::execSibling(SWAYLAB_FULL_CLI_EXE, argc, argv);
    swaylab::tuneHeapForShortRun();
    swaylab::registerReader(
        {"h5",
         "HDF5 (read by swaylab-cli-full)",
         [](const std::string&, const std::string& head) { return swaylab::looksHdf5(head); },
         [](const std::string& path, const swaylab::ReadOptions&) -> swaylab::Recording {
             // The full program reads the file again: a pipe's first block is gone.
             struct stat st {};
             if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode))
                 throw swaylab::ReadError(path, "offset 0",
                                          "HDF5 from a pipe or device: expected an HDF5 file");
             throw swaylab::cli::NeedsFullCli{path};
         },
         {}});
    try {
        return swaylab::cli::runReportingErrors([&] { return swaylab::cli::cmdAnalyze(rest); });
    } catch (const swaylab::cli::NeedsFullCli&) {
        return swaylab::cli::execSibling(SWAYLAB_FULL_CLI_EXE, argc, argv);
    }
}
