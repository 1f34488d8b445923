#include <QtTest>

#include "swaylab/devices/simulator_device.h"

using namespace swaylab;

class TestSimulatorDevice : public QObject {
    Q_OBJECT
  private slots:
    void fastPacingDeliversTheWholeTrialInOrder() {
        SimulationParams p;
        p.duration_s = 5;
        p.fp_rate_hz = 1000;
        p.imu_rate_hz = 200;
        QStringList states;
        QObject context;  // the connection ends with the test, before `states` goes away
        DeviceRunner runner(std::make_unique<SimulatorDevice>(p, SimulatorDevice::Pacing::Fast), 4096);
        // Signals cross to this (GUI) thread queued, as in the application.
        connect(runner.device(), &Device::stateChanged, &context,
                [&](DeviceState s, const QString&) { states << QString::fromLatin1(toString(s)); });
        runner.prepare();
        runner.start();
        QTRY_VERIFY_WITH_TIMEOUT(states.contains("finished"), 10000);
        std::size_t samples = 0, imu = 0;
        std::uint64_t seq = 0;
        for (auto& b : runner.buffer()->pullAll()) {
            QCOMPARE(b.sequence, seq++);
            samples += b.plateSamples();
            imu += b.data.imu ? b.data.imu->size() : 0;
        }
        QCOMPARE(samples, std::size_t{5000});
        QCOMPARE(imu, std::size_t{1000});
        QCOMPARE(runner.buffer()->droppedBlocks(), std::uint64_t{0});
        QCOMPARE(states, (QStringList{"prepared", "running", "finished"}));
    }
    void realTimePacingFollowsTheClock() {
        SimulationParams p;
        p.duration_s = 60;
        p.fp_rate_hz = 100;
        DeviceRunner runner(std::make_unique<SimulatorDevice>(p, SimulatorDevice::Pacing::RealTime), 4096);
        QElapsedTimer t;
        t.start();
        runner.start();
        QTest::qWait(600);
        runner.stop();
        QTest::qWait(50);
        std::size_t samples = 0;
        for (auto& b : runner.buffer()->pullAll()) samples += b.plateSamples();
        const double expected = static_cast<double>(t.elapsed()) / 1000.0 * 100;
        QVERIFY2(samples > 40 && samples <= expected + 5,
                 qPrintable(QString("%1 of ~%2").arg(samples).arg(expected)));
    }
    void badParametersReportAnErrorState() {
        SimulationParams p;
        p.fp_rate_hz = 1;  // out of range
        QString message;
        QObject context;
        DeviceRunner runner(std::make_unique<SimulatorDevice>(p, SimulatorDevice::Pacing::Fast), 16);
        connect(runner.device(), &Device::stateChanged, &context, [&](DeviceState s, const QString& m) {
            if (s == DeviceState::Error) message = m;
        });
        runner.prepare();
        QTRY_VERIFY(!message.isEmpty());
        QVERIFY2(message.contains("plate rate"), qPrintable(message));
    }
};

QTEST_MAIN(TestSimulatorDevice)
#include "tst_simulator_device.moc"
