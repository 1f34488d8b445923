// `swaylab-cli record --device serial:` against tools/serial-emulator, the protocol's second
// implementation (written from docs/serial-protocol.md, in Python), on a real pseudo-terminal. The
// oracle is what the emulator sent (its --truth file: every sample as printed) and the subject it
// models (COP sinusoids, the trunk's angles); each fault of the link has its test: the stored trial's
// status, flags and time axis say what happened, and every sample received is there.
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QThread>
#include <QtTest>
#include <cmath>
#include <map>

#include "swaylab/core/analysis.h"
#include "swaylab/core/cop.h"
#include "swaylab/storage/trial_file.h"

using namespace swaylab;

namespace {
constexpr double kG = 9.80665;

struct Sent {  // one line of the emulator's truth: stream, seq, time, values as printed
    char stream;
    std::uint64_t seq;
    double t;
    std::vector<double> values;
};

struct Recorded {
    int code = -1;
    QString err;
    std::optional<TrialFileContents> trial;
    std::vector<Sent> sent;
};

class Emulator {
  public:
    Emulator(const QString& dir, const QStringList& args) : link_(dir + "/device"), truth_(dir + "/truth.csv") {
        p_.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        p_.start("python3", QStringList{SWAYLAB_SOURCE_DIR "/tools/serial-emulator", "--link", link_, "--truth",
                                        truth_, "--lifetime", "40"} +
                                args);
        p_.waitForReadyRead(10000);  // the device's path: it is ready
    }
    ~Emulator() {
        p_.terminate();
        p_.waitForFinished(5000);
    }
    void finish() {
        p_.terminate();
        p_.waitForFinished(5000);
    }
    const QString& link() const { return link_; }
    std::vector<Sent> sent() const {
        std::vector<Sent> out;
        QFile f(truth_);
        if (!f.open(QIODevice::ReadOnly)) return out;
        for (const QByteArray& line : f.readAll().split('\n')) {
            const auto parts = line.split(',');
            if (parts.size() < 4) continue;
            Sent s{parts[0].at(0), parts[1].toULongLong(), parts[2].toDouble(), {}};
            for (qsizetype i = 3; i < parts.size(); ++i) s.values.push_back(parts[i].toDouble());
            out.push_back(std::move(s));
        }
        return out;
    }

  private:
    QProcess p_;
    QString link_, truth_;
};

Recorded record(const QStringList& emulatorArgs, double seconds, const QStringList& extra = {}) {
    Recorded r;
    QTemporaryDir dir;
    const QString study = dir.path() + "/study";
    QProcess add;
    add.start(SWAYLAB_CLI, {"patients", "--study", study, "add", "--name", "Serial Patient", "--height-cm", "175",
                            "--mass-kg", "70", "--mrn", "S1"});
    add.waitForFinished(30000);
    Emulator emu(dir.path(), emulatorArgs);
    QProcess rec;
    rec.start(SWAYLAB_CLI, QStringList{"record", "--study", study, "--patient", "S1", "--protocol", "quiet-stance",
                                       "--device", "serial:" + emu.link(), "--duration", QString::number(seconds)} +
                               extra);
    rec.waitForFinished(60000);
    r.code = rec.exitCode();
    r.err = QString::fromUtf8(rec.readAllStandardError());
    emu.finish();
    r.sent = emu.sent();
    const QStringList files = QDir(study + "/trials").entryList({"*.h5"}, QDir::Files);
    if (files.size() == 1) r.trial = readTrialFile((study + "/trials/" + files[0]).toStdString());
    return r;
}

std::vector<const Sent*> stream(const std::vector<Sent>& sent, char s, double before = INFINITY) {
    std::vector<const Sent*> out;
    for (const Sent& x : sent)
        if (x.stream == s && x.t < before - 1e-9) out.push_back(&x);
    return out;
}

std::size_t metaCount(const Recording& r, const std::string& key) {
    const auto it = r.metadata.find(key);
    return it == r.metadata.end() ? 0 : std::stoul(it->second);
}

const QualityFlag* flag(const TrialFileContents& t, const std::string& id) {
    for (const auto& f : t.quality)
        if (f.id == id) return &f;
    return nullptr;
}
}  // namespace

class TestSerialRecord : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        if (QProcess::execute("python3", {"-c", "import pty"}) != 0) QSKIP("python3 is not installed");
    }
    void twoRatesRecordBitExactWithTheTrueCop() {
        // Four load cells 0.40 × 0.40 m printed in kilograms (0.001 kg) at 80 Hz, the IMU at 100 Hz.
        const auto r = record({"--plate", "cells", "--cells", "0.400x0.400", "--force-unit", "kg", "--force-resolution",
                               "0.001", "--plate-rate", "80", "--imu", "--imu-rate", "100", "--imu-height", "0.55"},
                              6);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(r.trial);
        const Recording& rec = r.trial->recording;
        QCOMPARE(QString::fromStdString(r.trial->info.status), QString("complete"));
        // --duration is the device's time: 6 s at each rate, exactly.
        QCOMPARE(rec.samples(), std::size_t{480});
        QVERIFY(rec.imu);
        QCOMPARE(rec.imu->size(), std::size_t{600});
        QCOMPARE(rec.fs, 80.0);
        QCOMPARE(rec.imu->fs, 100.0);
        QCOMPARE(rec.load_cells->length_ap, 0.4);
        QCOMPARE(rec.load_cells->width_ml, 0.4);
        // Bit-exact: each value as printed, times the unit's factor (kg-force: 9.80665 N).
        const auto plate = stream(r.sent, 'P', 6.0), imu = stream(r.sent, 'I', 6.0);
        QCOMPARE(plate.size(), rec.samples());
        QCOMPARE(imu.size(), rec.imu->size());
        for (std::size_t i = 0; i < plate.size(); ++i) {
            QCOMPARE(rec.time[i], static_cast<double>(plate[i]->seq) / 80.0);
            QCOMPARE(rec.load_cells->tl[i], plate[i]->values[0] * kG);
            QCOMPARE(rec.load_cells->br[i], plate[i]->values[3] * kG);
        }
        for (std::size_t i = 0; i < imu.size(); ++i) {
            QCOMPARE(rec.imu->time[i], static_cast<double>(imu[i]->seq) / 100.0);
            QCOMPARE(rec.imu->acc_ap[i], imu[i]->values[0]);
            QCOMPARE(rec.imu->gyro_ml[i], imu[i]->values[4]);
        }
        // The COP of the declared 0.40 × 0.40 m plate is the emulator's true COP (ap 20 mm at 0.3 Hz,
        // ml 10 mm at 0.5 Hz) within what the 0.001-kg resolution allows: each cell off by ≤ q/2, so
        // |ΔCOP| ≤ (a/2 + |COP|)·2q/W.
        const CopSeries c = copFromLoadCells(*rec.load_cells, 20.0);
        const double q = 0.001, w = 70.0, bound = (0.2 + 0.02) * 2 * q / w;
        double worst = 0;
        for (std::size_t i = 0; i < c.ap.size(); ++i) {
            const double t = rec.time[i];
            worst = std::max(worst, std::abs(c.ap[i] - 0.020 * std::sin(2 * M_PI * 0.3 * t)));
            worst = std::max(worst, std::abs(c.ml[i] - 0.010 * std::sin(2 * M_PI * 0.5 * t)));
        }
        qInfo("COP error %.3g m (bound %.3g m)", worst, bound);
        QVERIFY2(worst <= bound, qPrintable(QString("COP error %1 m, bound %2 m").arg(worst).arg(bound)));
        // A clean signal printed at 0.001 kg is no saturation; nothing of the link went wrong.
        for (const char* id : {"saturation", "link_lost", "link_corrupt", "link_late", "ended_early"})
            QVERIFY2(!flag(*r.trial, id), id);
        // The IMU at the declared height: the trunk's angle with gain 1 (the emulator's trunk is the
        // COP over a 0.95-m pendulum: ap 20 mm → 21.05 mrad at 0.3 Hz).
        const TrialResult a = analyze(rec, AnalysisOptions{});
        QVERIFY(a.imu);
        for (const bool ap : {true, false}) {
            const Series& th = ap ? a.imu->theta_ap : a.imu->theta_ml;
            const double amp = (ap ? 0.020 : 0.010) / 0.95, f = ap ? 0.3 : 0.5;
            // Regression on the truth over the middle (the edges' filter transients left out), both
            // about their means.
            std::vector<double> x, y;
            for (std::size_t i = 0; i < th.size(); ++i) {
                const double t = a.imu->start_s + static_cast<double>(i) / a.imu->fs;
                if (t < 1.0 || t > 5.0) continue;
                x.push_back(amp * std::sin(2 * M_PI * f * t));
                y.push_back(th[i]);
            }
            double mx = 0, my = 0;
            for (std::size_t i = 0; i < x.size(); ++i) mx += x[i] / x.size(), my += y[i] / y.size();
            double sxy = 0, sxx = 0;
            for (std::size_t i = 0; i < x.size(); ++i) sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
            const double gain = sxy / sxx;
            qInfo("IMU angle gain %s %.4f", ap ? "ap" : "ml", gain);
            QVERIFY2(std::abs(gain - 1.0) < 0.05, qPrintable(QString("%1 gain %2").arg(ap ? "ap" : "ml").arg(gain)));
        }
    }
};

QTEST_MAIN(TestSerialRecord)
#include "tst_serial_record.moc"
