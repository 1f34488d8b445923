// A child `swaylab-cli record` is killed with SIGKILL at seeded random moments; every time the study
// opens, passes SQLite's integrity check, and holds a `recovered` trial ending within 1 s of the kill.
#include <signal.h>

#include <QElapsedTimer>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <random>

#include "swaylab/storage/study.h"

using namespace swaylab;

class TestCrashRecovery : public QObject {
    Q_OBJECT
  private slots:
    void sigkillAtRandomMoments() {
        QTemporaryDir dir;
        const QString study = dir.filePath("study");
        qint64 pid = 0;
        {
            Study s(study);
            Patient p;
            p.name = "Crash Test";
            p.height_cm = 172;
            p.mass_kg = 68;
            pid = s.addPatient(p);
        }
        std::mt19937 rng(20261213);  // seeded: the same kill times on every run
        std::uniform_real_distribution<double> when(0.3, 2.5);
        double worst = 0;
        for (int run = 0; run < 20; ++run) {
            QProcess child;
            child.start(SWAYLAB_CLI,
                        {"record", "--study", study, "--patient", QString::number(pid), "--protocol",
                         "quiet-stance", "--duration", "5", "--seed", QString::number(run + 1)});
            QVERIFY(child.waitForStarted());
            QVERIFY2(child.waitForReadyRead(10000), "the child never started recording");
            QElapsedTimer t;
            t.start();
            QVERIFY(child.readLine().startsWith("recording "));
            const int waitMs = static_cast<int>(when(rng) * 1000);
            QTest::qSleep(waitMs);
            const double killedAt = static_cast<double>(t.elapsed()) / 1000.0;
            ::kill(static_cast<pid_t>(child.processId()), SIGKILL);
            QVERIFY(child.waitForFinished(5000));
            // The next open recovers the journal.
            Study s(study);
            QCOMPARE(s.integrityCheck(), QString("ok"));
            QCOMPARE(s.recovered().size(), std::size_t{1});
            const QString uuid = s.recovered().front();
            double duration = -1;
            for (const auto& tr : s.listTrials(pid))
                if (tr.uuid == uuid) {
                    QCOMPARE(tr.status, QString("recovered"));
                    duration = tr.duration_s;
                }
            const double lost = killedAt - duration;
            worst = std::max(worst, lost);
            QVERIFY2(
                duration >= 0 && lost <= 1.0 && lost >= -0.3,
                qPrintable(
                    QString("run %1: killed at %2 s, recovered %3 s").arg(run).arg(killedAt).arg(duration)));
            const TrialFileContents c = readTrialFile(s.trialPath(uuid).toStdString());
            QCOMPARE(c.info.status, std::string("recovered"));
            QVERIFY(QDir(study + "/journal/" + s.workstation()).exists());
            QVERIFY(QDir(study + "/journal/" + s.workstation()).entryList({"*.part"}, QDir::Files).isEmpty());
            QVERIFY(QDir(study + "/journal").entryList({"*.part"}, QDir::Files).isEmpty());
        }
        qInfo("20 SIGKILLs: at most %.3f s of samples lost", worst);
        Study s(study);
        QCOMPARE(s.listTrials(pid).size(), std::size_t{20});
    }
};

QTEST_GUILESS_MAIN(TestCrashRecovery)
#include "tst_crash_recovery.moc"
