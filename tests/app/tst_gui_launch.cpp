// The workstation's launch options, as another program (a hospital system, a script) uses them:
// `swaylab --study DIR --patient MRN --demo --protocol romberg,limits-of-stability --quit-when-done`
// runs the listed protocols unattended on the simulator, in order, in one window, and exits 0 once
// the last trial is stored; an unknown patient or protocol is exit 2 with the reason, no dialog.
#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

namespace {
struct Run {
    int code = -1;
    QString out, err;
};
Run run(const QString& program, const QStringList& args, int timeoutMs = 240000) {
    QProcess p;
    p.start(program, args);
    Run r;
    if (!p.waitForFinished(timeoutMs)) {
        p.kill();
        p.waitForFinished();
        r.err = "timed out";
        return r;
    }
    r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}
}  // namespace

class TestGuiLaunch : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString study_;

  private slots:
    void initTestCase() {
        study_ = dir_.filePath("study");
        const Run add =
            run(SWAYLAB_CLI, {"patients", "--study", study_, "add", "--name", "Maria Rossi", "--height-cm",
                              "165", "--mass-kg", "62", "--birth-date", "1950-03-12", "--mrn", "MR-1"});
        QCOMPARE(add.code, 0);
    }
    void unattendedBatteryStoresEveryProtocol() {
        // 20 times faster than real time: 2 × 30 s of Romberg and 90 s of LOS in seconds.
        const Run r =
            run(SWAYLAB_GUI, {"--study", study_, "--patient", "MR-1", "--demo", "--demo-speed", "20",
                              "--protocol", "romberg,limits-of-stability", "--quit-when-done"});
        QVERIFY2(r.code == 0, qPrintable(r.err + r.out));
        QVERIFY2(r.out.contains("swaylab: 3 trial(s) stored"), qPrintable(r.out));
        const Run t = run(SWAYLAB_CLI, {"trials", "--study", study_, "--json"});
        QCOMPARE(t.code, 0);
        const QJsonArray trials = QJsonDocument::fromJson(t.out.toUtf8()).array();
        QStringList seen;
        for (const QJsonValue& v : trials) {
            const QJsonObject o = v.toObject();
            QCOMPARE(o["status"].toString(), QString("complete"));
            seen << o["protocol"].toString() + "/" + o["condition"].toString();
        }
        seen.sort();
        QCOMPARE(seen, QStringList({"limits-of-stability/los", "romberg/ec-firm", "romberg/eo-firm"}));
        // The visit's report: a titled section per condition and the LOS results.
        const QString pdf = dir_.filePath("visit.pdf");
        const Run rep = run(SWAYLAB_CLI, {"report", "--study", study_, "--patient", "MR-1", "--out", pdf});
        QVERIFY2(rep.code == 0, qPrintable(rep.err));
        QProcess text;
        text.start("pdftotext", {"-layout", pdf, "-"});
        QVERIFY(text.waitForFinished(30000));
        const QString s = QString::fromUtf8(text.readAllStandardOutput());
        for (const char* want :
             {"Eyes open, firm surface", "Eyes closed, firm surface", "Limits of stability, trial 1",
              "Reaction time", "Movement", "Endpoint", "Maximum", "Directional", "Composite"})
            QVERIFY2(s.contains(want), want);
    }
    // --version prints the version the command line prints; --review opens a stored trial, and for
    // a trial the study does not have it says so, naming it (the window opens all the same).
    void versionAndReviewOptions() {
        const Run gui = run(SWAYLAB_GUI, {"--version"}, 30000), cli = run(SWAYLAB_CLI, {"--version"});
        QCOMPARE(gui.code, 0);
        const QString version = cli.out.trimmed().section(' ', -1);
        QVERIFY2(!version.isEmpty() && gui.out.trimmed().endsWith(" " + version),
                 qPrintable(gui.out + cli.out));
        // A trial of its own in the study (this function runs alone as well).
        const QString file = dir_.filePath("review.h5");
        QCOMPARE(run(SWAYLAB_CLI, {"simulate", "--out", file, "--duration", "10"}).code, 0);
        const Run imported = run(SWAYLAB_CLI, {"import", "--study", study_, "--patient", "MR-1", file});
        QCOMPARE(imported.code, 0);
        const QString uuid = imported.out.trimmed();
        // The window runs until closed: closed once it has said what is awaited, or after `wait` ms.
        auto reviewing = [&](const QString& trial, const QString& awaited, int wait) {
            QProcess p;
            p.start(SWAYLAB_GUI, {"--study", study_, "--review", trial});
            p.waitForStarted();
            QString err;
            QElapsedTimer clock;
            clock.start();
            while (clock.elapsed() < wait && (awaited.isEmpty() || !err.contains(awaited))) {
                p.waitForReadyRead(200);
                err += QString::fromUtf8(p.readAllStandardError());
            }
            const bool running = p.state() == QProcess::Running;
            p.terminate();
            p.waitForFinished(10000);
            return std::make_pair(running, err + QString::fromUtf8(p.readAllStandardError()));
        };
        const auto [ranKnown, errKnown] = reviewing(uuid, {}, 4000);
        QVERIFY(ranKnown);
        QVERIFY2(!errKnown.contains("no trial"), qPrintable(errKnown));
        const QString missing = "00000000-0000-4000-8000-000000000000";
        const QString said = "swaylab: no trial " + missing + " in " + study_;
        const auto [ranMissing, errMissing] = reviewing(missing, said, 60000);
        QVERIFY(ranMissing);
        QVERIFY2(errMissing.contains(said), qPrintable(errMissing));
    }
    void badLaunchesAreRefusedWithoutADialog() {
        const Run patient = run(
            SWAYLAB_GUI,
            {"--study", study_, "--patient", "NOPE", "--demo", "--protocol", "romberg", "--quit-when-done"},
            30000);
        QCOMPARE(patient.code, 2);
        QVERIFY2(patient.err.contains("no patient with MRN or id NOPE"), qPrintable(patient.err));
        const Run protocol =
            run(SWAYLAB_GUI,
                {"--study", study_, "--patient", "MR-1", "--protocol", "bogus", "--quit-when-done"}, 30000);
        QCOMPARE(protocol.code, 2);
        QVERIFY2(protocol.err.contains("no protocol or battery \"bogus\""), qPrintable(protocol.err));
        QVERIFY2(protocol.err.contains("fall-risk"), qPrintable(protocol.err));  // the known ones named
    }
};

QTEST_GUILESS_MAIN(TestGuiLaunch)
#include "tst_gui_launch.moc"
