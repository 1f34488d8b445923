// swaylab: the workstation GUI. Wiring only.
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QIcon>
#include <QSettings>

#include "swaylab/core/version.h"
#include "swaylab/ui/first_run_dialog.h"
#include "swaylab/ui/main_window.h"

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setApplicationName("SwayLab");
    QApplication::setOrganizationName("SwayLab");
    QApplication::setApplicationVersion(swaylab::kVersion);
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
                                   "Start this protocol for the patient (quiet-stance, romberg, "
                                   "mctsib, tandem, single-leg, limits-of-stability).",
                                   "ID");
    QCommandLineOption reviewOpt("review", "Open this trial (UUID) on the review screen.", "UUID");
    parser.addOption(reviewOpt);
    parser.addOption(studyOpt);
    parser.addOption(demoOpt);
    parser.addOption(patientOpt);
    parser.addOption(protocolOpt);
    parser.process(app);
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
    w.show();
    if (parser.isSet(patientOpt) && !w.selectPatient(parser.value(patientOpt)))
        qWarning("swaylab: no patient with MRN or id %s in %s", qPrintable(parser.value(patientOpt)),
                 qPrintable(study));
    if (parser.isSet(reviewOpt) && !w.reviewTrial(parser.value(reviewOpt)))
        qWarning("swaylab: no trial %s in %s", qPrintable(parser.value(reviewOpt)), qPrintable(study));
    if (parser.isSet(protocolOpt)) {
        swaylab::GuidedOptions opt;
        opt.auto_start = parser.isSet(demoOpt);
        w.startProtocol(parser.value(protocolOpt), opt);
    } else if (parser.isSet(demoOpt)) {
        w.startSimulator();
    }
    return app.exec();
}
