// A real serial line: a pseudo-terminal pair, the test writing as the device on the master side.
#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <QtTest>

#include "swaylab/devices/serial_device.h"

using namespace swaylab;

namespace {
QByteArray dataLine(std::uint64_t seq, const std::vector<double>& v) {
    QByteArray p = QByteArray::number(static_cast<qulonglong>(seq));
    for (double x : v) p += "," + QByteArray::number(x, 'f', 3);
    return p + "*" + QByteArray::fromStdString(serial::checksum(p.toStdString())) + "\n";
}
void writeAll(int fd, const QByteArray& b) {
    const char* d = b.constData();
    qsizetype left = b.size();
    while (left > 0) {
        const ssize_t w = ::write(fd, d, static_cast<size_t>(left));
        if (w <= 0) return;
        d += w;
        left -= w;
    }
}
}  // namespace

class TestSerialDevice : public QObject {
    Q_OBJECT
  private slots:
    void ptyWithGarbageChecksumGapAndDisconnect() {
        int master = -1, slave = -1;
        char name[256];
        QCOMPARE(::openpty(&master, &slave, name, nullptr, nullptr), 0);
        termios t;
        ::tcgetattr(slave, &t);
        ::cfmakeraw(&t);
        ::tcsetattr(slave, TCSANOW, &t);
        QStringList problems;
        QString errorMessage;
        QObject context;
        DeviceRunner runner(std::make_unique<SerialDevice>(QString::fromLatin1(name)), 1024);
        auto* dev = static_cast<SerialDevice*>(runner.device());
        connect(dev, &Device::problem, &context, [&](const QString& m) { problems << m; });
        connect(dev, &Device::stateChanged, &context, [&](DeviceState s, const QString& m) {
            if (s == DeviceState::Error) errorMessage = m;
        });
        runner.prepare();
        runner.start();
        QTRY_VERIFY(dev->state() == DeviceState::Running);
        ::close(slave);  // the device has its own descriptor now
        QByteArray out = "#SWAYLAB,1,RATE=100,CHANNELS=tl[N];tr[N];bl[N];br[N]\n";
        for (std::uint64_t s = 0; s < 50; ++s) out += dataLine(s, {170.0 + s, 171.0, 172.0, 173.0});
        out += "hello, I am not a data line\n";
        QByteArray bad = dataLine(50, {1, 2, 3, 4});
        bad[bad.size() - 2] = bad[bad.size() - 2] == '0' ? '1' : '0';  // corrupt the checksum
        out += bad;
        for (std::uint64_t s = 52; s < 100; ++s) out += dataLine(s, {170.0, 171.0, 172.0, 173.0 + s});
        writeAll(master, out);
        QTRY_VERIFY_WITH_TIMEOUT(dev->counters().plate_samples == 98, 5000);
        ::close(master);  // pull the cable
        QTRY_VERIFY_WITH_TIMEOUT(!errorMessage.isEmpty(), 5000);
        QVERIFY2(errorMessage.contains("disconnected"), qPrintable(errorMessage));
        const serial::LinkCounters st = dev->counters();
        QCOMPARE(st.garbage, std::uint64_t{1});
        QCOMPARE(st.checksum, std::uint64_t{1});
        QCOMPARE(st.gaps, std::uint64_t{1});
        QCOMPARE(st.lost, std::uint64_t{2});
        QVERIFY(problems.join("\n").contains("wrong checksum"));
        QVERIFY2(problems.join("\n").contains("1 sequence gap(s), 2 sample(s) lost"),
                 qPrintable(problems.join("\n")));
        // Nothing received before the problems is lost.
        std::size_t n = 0;
        std::vector<double> tl, br, time;
        Recording all;
        for (auto& b : runner.buffer()->pullAll()) {
            QVERIFY(b.data.load_cells);
            n += b.data.load_cells->size();
            tl.insert(tl.end(), b.data.load_cells->tl.begin(), b.data.load_cells->tl.end());
            br.insert(br.end(), b.data.load_cells->br.begin(), b.data.load_cells->br.end());
            time.insert(time.end(), b.data.time.begin(), b.data.time.end());
            appendBlock(all, b.data);
        }
        QCOMPARE(n, std::size_t{98});
        // The time stamps follow the sequence numbers: #52 at 0.52 s, the gap kept.
        QCOMPARE(time[49], 0.49);
        QCOMPARE(time[50], 0.52);
        // The counters travel with the samples.
        QCOMPARE(all.metadata.at("link.lost_samples"), std::string("2"));
        QCOMPARE(all.metadata.at("link.checksum_errors"), std::string("1"));
        QCOMPARE(all.metadata.at("link.garbage_lines"), std::string("1"));
        QCOMPARE(tl.front(), 170.0);
        QCOMPARE(tl[49], 219.0);
        QCOMPARE(br.back(), 272.0);
    }
    void missingPortIsAnError() {
        QString err;
        QObject context;
        DeviceRunner runner(std::make_unique<SerialDevice>("/dev/does-not-exist-swaylab"), 16);
        connect(runner.device(), &Device::stateChanged, &context, [&](DeviceState s, const QString& m) {
            if (s == DeviceState::Error) err = m;
        });
        runner.prepare();
        QTRY_VERIFY(!err.isEmpty());
        QVERIFY(err.contains("cannot open"));
    }
};

QTEST_MAIN(TestSerialDevice)
#include "tst_serial_device.moc"
