// `swaylab-cli record --device serial:` against tools/serial-emulator, the protocol's second
// implementation (written from docs/serial-protocol.md, in Python), on a real pseudo-terminal. The
// oracle is what the emulator sent (its --truth file: every sample as printed) and the subject it
// models (COP sinusoids, the trunk's angles); each fault of the link has its test: the stored trial's
// status, flags and time axis say what happened, and every sample received is there.
#include <QDir>
#include <QElapsedTimer>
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
    QByteArray csv;  // the trial converted to CSV (swaylab-cli convert)
};

class Emulator {
  public:
    Emulator(const QString& dir, const QStringList& args)
        : link_(dir + "/device"), truth_(dir + "/truth.csv") {
        p_.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        p_.start("python3", QStringList{SWAYLAB_SOURCE_DIR "/tools/serial-emulator", "--link", link_,
                                        "--truth", truth_, "--lifetime", "40"} +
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

// `before`: CLI commands run on the study first (each given its --study).
Recorded record(const QStringList& emulatorArgs, double seconds,
                const std::vector<QStringList>& before = {}) {
    Recorded r;
    QTemporaryDir dir;
    const QString study = dir.path() + "/study";
    QProcess add;
    add.start(SWAYLAB_CLI, {"patients", "--study", study, "add", "--name", "Serial Patient", "--height-cm",
                            "175", "--mass-kg", "70", "--mrn", "S1"});
    add.waitForFinished(30000);
    for (QStringList c : before) {
        c.insert(1, "--study");
        c.insert(2, study);
        QProcess cmd;
        cmd.start(SWAYLAB_CLI, c);
        cmd.waitForFinished(30000);
        if (cmd.exitCode() != 0) r.err = QString::fromUtf8(cmd.readAllStandardError());
    }
    Emulator emu(dir.path(), emulatorArgs);
    QProcess rec;
    rec.start(SWAYLAB_CLI,
              QStringList{"record", "--study", study, "--patient", "S1", "--protocol", "quiet-stance",
                          "--device", "serial:" + emu.link(), "--duration", QString::number(seconds)});
    rec.waitForFinished(60000);
    r.code = rec.exitCode();
    r.err += QString::fromUtf8(rec.readAllStandardError());
    emu.finish();
    r.sent = emu.sent();
    const QStringList files = QDir(study + "/trials").entryList({"*.h5"}, QDir::Files);
    if (files.size() == 1) {
        r.trial = readTrialFile((study + "/trials/" + files[0]).toStdString());
        QProcess conv;
        conv.start(SWAYLAB_CLI, {"convert", study + "/trials/" + files[0], dir.path() + "/trial.csv"});
        conv.waitForFinished(60000);
        QFile csv(dir.path() + "/trial.csv");
        if (csv.open(QIODevice::ReadOnly)) r.csv = csv.readAll();
    }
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
        const auto r =
            record({"--plate", "cells", "--cells", "0.400x0.400", "--force-unit", "kg", "--force-resolution",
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
        // The export carries every raw channel: the load cells and the IMU at its own rate, with its
        // own time column, besides the derived series.
        const auto rows = r.csv.trimmed().split('\n');
        QCOMPARE(rows.size(), qsizetype{1 + 600});  // the longer stream: the IMU's 600 samples
        const auto head = rows[0].split(',');
        for (const char* col :
             {"time[s]", "tl[N]", "tr[N]", "bl[N]", "br[N]", "imu_time[s]", "acc_ap[m/s^2]", "acc_ml[m/s^2]",
              "acc_v[m/s^2]", "gyro_ap[rad/s]", "gyro_ml[rad/s]", "gyro_v[rad/s]", "cop_ap[m]"})
            QVERIFY2(head.contains(col), col);
        const auto row = rows[10].split(',');
        QCOMPARE(row[head.indexOf("tl[N]")].toDouble(), rec.load_cells->tl[9]);
        QCOMPARE(row[head.indexOf("imu_time[s]")].toDouble(), 0.09);
        QCOMPARE(row[head.indexOf("gyro_ml[rad/s]")].toDouble(), rec.imu->gyro_ml[9]);
        QVERIFY(rows[600].split(',')[head.indexOf("tl[N]")].isEmpty());  // past the plate's 480 rows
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
            for (std::size_t i = 0; i < x.size(); ++i)
                sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
            const double gain = sxy / sxx;
            qInfo("IMU angle gain %s %.4f", ap ? "ap" : "ml", gain);
            QVERIFY2(std::abs(gain - 1.0) < 0.05,
                     qPrintable(QString("%1 gain %2").arg(ap ? "ap" : "ml").arg(gain)));
        }
    }
    void checksumGarbageAndAGapAreFlaggedAndNothingReceivedIsLost() {
        const auto r =
            record({"--fault", "checksum@1", "--fault", "garbage@1.2", "--fault", "gap@1.5:20"}, 4);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(r.trial);
        const Recording& rec = r.trial->recording;
        QCOMPARE(QString::fromStdString(r.trial->info.status), QString("complete"));
        // Sent before 4 s: every one stored but the corrupted line, each at its own sequence's time.
        const auto sent = stream(r.sent, 'P', 4.0);
        QCOMPARE(rec.samples(), sent.size() - 1);
        std::map<std::uint64_t, const Sent*> bySeq;
        for (const Sent* x : sent) bySeq[x->seq] = x;
        std::size_t corruptedSeq = 0;
        for (std::size_t i = 0; i < rec.samples(); ++i) {
            const auto seq = static_cast<std::uint64_t>(std::llround(rec.time[i] * 100));
            QCOMPARE(rec.time[i], static_cast<double>(seq) / 100.0);
            QVERIFY(bySeq.count(seq));
            QCOMPARE(rec.load_cells->tl[i], bySeq[seq]->values[0]);
            if (i > 0 && seq - std::llround(rec.time[i - 1] * 100) == 2) corruptedSeq = seq - 1;
        }
        QCOMPARE(corruptedSeq, std::size_t{100});  // the line sent at 1 s
        // The 20 samples never sent: from 1.50 s, the time axis jumps over them.
        QVERIFY(std::find(rec.time.begin(), rec.time.end(), 1.49) != rec.time.end());
        QVERIFY(std::find(rec.time.begin(), rec.time.end(), 1.70) != rec.time.end());
        QVERIFY(std::find(rec.time.begin(), rec.time.end(), 1.50) == rec.time.end());
        QCOMPARE(metaCount(rec, "link.lost_samples"), std::size_t{21});
        QCOMPARE(metaCount(rec, "link.gaps"), std::size_t{2});
        QCOMPARE(metaCount(rec, "link.checksum_errors"), std::size_t{1});
        QCOMPARE(metaCount(rec, "link.garbage_lines"), std::size_t{1});
        const QualityFlag* lost = flag(*r.trial, "link_lost");
        QVERIFY(lost);
        QCOMPARE(lost->count, std::size_t{21});
        QCOMPARE(lost->spans.size(), std::size_t{2});
        QCOMPARE(lost->spans[0].start_s, 1.0);
        QCOMPARE(lost->spans[1].start_s, 1.5);
        QCOMPARE(lost->spans[1].end_s, 1.7);
        const QualityFlag* corrupt = flag(*r.trial, "link_corrupt");
        QVERIFY(corrupt);
        QCOMPARE(corrupt->count, std::size_t{2});
        QVERIFY(flag(*r.trial, "time_nonuniform"));  // the analysis saw the gaps in the stamps
        // One message per kind of fault, not one per line.
        QVERIFY2(r.err.count('\n') <= 4, qPrintable(r.err));
    }
    void aPauseOrAHangEndsTheTrialAsIncomplete() {
        for (const char* fault : {"pause@1:2", "hang@1.5"}) {
            QElapsedTimer clock;
            clock.start();
            const auto r = record({"--fault", fault}, 10);
            QVERIFY2(r.code == 1, qPrintable(r.err));
            QVERIFY2(clock.elapsed() < 8000, "stopped ~1 s after the last sample, not at 10 s");
            QVERIFY(r.trial);
            QCOMPARE(QString::fromStdString(r.trial->info.status), QString("incomplete"));
            QVERIFY2(QString::fromStdString(r.trial->info.notes).contains("silent"),
                     r.trial->info.notes.c_str());
            const QualityFlag* f = flag(*r.trial, "ended_early");
            QVERIFY(f);
            QVERIFY(f->message().find("no sample for 1 s") != std::string::npos);
            // What came before it: all of it, as sent.
            const Recording& rec = r.trial->recording;
            const double at = fault[0] == 'p' ? 1.0 : 1.5;
            QVERIFY2(std::abs(static_cast<double>(rec.samples()) - at * 100) <= 3,
                     qPrintable(QString::number(rec.samples())));
            const auto sent = stream(r.sent, 'P');
            for (std::size_t i = 0; i < rec.samples(); ++i)
                QCOMPARE(rec.load_cells->br[i], sent[i]->values[3]);
            QCOMPARE(r.trial->recording.metadata.at("acquisition.requested_s").substr(0, 2),
                     std::string("10"));
        }
    }
    void noHeaderGivesOneMessageAndAClearStop() {
        QElapsedTimer clock;
        clock.start();
        const auto r = record({"--fault", "noheader"}, 5);
        QCOMPARE(r.code, 1);
        QVERIFY(clock.elapsed() < 10000);
        QVERIFY(!r.trial);  // nothing recorded: nothing stored
        QVERIFY2(r.err.contains("no SwayLab header within 3 s"), qPrintable(r.err));
        QVERIFY2(r.err.count('\n') <= 2, qPrintable(r.err));
    }
    void aChangedHeaderEndsTheTrial() {
        const auto r = record({"--fault", "header@1.5"}, 5);
        QCOMPARE(r.code, 1);
        QVERIFY(r.trial);
        QCOMPARE(QString::fromStdString(r.trial->info.status), QString("incomplete"));
        QVERIFY2(r.err.contains("changed its header"), qPrintable(r.err));
        QVERIFY2(r.err.count('\n') <= 3, qPrintable(r.err));
        QVERIFY(std::abs(static_cast<double>(r.trial->recording.samples()) - 150) <= 2);
        QCOMPARE(r.trial->recording.fs, 100.0);  // the rate of the samples stored, not the new one
    }
    void theWrapIsContinuous() {
        // A version-1 device whose counter passes 2³² − 1 during the trial.
        const auto r = record({"--version", "1", "--first-seq", "4294967200"}, 3);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const Recording& rec = r.trial->recording;
        QCOMPARE(rec.samples(), std::size_t{300});
        for (std::size_t i = 0; i < rec.samples(); ++i) QCOMPARE(rec.time[i], static_cast<double>(i) / 100.0);
        QVERIFY(!flag(*r.trial, "link_lost"));
        QVERIFY(!flag(*r.trial, "time_nonuniform"));
        QCOMPARE(metaCount(rec, "link.lost_samples"), std::size_t{0});
        bool wrapped = false;
        for (const Sent& s : r.sent) wrapped = wrapped || s.seq == 0;
        QVERIFY(wrapped);
        // Version 1 declares no geometry: the Balance Board's, and the file says so.
        QCOMPARE(rec.metadata.at("load_cells.geometry"), std::string("Wii Balance Board (default)"));
    }
    void aPulledCableKeepsWhatCame() {
        const auto r = record({"--fault", "disconnect@1.5"}, 5);
        QCOMPARE(r.code, 1);
        QVERIFY(r.trial);
        QCOMPARE(QString::fromStdString(r.trial->info.status), QString("incomplete"));
        QVERIFY2(QString::fromStdString(r.trial->info.notes).contains("disconnected"),
                 r.trial->info.notes.c_str());
        const Recording& rec = r.trial->recording;
        const auto sent = stream(r.sent, 'P');
        QVERIFY(std::abs(static_cast<double>(rec.samples()) - 150) <= 3);
        for (std::size_t i = 0; i < rec.samples(); ++i) QCOMPARE(rec.load_cells->tl[i], sent[i]->values[0]);
    }
    void lateAndRepeatedSamplesAreCounted() {
        const auto r = record({"--fault", "late@1", "--fault", "duplicate@1.5"}, 3);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const Recording& rec = r.trial->recording;
        // The late sample arrived after its successor: taken as lost there, then dropped as late.
        QCOMPARE(metaCount(rec, "link.late_samples"), std::size_t{1});
        QCOMPARE(metaCount(rec, "link.duplicate_samples"), std::size_t{1});
        QCOMPARE(metaCount(rec, "link.lost_samples"), std::size_t{1});
        QCOMPARE(rec.samples(), std::size_t{299});
        const QualityFlag* f = flag(*r.trial, "link_late");
        QVERIFY(f);
        QCOMPARE(f->count, std::size_t{2});
    }
    void anImuAloneRecordsAnImuTrial() {
        const auto r = record({"--plate", "none", "--imu", "--imu-rate", "50"}, 3);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const Recording& rec = r.trial->recording;
        QCOMPARE(rec.samples(), std::size_t{0});
        QVERIFY(rec.imu);
        QCOMPARE(rec.imu->size(), std::size_t{150});
        QCOMPARE(rec.imu->fs, 50.0);
        const auto sent = stream(r.sent, 'I');
        for (std::size_t i = 0; i < rec.imu->size(); ++i) QCOMPARE(rec.imu->acc_v[i], sent[i]->values[2]);
    }
    void aVersionOneDeviceTakesTheStudysDeviceSettings() {
        // A version-1 device cannot declare its geometry: a 0.40 × 0.40 m plate read as a Balance
        // Board gives a COP 0.238/0.40 = 0.595 × the truth (ap); with the study's device settings,
        // the truth. The IMU's height likewise.
        const QStringList emu = {"--version", "1", "--imu", "--imu-height", "0.60"};
        for (const bool set : {false, true}) {
            const auto r = record(emu, 4,
                                  set ? std::vector<QStringList>{{"devices", "set", "serial", "--cells",
                                                                  "0.40x0.40", "--imu-height", "0.60"}}
                                      : std::vector<QStringList>{});
            QVERIFY2(r.code == 0, qPrintable(r.err));
            const Recording& rec = r.trial->recording;
            QCOMPARE(rec.metadata.at("load_cells.geometry"),
                     std::string(set ? "from the device settings" : "Wii Balance Board (default)"));
            // A version-1 device streams from power-up: its phase at the host's first sample is
            // unknown, so the amplitude of the 0.3-Hz sinusoid (a least-squares sine and cosine).
            const CopSeries c = copFromLoadCells(*rec.load_cells, 20.0);
            double ss = 0, cc = 0, sc = 0, sy = 0, cy = 0;
            for (std::size_t i = 0; i < c.ap.size(); ++i) {
                const double s = std::sin(2 * M_PI * 0.3 * rec.time[i]),
                             k = std::cos(2 * M_PI * 0.3 * rec.time[i]);
                ss += s * s, cc += k * k, sc += s * k, sy += s * c.ap[i], cy += k * c.ap[i];
            }
            const double det = ss * cc - sc * sc, a = (sy * cc - cy * sc) / det,
                         b = (cy * ss - sy * sc) / det;
            const double gain = std::hypot(a, b) / 0.020;
            qInfo("device settings %s: COP ap gain %.4f", set ? "set" : "absent", gain);
            QVERIFY(std::abs(gain - (set ? 1.0 : 0.238 / 0.40)) < 0.002);
            QCOMPARE(rec.metadata.count("imu.height_m"), std::size_t{set ? 1u : 0u});
            if (set) QCOMPARE(rec.metadata.at("imu.height_source"), std::string("the device settings"));
        }
    }
    void aSixAxisPlateAtItsDepth() {
        const auto r = record({"--plate", "six", "--depth", "0.04", "--plate-rate", "200"}, 2);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const Recording& rec = r.trial->recording;
        QCOMPARE(rec.samples(), std::size_t{400});
        QCOMPARE(rec.geometry.at(0).surface_from_origin_down, -0.04);
        // No shear: the depth changes nothing, and the COP is -my/fz, mx/fz of the printed values.
        const CopSeries c = copFromSixAxis(rec.plates[0], rec.geometry[0], 20.0);
        double worst = 0;
        for (std::size_t i = 0; i < c.ap.size(); ++i)
            worst = std::max(worst, std::abs(c.ap[i] - 0.020 * std::sin(2 * M_PI * 0.3 * rec.time[i])));
        // my printed to 0.001 N·m, fz to 0.01 N: |ΔCOP| ≤ (q_m/2 + |COP|·q_f/2)/fz.
        const double bound = (0.0005 + 0.020 * 0.005) / (70 * kG);
        QVERIFY2(worst <= bound, qPrintable(QString("%1 > %2").arg(worst).arg(bound)));
    }
};

QTEST_MAIN(TestSerialRecord)
#include "tst_serial_record.moc"
