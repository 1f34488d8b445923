// swaylab: the workstation GUI. Wiring only.
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QIcon>
#include <QSettings>
#include <QTimer>
#include <csignal>
#include <cstdio>

#include "swaylab/core/version.h"
#include "swaylab/storage/registry.h"
#include "swaylab/ui/application.h"
#include "swaylab/ui/device_chooser.h"
#include "swaylab/ui/first_run_dialog.h"
#include "swaylab/ui/main_window.h"
#include "swaylab/ui/protocol.h"
#include "swaylab/ui/protocol_panel.h"

int main(int argc, char** argv) {
    std::signal(SIGXFSZ, SIG_IGN);  // a file-size limit fails the write (EFBIG), said, nothing lost
    swaylab::Application app(argc, argv);
    swaylab::quietRegistryDriverWarnings();
    QApplication::setApplicationName("SwayLab");
    QApplication::setOrganizationName("SwayLab");
    QApplication::setApplicationVersion(swaylab::softwareVersion());
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/swaylab.svg")));
    QApplication::setDesktopFileName("swaylab");
    QCommandLineParser parser;
    parser.setApplicationDescription("SwayLab posturography workstation");
    parser.addHelpOption();
    parser.addVersionOption();
    QCommandLineOption studyOpt("study", "Open the study in DIR (created when missing).", "DIR");
    QCommandLineOption demoOpt("demo",
                               "Start the simulated devices at once (demo); with --protocol, each "
                               "trial starts by itself.");
    QCommandLineOption patientOpt("patient",
                                  "Select the patient with this MRN or id (e.g. when launched "
                                  "from the hospital system).",
                                  "MRN");
    QCommandLineOption protocolOpt("protocol",
                                   "Run these protocols for the patient, one after another: a "
                                   "protocol (quiet-stance, romberg, mctsib, tandem, single-leg, "
                                   "limits-of-stability), a battery (fall-risk, balance-assessment) "
                                   "or a comma list of them.",
                                   "ID[,ID...]");
    QCommandLineOption quitOpt("quit-when-done",
                               "With --protocol: quit when the last trial is stored; exit status 0 "
                               "when every protocol ran to its end, 1 otherwise.");
    QCommandLineOption speedOpt("demo-speed",
                                "The simulated subject runs N times faster than real time "
                                "(demonstrations; default 1).",
                                "N", "1");
    QCommandLineOption reviewOpt("review", "Open this trial (UUID) on the review screen.", "UUID");
    parser.addOption(reviewOpt);
    parser.addOption(studyOpt);
    parser.addOption(demoOpt);
    parser.addOption(patientOpt);
    parser.addOption(protocolOpt);
    parser.addOption(quitOpt);
    parser.addOption(speedOpt);
    parser.process(app);
    bool speedOk = false;
    const double speed = parser.value(speedOpt).toDouble(&speedOk);
    if (!speedOk || !(speed > 0 && speed <= 100)) {
        std::fprintf(stderr, "swaylab: --demo-speed %s: a number from 0 to 100 expected\n",
                     qPrintable(parser.value(speedOpt)));
        return 2;
    }
    if (parser.isSet(quitOpt) && !parser.isSet(protocolOpt)) {
        std::fprintf(stderr, "swaylab: --quit-when-done needs --protocol\n");
        return 2;
    }
    swaylab::installLanguage(QSettings().value("language").toString());
    // --study DIR, else the last study, else the first-run dialog.
    QString study = parser.value(studyOpt);
    if (study.isEmpty()) {
        const QString last = QSettings().value("lastStudy").toString();
        if (!last.isEmpty() && QFileInfo::exists(QDir(last).filePath("study.sqlite"))) study = last;
    }
    if (study.isEmpty()) {
        swaylab::FirstRunDialog d;
        if (d.exec() != QDialog::Accepted) return 0;
        study = d.studyDir();
    }
    swaylab::MainWindow w(study);
    w.setDemoSpeed(speed);
    if (!w.study() && parser.isSet(quitOpt)) return 1;  // said in a message box
    const bool unattended = parser.isSet(quitOpt);
    if (parser.isSet(patientOpt) && !w.selectPatient(parser.value(patientOpt))) {
        std::fprintf(stderr, "swaylab: no patient with MRN or id %s in %s\n",
                     qPrintable(parser.value(patientOpt)), qPrintable(study));
        if (unattended || parser.isSet(protocolOpt)) return 2;
    }
    if (parser.isSet(protocolOpt)) {
        QString error;
        const QStringList ids =
            swaylab::expandProtocolList(parser.value(protocolOpt), w.protocolPanel()->protocols(),
                                        w.protocolPanel()->batteries(), &error);
        if (ids.isEmpty()) {
            std::fprintf(stderr, "swaylab: --protocol: %s\n", qPrintable(error));
            return 2;
        }
    }
    w.show();
    if (parser.isSet(reviewOpt) && !w.reviewTrial(parser.value(reviewOpt)))
        qWarning("swaylab: no trial %s in %s", qPrintable(parser.value(reviewOpt)), qPrintable(study));
    if (parser.isSet(protocolOpt)) {
        swaylab::GuidedOptions opt;
        if (parser.isSet(demoOpt)) {  // unattended on the simulator: every trial starts and goes on by itself
            w.deviceChooser()->setCurrentIndex(w.deviceChooser()->findData(QStringLiteral("sim")));
            opt.auto_start = opt.auto_continue = true;
        }
        int exitCode = 0;
        if (unattended)
            QObject::connect(&w, &swaylab::MainWindow::batteryFinished, &app, [&](int stored, bool complete) {
                std::printf("swaylab: %d trial(s) stored%s\n", stored,
                            complete ? "" : "; the run ended early");
                std::fflush(stdout);
                exitCode = complete ? 0 : 1;
                QTimer::singleShot(0, &app, [&] { app.exit(exitCode); });
            });
        if (!w.startProtocol(parser.value(protocolOpt), opt)) return unattended ? 1 : app.exec();
    } else if (parser.isSet(demoOpt)) {
        w.startSimulator();
    }
    return app.exec();
}
