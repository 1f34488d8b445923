#include <qcustomplot.h>

#include <QTemporaryDir>
#include <QtTest>

#include <QTableView>
#include "swaylab/storage/study.h"
#include "swaylab/ui/acquisition_session.h"
#include "swaylab/ui/live_view.h"
#include "swaylab/ui/main_window.h"
#include "swaylab/ui/patients_panel.h"

using namespace swaylab;

class TestMainWindow : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("SwayLabTest");
        QCoreApplication::setApplicationName("tst_ui_main_window");
    }
    void livePlotReceivesSimulatedData() {
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        SimulationParams p;
        p.fp_rate_hz = 1000;
        p.imu_rate_hz = 200;
        w.startSimulator(p);
        // The device → worker thread → ring buffer → GUI timer path fills the plots.
        QTRY_VERIFY_WITH_TIMEOUT(w.liveView()->trailPoints() > 50, 5000);
        QTRY_VERIFY(w.liveView()->timeSeries()->graph(0)->dataCount() > 50);
        QVERIFY(w.liveView()->replots() > 3);
        QCOMPARE(w.session()->droppedSamples(), std::uint64_t{0});
        // Decimated for display: at most 100 Hz on screen, full rate in the recording.
        const auto n = w.liveView()->timeSeries()->graph(0)->dataCount();
        QVERIFY(w.session()->recording().samples() >= static_cast<std::size_t>(n) * 9);
        // COP in plausible millimetres around the plate centre.
        bool found = false;
        const auto range = w.liveView()->timeSeries()->graph(0)->getValueRange(found);
        QVERIFY(found);
        QVERIFY(range.lower > -100 && range.upper < 100);
        w.stopAcquisition();
        QVERIFY(!w.session()->running());
    }
    void spaceBarStartsAndStops() {
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        // Every device kind is offered; the simulator is the default.
        QCOMPARE(w.deviceChooser()->count(), 4);
        QCOMPARE(w.deviceChooser()->currentData().toString(), QString("sim"));
        QTest::keyClick(&w, Qt::Key_Space);
        QTRY_VERIFY(w.session()->running());
        QTest::keyClick(&w, Qt::Key_Space);
        QTRY_VERIFY(!w.session()->running());
    }
    void patientListShowsTheStudy() {
        QTemporaryDir dir;
        {
            Study s(dir.path());
            Patient p;
            p.name = "Anna Verdi";
            p.height_cm = 160;
            p.mass_kg = 55;
            s.addPatient(p);
        }
        MainWindow w(dir.path());
        QCOMPARE(w.patients()->visibleRows(), 1);
        QCOMPARE(w.patients()->table()->model()->index(0, PatientsPanel::Name).data().toString(),
                 QString("Anna Verdi"));
    }
};

QTEST_MAIN(TestMainWindow)
#include "tst_main_window.moc"
