// The Wii Balance Board path fed through a named pipe with real `struct input_event` records.
#include <fcntl.h>
#include <linux/input.h>
#include <sys/stat.h>
#include <unistd.h>

#include <QTemporaryDir>
#include <QtTest>

#include "swaylab/devices/clock.h"
#include "swaylab/devices/wbb_device.h"

using namespace swaylab;

namespace {
void put(int fd, std::uint16_t type, std::uint16_t code, std::int32_t value, double t) {
    input_event ev{};
    ev.input_event_sec = static_cast<decltype(ev.input_event_sec)>(t);
    ev.input_event_usec = static_cast<decltype(ev.input_event_usec)>((t - std::floor(t)) * 1e6);
    ev.type = type;
    ev.code = code;
    ev.value = value;
    QCOMPARE(::write(fd, &ev, sizeof ev), static_cast<ssize_t>(sizeof ev));
}
}  // namespace

class TestWbbDevice : public QObject {
    Q_OBJECT
  private slots:
    void eventsBecomeLoadCellSamples() {
        QTemporaryDir dir;
        const QByteArray fifo = dir.filePath("wbb-events").toLocal8Bit();
        QCOMPARE(::mkfifo(fifo.constData(), 0600), 0);
        QString error;
        QObject context;
        DeviceRunner runner(std::make_unique<WbbDevice>(QString::fromLocal8Bit(fifo)), 256);
        auto* dev = static_cast<WbbDevice*>(runner.device());
        connect(dev, &Device::stateChanged, &context, [&](DeviceState s, const QString& m) {
            if (s == DeviceState::Error) error = m;
        });
        runner.prepare();
        runner.start();
        QTRY_VERIFY(dev->state() == DeviceState::Running);
        const int w = ::open(fifo.constData(), O_WRONLY);
        QVERIFY(w >= 0);
        // 200 samples at 100 Hz: 20 kg on each cell, plus a forward lean on the front cells.
        for (int i = 0; i < 200; ++i) {
            const double t = 1767600000.0 + i * 0.01;  // the kernel's CLOCK_REALTIME stamps
            put(w, EV_ABS, ABS_HAT0X, 2000 + 100, t);  // top-right, 10 g units
            put(w, EV_ABS, ABS_HAT0Y, 2000 - 100, t);  // bottom-right
            put(w, EV_ABS, ABS_HAT1X, 2000 + 100, t);  // top-left
            put(w, EV_ABS, ABS_HAT1Y, 2000 - 100, t);  // bottom-left
            put(w, EV_SYN, SYN_REPORT, 0, t);
        }
        QTRY_VERIFY_WITH_TIMEOUT(dev->samples() == 200, 5000);
        ::close(w);  // the board goes away
        QTRY_VERIFY_WITH_TIMEOUT(!error.isEmpty(), 5000);
        QVERIFY2(error.contains("disconnected") && error.contains("200 samples"), qPrintable(error));
        std::size_t n = 0;
        double lastT = -1, tl = 0, bl = 0;
        std::optional<double> epoch;
        for (auto& b : runner.buffer()->pullAll()) {
            QVERIFY(b.data.load_cells);
            if (!epoch) epoch = clockEpoch(b.data);
            n += b.data.load_cells->size();
            lastT = b.data.time.back();
            tl = b.data.load_cells->tl.back();
            bl = b.data.load_cells->bl.back();
        }
        QCOMPARE(n, std::size_t{200});
        QVERIFY(std::abs(lastT - 1.99) < 1e-5);  // device time from the event time stamps
        // The clock's zero in Unix time, for aligning a phone or IMU recorded apart (clock.h).
        QVERIFY(epoch && std::abs(*epoch - 1767600000.0) < 1e-6);
        QVERIFY(std::abs(tl - 21.0 * 9.80665) < 1e-9);
        QVERIFY(std::abs(bl - 19.0 * 9.80665) < 1e-9);
    }
    void discoveryFindsBoardsInSysfs() {
        QTemporaryDir sys;
        QDir(sys.path()).mkpath("event7/device");
        QDir(sys.path()).mkpath("event3/device");
        QFile a(sys.filePath("event7/device/name"));
        QVERIFY(a.open(QIODevice::WriteOnly));
        a.write("Nintendo Wii Remote Balance Board\n");
        a.close();
        QFile b(sys.filePath("event3/device/name"));
        QVERIFY(b.open(QIODevice::WriteOnly));
        b.write("AT Translated Set 2 keyboard\n");
        b.close();
        const auto boards = discoverBalanceBoards(sys.path().toStdString());
        QCOMPARE(boards.size(), std::size_t{1});
        QCOMPARE(boards[0].path, std::string("/dev/input/event7"));
    }
};

QTEST_MAIN(TestWbbDevice)
#include "tst_wbb_device.moc"
