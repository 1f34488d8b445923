// swaylab: the workstation GUI. Wiring only.
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QSettings>

#include "swaylab/core/process_tuning.h"
#include "swaylab/core/version.h"
#include "swaylab/ui/main_window.h"

int main(int argc, char** argv) {
    swaylab::tuneAllocatorForAnalysis();
    QApplication app(argc, argv);
    QApplication::setApplicationName("SwayLab");
    QApplication::setOrganizationName("SwayLab");
    QApplication::setApplicationVersion(swaylab::kVersion);
    QCommandLineParser parser;
    parser.setApplicationDescription("SwayLab posturography workstation");
    parser.addHelpOption();
    parser.addVersionOption();
    QCommandLineOption studyOpt("study", "Open the study in DIR.", "DIR");
    QCommandLineOption demoOpt("demo", "Start the simulated devices at once (demo).");
    parser.addOption(studyOpt);
    parser.addOption(demoOpt);
    parser.process(app);
    QSettings settings;
    QString study = parser.value(studyOpt);
    if (study.isEmpty()) study = settings.value("lastStudy").toString();
    if (!study.isEmpty()) settings.setValue("lastStudy", QDir(study).absolutePath());
    swaylab::MainWindow w(study);
    w.show();
    if (parser.isSet(demoOpt)) w.startSimulator();
    return app.exec();
}
