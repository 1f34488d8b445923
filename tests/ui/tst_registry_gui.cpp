// The GUI on a study whose registry is on a real PostgreSQL 15 server (a throw-away cluster): an
// examiner's role is not offered delete, and a trial recorded while the server is down is kept and
// registered when it is back, the status bar saying so. Labelled postgresql.
#include <QAction>
#include <QLabel>
#include <QPushButton>
#include <QTemporaryDir>
#include <QtTest>
#include <memory>

#include "gui_fixtures.h"
#include "pg_cluster.h"
#include "swaylab/devices/simulator_device.h"
#include "swaylab/storage/study.h"
#include "swaylab/ui/main_window.h"
#include "swaylab/ui/patient_page.h"
#include "swaylab/ui/patients_panel.h"

using namespace swaylab;

namespace {
GuidedSession::DeviceFactory simulator(SimulatorDevice::Pacing pacing, double speed) {
    return [pacing, speed](const ProtocolStep& s, const Protocol& p) {
        SimulationParams sp;
        sp.height_m = 1.70;
        sp.mass_kg = 70;
        sp.condition = s.condition.simModel.toStdString();
        sp.duration_s = p.trialSeconds() + 12;
        sp.step_on_at_s = 1.5;
        sp.imu_rate_hz = 100;
        return std::make_unique<SimulatorDevice>(sp, pacing, 0.02, speed);
    };
}
}  // namespace

class TestRegistryGui : public QObject {
    Q_OBJECT
    std::unique_ptr<test::PgCluster> pg_;

  private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("SwayLabTest");
        QCoreApplication::setApplicationName("tst_ui_registry_server");
        if (const QString why = test::PgCluster::unavailableReason(); !why.isEmpty()) QSKIP(qPrintable(why));
        pg_ = std::make_unique<test::PgCluster>();
        QVERIFY2(pg_->error().isEmpty(), qPrintable(pg_->error()));
    }
    void cleanupTestCase() { pg_.reset(); }

    // An examiner (swaylab_examiner) sees no Delete for patients or trials, and the window names
    // the role; the study's admin sees them.
    void anExaminerIsNotOfferedDelete() {
        QTemporaryDir dir;
        const QString s = dir.filePath("s");
        Study::initOnServer(s, RegistryServer::fromUrl(pg_->url(pg_->createDatabase())));
        QVERIFY2(pg_->createRole("exam4", "swaylab_examiner"), qPrintable(pg_->error()));
        qint64 pid = 0;
        {
            Study admin(s);
            Patient p = test::patient("Exa Mined", 170, 70, "EX-1");
            pid = admin.addPatient(p);
            SimulationParams sp;
            sp.duration_s = 6;
            sp.imu = false;
            TrialInfo info;
            info.patient_id = std::to_string(pid);
            info.condition = "eo-firm";
            info.status = "complete";
            admin.storeTrial(simulate(sp), info, nullptr);
        }
        qputenv("PGUSER", "exam4");
        {
            MainWindow w(s);
            w.show();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            w.patients()->selectPatient(pid);
            auto* del = w.patients()->findChild<QPushButton*>("deletePatient");
            QVERIFY(del);
            QVERIFY(!del->isVisible());
            QVERIFY(!w.patients()->deleteSelectedConfirmed());
            auto* delTrial = w.patientPage()->findChild<QAction*>("deleteTrialAction");
            QVERIFY(delTrial && !delTrial->isVisible());
            QCOMPARE(w.patientPage()->trialCount(), 1);
            const QString status = w.findChild<QLabel*>("registryStatus")->text();
            QVERIFY2(status.contains("exam4 (examiner)") && status.contains(QString::number(pg_->port())),
                     qPrintable(status));
        }
        qunsetenv("PGUSER");
        MainWindow w(s);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.patients()->findChild<QPushButton*>("deletePatient")->isVisible());
        QVERIFY(w.patientPage()->findChild<QAction*>("deleteTrialAction")->isVisible());
        QVERIFY(w.findChild<QLabel*>("registryStatus")->text().contains("(admin)"));
    }

    // The server stops during a quiet stance: the trial is kept (file and journal), the status bar
    // says it waits; once the server is back it is registered, without a restart.
    void aTrialRecordedWhileTheServerIsDownIsRegisteredWhenItIsBack() {
        QTemporaryDir dir;
        const QString s = dir.filePath("s");
        Study::initOnServer(s, RegistryServer::fromUrl(pg_->url(pg_->createDatabase())));
        MainWindow w(s);
        w.resize(1280, 800);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const qint64 pid = test::addPatient(w, "Off Line", "OL-1", 170, 70);
        GuidedOptions o = test::fastOptions();
        o.fast = false;
        GuidedSession* g =
            w.startProtocol("quiet-stance", o, simulator(SimulatorDevice::Pacing::RealTime, 6.0));
        QVERIFY(g);
        QString said;
        connect(g, &GuidedSession::phaseChanged, this,
                [&](GuidedSession::Phase, const QString& m) { said = m; });
        QTRY_VERIFY2_WITH_TIMEOUT(g->phase() == GuidedSession::Phase::Recording, qPrintable(said), 30000);
        pg_->stop();
        QTRY_VERIFY_WITH_TIMEOUT(w.waitingTrials() >= 1, 60000);
        // The protocol goes on (its trials are stored in their files, not yet registered).
        QTRY_COMPARE_WITH_TIMEOUT(g->phase(), GuidedSession::Phase::Finished, 90000);
        const int kept = static_cast<int>(QDir(s + "/trials").entryList({"*.h5"}, QDir::Files).size());
        QVERIFY(kept >= 1);
        QCOMPARE(w.waitingTrials(), kept);
        QVERIFY2(w.findChild<QLabel*>("registryStatus")
                     ->text()
                     .contains(QString("%1 trial(s) kept locally").arg(kept)),
                 qPrintable(w.findChild<QLabel*>("registryStatus")->text()));
        QVERIFY(pg_->start());
        QTRY_COMPARE_WITH_TIMEOUT(w.waitingTrials(), 0, 25000);
        QVERIFY(!w.findChild<QLabel*>("registryStatus")->text().contains("kept locally"));
        QTRY_COMPARE_WITH_TIMEOUT(w.patientPage()->trialCount(), kept, 5000);
        Study other(s);
        QCOMPARE(other.listTrials(pid).size(), static_cast<std::size_t>(kept));
    }
};

QTEST_MAIN(TestRegistryGui)
#include "tst_registry_gui.moc"
