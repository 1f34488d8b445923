#include <QtTest>

#include "swaylab/core/simulation.h"
#include "swaylab/devices/replay_device.h"

using namespace swaylab;

class TestReplayDevice : public QObject {
    Q_OBJECT
  private slots:
    void replaysEverySampleInOrder() {
        SimulationParams p;
        p.duration_s = 20;
        p.fp_rate_hz = 1000;
        p.imu_rate_hz = 200;
        const Recording rec = simulate(p);
        QStringList states;
        QObject context;
        DeviceRunner runner(std::make_unique<ReplayDevice>(rec, ReplayDevice::Pacing::Fast), 4096);
        connect(runner.device(), &Device::stateChanged, &context,
                [&](DeviceState s, const QString&) { states << QString::fromLatin1(toString(s)); });
        runner.start();
        QTRY_VERIFY_WITH_TIMEOUT(states.contains("finished"), 10000);
        Series fz, acc;
        for (auto& b : runner.buffer()->pullAll()) {
            fz.insert(fz.end(), b.data.plates[0].fz.begin(), b.data.plates[0].fz.end());
            acc.insert(acc.end(), b.data.imu->acc_ap.begin(), b.data.imu->acc_ap.end());
        }
        QCOMPARE(fz, rec.plates[0].fz);  // bit-exact, nothing lost or repeated
        QCOMPARE(acc, rec.imu->acc_ap);
    }
    void emptyRecordingIsAnError() {
        QString err;
        QObject context;
        DeviceRunner runner(std::make_unique<ReplayDevice>(Recording{}, ReplayDevice::Pacing::Fast), 16);
        connect(runner.device(), &Device::stateChanged, &context, [&](DeviceState s, const QString& m) {
            if (s == DeviceState::Error) err = m;
        });
        runner.prepare();
        QTRY_VERIFY(!err.isEmpty());
    }
};

QTEST_MAIN(TestReplayDevice)
#include "tst_replay_device.moc"
