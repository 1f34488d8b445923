// swaylab-cli: the headless interface (contract: shared architecture.md). Exit 0 on success, 2 on bad
// usage, 1 on a failure explained in one line on stderr. Wiring only: each command is in
// cli_commands.cpp, cli_analyze.cpp or cli_report.cpp.
#include <QCoreApplication>
#include <QGuiApplication>
#include <csignal>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli_analyze.h"
#include "cli_commands.h"
#include "cli_common.h"
#include "swaylab/storage/registry.h"
#include "swaylab/storage/trial_file.h"

namespace {

using Command = int (*)(const std::vector<std::string>&);
struct Entry {
    const char* name;
    Command run;
};
constexpr Entry kCommands[] = {
    {"simulate", swaylab::cli::cmdSimulate}, {"analyze", swaylab::cli::cmdAnalyze},
    {"convert", swaylab::cli::cmdConvert},   {"demo", swaylab::cli::cmdDemo},
    {"patients", swaylab::cli::cmdPatients}, {"import", swaylab::cli::cmdImport},
    {"trials", swaylab::cli::cmdTrials},     {"record", swaylab::cli::cmdRecord},
    {"batch", swaylab::cli::cmdBatch},       {"report", swaylab::cli::cmdReport},
    {"measures", swaylab::cli::cmdMeasures}, {"devices", swaylab::cli::cmdDevices},
    {"study", swaylab::cli::cmdStudy},
};

}  // namespace

int main(int argc, char** argv) {
    // A file-size limit (ulimit -f) is a write error like a full disk: the write fails with EFBIG,
    // the command says so, removes its temporaries and exits 1, instead of dying from SIGXFSZ.
    std::signal(SIGXFSZ, SIG_IGN);
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (const int rc = swaylab::cli::helpOrVersion(args); rc >= 0) return rc;
    const std::string& cmd = args[0];
    // The report draws text and plots into a PDF: Qt Gui, on the offscreen platform unless the
    // caller chose one. Every other command needs Qt Core only.
    std::unique_ptr<QCoreApplication> app;
    if (cmd == "report") {
        if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
        app = std::make_unique<QGuiApplication>(argc, argv);
    } else {
        app = std::make_unique<QCoreApplication>(argc, argv);
    }
    swaylab::registerStorageReaders();
    swaylab::quietRegistryDriverWarnings();
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    for (const Entry& e : kCommands)
        if (cmd == e.name) return swaylab::cli::runReportingErrors([&] { return e.run(rest); });
    std::fprintf(stderr, "swaylab-cli: unknown %s '%s' (see swaylab-cli --help)\n",
                 cmd.rfind("--", 0) == 0 ? "option" : "command", swaylab::cli::printable(cmd).c_str());
    return 2;
}
