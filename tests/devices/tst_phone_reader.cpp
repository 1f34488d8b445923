// Smartphone IMU exports (phyphox, Sensor Logger) written from a simulated trunk IMU in each export
// variant: the reader's resampled, axis-mapped recording must give the simulator's true sway angle
// (≤ 0.05° RMS), whatever the separators, decimal mark, language of the names and units.
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <numbers>

#include "com_truth.h"
#include "phone_fixtures.h"
#include "separate_entry.h"
#include "swaylab/core/analysis.h"
#include "swaylab/core/dsp.h"
#include "swaylab/core/simulation.h"
#include "swaylab/devices/clock.h"
#include "swaylab/devices/reader.h"

using namespace swaylab;
using namespace phone_fixture;

namespace {
Recording simulatedTrunk() {
    SimulationParams p;
    p.duration_s = 40;
    p.imu_rate_hz = 400;  // sampled by the "phone" at irregular times from this
    p.seed = 11;
    return simulate(p);
}

// RMS difference [deg] between the analysed sway angle of `read` (uniform from its grid's start
// `t0` in the source's time) and the simulator's truth, both about their means, edges left out.
std::pair<double, double> angleErrorDeg(const Recording& truth, const Recording& read, double t0) {
    AnalysisOptions o;
    o.height_m = 1.70;
    const TrialResult r = analyze(read, o);
    if (!r.imu) return {INFINITY, INFINITY};
    const auto& s = *r.imu;
    Series ta, tm;
    const double tfs = truth.imu->fs;  // the simulator's truth is sampled with its IMU
    for (std::size_t i = 0; i < s.theta_ap.size(); ++i) {
        const double x = (t0 + static_cast<double>(i) / s.fs) * tfs;
        const auto j = std::min(static_cast<std::size_t>(x), truth.truth_theta_ap.size() - 2);
        const double w = x - static_cast<double>(j);
        ta.push_back(truth.truth_theta_ap[j] + w * (truth.truth_theta_ap[j + 1] - truth.truth_theta_ap[j]));
        tm.push_back(truth.truth_theta_ml[j] + w * (truth.truth_theta_ml[j + 1] - truth.truth_theta_ml[j]));
    }
    ta = dsp::demeaned(ta), tm = dsp::demeaned(tm);
    const Series a = dsp::demeaned(s.theta_ap), m = dsp::demeaned(s.theta_ml);
    const std::size_t edge = static_cast<std::size_t>(2 * s.fs), n = a.size();
    double ea = 0, em = 0;
    for (std::size_t i = edge; i + edge < n; ++i) {
        ea += (a[i] - ta[i]) * (a[i] - ta[i]);
        em += (m[i] - tm[i]) * (m[i] - tm[i]);
    }
    const double k = 180 / std::numbers::pi / std::sqrt(static_cast<double>(n - 2 * edge));
    return {std::sqrt(ea) * k, std::sqrt(em) * k};
}

double gridStart(const Recording& r) {
    const std::string& t = r.metadata.at("imu.timing");
    const auto at = t.find("from ");
    return std::stod(t.substr(at + 5));
}
}  // namespace

class TestPhoneReader : public QObject {
    Q_OBJECT
    Recording sim_ = simulatedTrunk();

  private slots:
    // phyphox's five CSV formats, localised names and units, a folder, a zip and one combined file.
    void phyphoxVariantsGiveTheTrueAngle_data() {
        QTest::addColumn<char>("sep");
        QTest::addColumn<bool>("decimalComma");
        QTest::addColumn<QString>("time");
        QTest::addColumn<QString>("acc");
        QTest::addColumn<QString>("gyro");
        QTest::addColumn<bool>("deg");
        QTest::addColumn<QString>("placement");
        QTest::addColumn<QString>("form");  // folder, zip
        QTest::newRow("comma, point, English") << ',' << false << "Time (s)"
                                               << "Acceleration %1 (m/s^2)"
                                               << "Gyroscope %1 (rad/s)" << false << "lower-back"
                                               << "folder";
        QTest::newRow("tab, point") << '\t' << false << "Time (s)"
                                    << "Acceleration %1 (m/s^2)"
                                    << "Gyroscope %1 (rad/s)" << false << "lower-back"
                                    << "zip";
        QTest::newRow("semicolon, point, deg/s") << ';' << false << "Time (s)"
                                                 << "Accel_%1 (m/s^2)"
                                                 << "Gyro %1 (deg/s)" << true << "lower-back"
                                                 << "folder";
        QTest::newRow("tab, comma, German") << '\t' << true << "Zeit (s)"
                                            << "Beschleunigung %1 (m/s^2)"
                                            << "Gyroskop %1 (rad/s)" << false << "lower-back"
                                            << "zip";
        QTest::newRow("semicolon, comma, French, °/s, sternum")
            << ';' << true << "Temps (s)" << QString::fromUtf8("Accélération %1 (m/s²)")
            << QString::fromUtf8("Gyroscope %1 (°/s)") << true << "sternum"
            << "folder";
    }
    void phyphoxVariantsGiveTheTrueAngle() {
        QFETCH(char, sep);
        QFETCH(bool, decimalComma);
        QFETCH(QString, time);
        QFETCH(QString, acc);
        QFETCH(QString, gyro);
        QFETCH(bool, deg);
        QFETCH(QString, placement);
        QFETCH(QString, form);
        const std::string spec = phoneAxesFor("", placement.toStdString());
        // Each sensor on its own irregular clock: ~100 Hz with ±2 ms jitter, the gyroscope 7 ms late.
        const auto a = phoneSamples(sim_, spec, 100, 0.002, 0.0031, 1);
        const auto g = phoneSamples(sim_, spec, 100, 0.002, 0.0101, 2);
        Style st;
        st.sep = sep;
        st.decimalComma = decimalComma;
        st.time = time;
        st.acc = acc;
        st.gyro = gyro;
        st.degPerSecond = deg;
        // Linear Acceleration (without g) beside it must not be taken for the acceleration.
        std::vector<Sample> lin = a;
        for (Sample& s : lin) s.acc = {0.01 * s.acc[0], 0.01 * s.acc[1], 0.01 * s.acc[2]};
        Style lst = st;
        lst.acc = "Linear " + st.acc;
        QTemporaryDir dir;
        const std::vector<std::pair<std::string, QByteArray>> entries = {
            {"Accelerometer.csv", phyphoxCsv(a, st, false)},
            {"Gyroscope.csv", phyphoxCsv(g, st, true)},
            {"Linear Acceleration.csv", phyphoxCsv(lin, lst, false)},
            {"meta/device.csv", "\"property\",\"value\"\n\"deviceModel\",\"Pixel\"\n"},
            {"meta/time.csv", "\"event\",\"experiment time\",\"system time\",\"system time text\"\n"}};
        const QString path = writeExport(dir.filePath("export"), entries, form);
        QVERIFY(!path.isEmpty());
        ReadOptions ro;
        ro.imu_placement = placement.toStdString();
        const Recording r = readRecording(path.toStdString(), ro);
        QVERIFY(r.imu && r.imu->hasGyro());
        QCOMPARE(r.imu->fs, 100.0);
        QCOMPARE(r.metadata.at("source.format"), std::string("phone export (phyphox)"));
        QVERIFY2(r.metadata.at("imu.gravity").find("Accelerometer.csv") != std::string::npos,
                 r.metadata.at("imu.gravity").c_str());
        const auto [ap, ml] = angleErrorDeg(sim_, r, gridStart(r));
        qInfo("sway angle RMS error vs truth: ap %.4f°, ml %.4f°", ap, ml);
        QVERIFY2(ap <= 0.05 && ml <= 0.05, qPrintable(QString("ap %1°, ml %2°").arg(ap).arg(ml)));
        // The wrong placement is caught by gravity, not silently analysed.
        ro.imu_placement = placement == "sternum" ? "lower-back" : "sternum";
        const Recording wrong = readRecording(path.toStdString(), ro);
        const auto [wap, wml] = angleErrorDeg(sim_, wrong, gridStart(wrong));
        QVERIFY2(wap > 0.1 || wml > 0.1, "the other placement must not give the same angles");
    }

    // Sensor Logger on an iPhone: Accelerometer.csv without gravity plus Gravity.csv, both in iOS's
    // inertial-force sign, the gyroscope in rad/s, stamps in ns since the epoch, each file its own start.
    void sensorLoggerAccelerometerPlusGravity() {
        const std::string spec = phoneAxesFor("", "lower-back");
        const auto a = phoneSamples(sim_, spec, 100, 0.0005, 0.002, 3);
        const auto g = phoneSamples(sim_, spec, 100, 0.0005, 0.0052, 4);
        std::array<double, 3> gravity{};
        for (const Sample& s : a)
            for (std::size_t k = 0; k < 3; ++k) gravity[k] += s.acc[k] / static_cast<double>(a.size());
        std::vector<Sample> gv = a;
        for (Sample& s : gv) s.acc = gravity;
        const std::int64_t epoch = 1760565906248623000;
        QTemporaryDir dir;
        const std::vector<std::pair<std::string, QByteArray>> entries = {
            {"Accelerometer.csv", sensorLoggerCsv(a, epoch, &gravity, false, -1)},
            {"Gravity.csv", sensorLoggerCsv(gv, epoch, nullptr, false, -1)},
            {"Gyroscope.csv", sensorLoggerCsv(g, epoch, nullptr, true, 1)},
            {"Metadata.csv", "version,device name,recording time,platform\n1.40,iPhone,2025-10-15,ios\n"}};
        for (const char* form : {"folder", "zip"}) {
            const QString path = writeExport(dir.filePath(QString("sl-") + form), entries, form);
            QVERIFY(!path.isEmpty());
            const Recording r = readRecording(path.toStdString(), {});
            QCOMPARE(r.metadata.at("source.format"), std::string("phone export (Sensor Logger)"));
            QVERIFY2(r.metadata.at("imu.gravity").find("negated") != std::string::npos,
                     r.metadata.at("imu.gravity").c_str());
            const auto [ap, ml] = angleErrorDeg(sim_, r, gridStart(r));
            qInfo("%s: sway angle RMS error vs truth: ap %.4f°, ml %.4f°", form, ap, ml);
            // The grid's zero in Unix time, from the ns stamps: for a plate recorded apart. Its
            // start is printed from the earliest stamp, with 4 decimals.
            QVERIFY(clockEpoch(r));
            const double first = std::min({a.front().t, g.front().t, gv.front().t});
            QVERIFY2(std::abs(*clockEpoch(r) - (1760565906.248623 + first + gridStart(r))) < 1e-4,
                     r.metadata.at(kClockEpochKey).c_str());
            QVERIFY2(ap <= 0.05 && ml <= 0.05, qPrintable(QString("ap %1°, ml %2°").arg(ap).arg(ml)));
        }
        // Without Gravity.csv: a one-line refusal naming the missing gravity.
        QFile::remove(dir.filePath("sl-folder/Gravity.csv"));
        try {
            (void)readRecording(dir.filePath("sl-folder").toStdString(), {});
            QFAIL("a gravity-free acceleration alone was analysed");
        } catch (const ReadError& e) {
            QVERIFY2(QString(e.what()).contains("Accelerometer.csv: acceleration without gravity"), e.what());
        }
    }

    // The real iPhone 12 export (Accelerometer.csv without gravity, Gyroscope.csv): a one-line refusal
    // that names the missing gravity, from the library and from the CLI; never a crash.
    void realSensorLoggerExportWithoutGravity() {
        SWAYLAB_SEPARATE_ENTRY();
        const QString dir = QStringLiteral(SWAYLAB_SHARED_DATA) + "/phone/sensor-logger-iphone12";
        if (!QFileInfo::exists(dir + "/Accelerometer.csv")) QSKIP("../shared/data/phone is not there");
        try {
            (void)readRecording(dir.toStdString(), {});
            QFAIL("read without gravity");
        } catch (const ReadError& e) {
            QVERIFY2(QString(e.what()).contains("without gravity") &&
                         QString(e.what()).contains("TotalAcceleration"),
                     e.what());
        }
        QProcess p;
        p.start(SWAYLAB_CLI, {"analyze", dir});
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QCOMPARE(p.exitCode(), 1);
        const QByteArray err = p.readAllStandardError();
        QCOMPARE(err.count('\n'), 1);
        QVERIFY2(err.contains("Accelerometer.csv: acceleration without gravity"), err.constData());
    }

    // `convert` of an IMU recorded alone writes one row per sample: the raw channels, the
    // tilt-corrected angle and the IMU COM (the height given).
    void convertOfAnImuAloneHasOneRowPerSample() {
        const std::string spec = phoneAxesFor("", "lower-back");
        Style st;
        QTemporaryDir dir;
        const QString path = dir.filePath("phone");
        QVERIFY(writeFile(path + "/Accelerometer.csv",
                          phyphoxCsv(phoneSamples(sim_, spec, 100, 0.002, 0, 5), st, false)));
        QVERIFY(writeFile(path + "/Gyroscope.csv",
                          phyphoxCsv(phoneSamples(sim_, spec, 100, 0.002, 0, 6), st, true)));
        const std::size_t n = readRecording(path.toStdString(), {}).imu->size();
        QProcess a;  // a folder is an input of analyze as of every command
        a.start(SWAYLAB_CLI, {"analyze", path, "--json"});
        QVERIFY(a.waitForFinished(60000));
        QVERIFY2(a.exitCode() == 0 && a.readAllStandardOutput().contains("imu.sway_angle_rms.ap"),
                 a.readAllStandardError().constData());
        QProcess p;
        p.start(SWAYLAB_CLI, {"convert", path, dir.filePath("out.csv"), "--height-cm", "170"});
        QVERIFY(p.waitForFinished(60000));
        QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
        QFile f(dir.filePath("out.csv"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = f.readAll().trimmed().split('\n');
        QCOMPARE(static_cast<std::size_t>(lines.size()), n + 1);
        const QList<QByteArray> head = lines[0].split(',');
        for (const char* c :
             {"time[s]", "acc_ap[m/s^2]", "gyro_ml[rad/s]", "imu_angle_ap[rad]", "imu_com_ml[m]"})
            QVERIFY2(head.contains(c), lines[0].constData());
        const qsizetype angle = head.indexOf("imu_angle_ap[rad]");
        for (qsizetype i = 1; i < lines.size(); i += 97) {
            bool ok = false;
            lines[i].split(',')[angle].toDouble(&ok);
            QVERIFY2(ok, lines[i].constData());
        }
    }

    // A phone started 2.5 s after a plate whose logger writes Unix time: the phyphox export's
    // meta/time.csv (as real phyphox exports write it) puts both on one clock, the IMU is placed by
    // it and the offset recorded; the IMU COM then follows the true COM. Taken to start together
    // (a plate without a clock), the IMU COM is 2.5 s off; --imu-offset gives the same as the clocks.
    void phoneBesideAPlateIsAlignedByTheClocks() {
        const double plateEpoch = 1767600000.125, late = 2.5;
        QTemporaryDir dir;
        // The plate: the simulator's forces with Unix-time stamps, as a text export.
        QByteArray plate = "time[s],fx[N],fy[N],fz[N],mx[N.m],my[N.m],mz[N.m]\n";
        const SixAxis& s = sim_.plates[0];
        for (std::size_t i = 0; i < sim_.samples(); ++i) {
            plate += QByteArray::number(plateEpoch + static_cast<double>(i) / sim_.fs, 'f', 6);
            for (const Series* c : {&s.fx, &s.fy, &s.fz, &s.mx, &s.my, &s.mz})
                plate += "," + QByteArray::number((*c)[i], 'g', 17);
            plate += "\n";
        }
        QVERIFY(writeFile(dir.filePath("plate.csv"), plate));
        // The phone: experiment time 0 at plate time 2.5 s.
        const std::string spec = phoneAxesFor("", "lower-back");
        auto a = phoneSamples(sim_, spec, 100, 0.002, late + 0.004, 7);
        auto g = phoneSamples(sim_, spec, 100, 0.002, late + 0.009, 8);
        for (auto* v : {&a, &g})
            for (Sample& x : *v) x.t -= late;
        Style st;
        st.sep = '\t';
        const QByteArray timeCsv =
            "\"event\"\t\"experiment time\"\t\"system time\"\t\"system time text\"\n"
            "\"START\"\t0.000000000000000E0\t" +
            QByteArray::number(plateEpoch + late, 'E', 15) + "\t\"2026-01-05 09:00:02.625 UTC+01:00\"\n";
        const QString phone = writeExport(dir.filePath("phone"),
                                          {{"Accelerometer.csv", phyphoxCsv(a, st, false)},
                                           {"Gyroscope.csv", phyphoxCsv(g, st, true)},
                                           {"meta/time.csv", timeCsv}},
                                          "zip");
        QVERIFY(!phone.isEmpty());
        const Recording plateRec = readRecording(dir.filePath("plate.csv").toStdString(), {});
        QCOMPARE(plateRec.time.front(), 0.0);
        QVERIFY(clockEpoch(plateRec) && std::abs(*clockEpoch(plateRec) - plateEpoch) < 1e-6);
        const Recording phoneRec = readRecording(phone.toStdString(), {});
        const double t0 = gridStart(phoneRec);  // printed with 4 decimals
        QVERIFY(clockEpoch(phoneRec) && std::abs(*clockEpoch(phoneRec) - (plateEpoch + late + t0)) < 1e-4);

        Recording both = plateRec;
        const ImuPlacement pl = attachImu(both, phoneRec, "plate.csv", "phone.zip");
        QVERIFY2(std::abs(pl.offset_s - (late + t0)) < 1e-4, qPrintable(QString::number(pl.offset_s)));
        QVERIFY2(both.metadata.at("imu.alignment").find("one clock") != std::string::npos,
                 both.metadata.at("imu.alignment").c_str());
        QVERIFY(std::abs(std::stod(both.metadata.at("imu.offset_s")) - pl.offset_s) < 1e-6);
        AnalysisOptions o;
        o.height_m = sim_.subject.height_m;
        o.mass_kg = sim_.subject.mass_kg;
        const TrialResult r = analyze(both, o);
        QVERIFY(r.quality.has("imu_offset") && r.quality.has("imu_partial"));
        const double byClock = com_truth::imuComRms(r, sim_);
        Recording together = plateRec;
        together.metadata.erase(kClockEpochKey);  // a plate without a clock
        const ImuPlacement first = attachImu(together, phoneRec, "plate.csv", "phone.zip");
        QCOMPARE(first.offset_s, 0.0);
        QVERIFY2(together.metadata.at("imu.alignment").find("the plate gives no absolute clock") !=
                     std::string::npos,
                 together.metadata.at("imu.alignment").c_str());
        const double byStart = com_truth::imuComRms(analyze(together, o), sim_);
        qInfo("IMU COM RMS error vs truth: aligned by the clocks %.3f mm, by the first samples %.3f mm",
              byClock * 1e3, byStart * 1e3);
        QVERIFY(byClock < 1e-3);
        QVERIFY(byStart > 5 * byClock);
        // The CLI: analyze IN --imu gives the same IMU measures by the clocks and by --imu-offset.
        auto cli = [&](QStringList extra) {
            QProcess p;
            p.start(SWAYLAB_CLI, QStringList{"analyze", dir.filePath("plate.csv"), "--imu", phone, "--json",
                                             "--height-cm", "170", "--mass-kg", "70"} +
                                     extra);
            p.waitForFinished(60000);
            return std::make_pair(p.exitCode(), p.readAllStandardOutput() + p.readAllStandardError());
        };
        const auto [c1, byClocks] = cli({});
        QVERIFY2(c1 == 0 && byClocks.contains("imu_offset"), byClocks.left(400).constData());
        const auto [c2, byOffset] =
            cli({"--imu-offset", QString::fromStdString(both.metadata.at("imu.offset_s"))});
        QVERIFY2(c2 == 0, byOffset.constData());
        auto rms = [](const QByteArray& json) {
            const qsizetype at = json.indexOf("\"imu.sway_angle_rms.ap\"");
            return json.mid(at, 120);
        };
        QCOMPARE(rms(byOffset), rms(byClocks));
        // convert: the IMU's columns where it recorded, empty cells before.
        QProcess cv;
        cv.start(SWAYLAB_CLI, {"convert", dir.filePath("plate.csv"), dir.filePath("both.csv"), "--imu", phone,
                               "--height-cm", "170", "--mass-kg", "70"});
        QVERIFY(cv.waitForFinished(60000));
        QVERIFY2(cv.exitCode() == 0, cv.readAllStandardError().constData());
        QFile out(dir.filePath("both.csv"));
        QVERIFY(out.open(QIODevice::ReadOnly));
        const QList<QByteArray> rows = out.readAll().trimmed().split('\n');
        const qsizetype com = rows[0].split(',').indexOf("imu_com_ap[m]");
        const qsizetype angle = rows[0].split(',').indexOf("imu_angle_ap[rad]");
        QVERIFY2(com > 0 && angle > 0, rows[0].constData());
        for (int i : {100, 240, 260, 2000}) {  // plate rows at 1.0, 2.4, 2.6 and 20 s
            const QList<QByteArray> cells = rows[i + 1].split(',');
            const bool recorded = i >= 252;  // the IMU's first grid sample at 2.507 s
            QVERIFY2(cells[com].isEmpty() != recorded && cells[angle].isEmpty() != recorded,
                     rows[i + 1].constData());
        }
        const auto [c3, apart] = cli({"--imu-offset", "100"});  // after the plate's 40 s
        QCOMPARE(c3, 1);
        QVERIFY2(
            apart.contains("phone.zip: its samples") && apart.contains("do not overlap the plate recording"),
            apart.constData());
    }

    // phyphox's meta/time.csv in its separators and decimal marks gives the clock's zero; one paused
    // and restarted (two STARTs: the experiment time stops during the pause) gives none.
    void phyphoxTimeFileVariants() {
        const std::string spec = phoneAxesFor("", "lower-back");
        const auto a = phoneSamples(sim_, spec, 100, 0.0, 0.0, 9);
        struct Case {
            const char* sep;
            const char* system;  // the START row's system time as written
        };
        const Case cases[] = {
            {",", "1.767600000125000E9"}, {"\t", "1767600000.125"}, {";", "1,767600000125000E9"}};
        QTemporaryDir dir;
        int k = 0;
        for (const Case& c : cases) {
            const QByteArray s = c.sep;
            const QByteArray time = "\"event\"" + s + "\"experiment time\"" + s +
                                    "\"system time\"\n\"START\"" + s + (s == ";" ? "0,0E0" : "0.0E0") + s +
                                    c.system + "\n";
            Style st;
            st.sep = c.sep[0];
            st.decimalComma = s == ";";
            const QString path = writeExport(
                dir.filePath(QString("e%1").arg(k++)),
                {{"Accelerometer.csv", phyphoxCsv(a, st, false)}, {"meta/time.csv", time}}, "folder");
            const Recording r = readRecording(path.toStdString(), {});
            QVERIFY2(clockEpoch(r), c.system);
            QVERIFY2(std::abs(*clockEpoch(r) - (1767600000.125 + gridStart(r))) < 1e-4, c.system);
        }
        const QByteArray paused =
            "\"event\",\"experiment time\",\"system time\"\n"
            "\"START\",0.0E0,1.767600000125E9\n\"PAUSE\",1.0E1,1.767600010125E9\n"
            "\"START\",1.0E1,1.767600020125E9\n";
        const QString path = writeExport(
            dir.filePath("paused"),
            {{"Accelerometer.csv", phyphoxCsv(a, Style{}, false)}, {"meta/time.csv", paused}}, "folder");
        QVERIFY(!clockEpoch(readRecording(path.toStdString(), {})));
    }

    // Damage: a zip whose entry is cut short, time stamps that go back, cells that are not numbers.
    void damagedExportsGiveAClearError() {
        QTemporaryDir dir;
        Style st;
        const auto a = phoneSamples(sim_, phoneAxesFor("", "lower-back"), 100, 0.001, 0, 7);
        QByteArray csv = phyphoxCsv(a, st, false);
        QVERIFY(writeZip(dir.filePath("ok.zip"), {{"Accelerometer.csv", csv}}));
        QFile z(dir.filePath("ok.zip"));
        QVERIFY(z.open(QIODevice::ReadOnly));
        const QByteArray whole = z.readAll();
        QVERIFY(writeFile(dir.filePath("cut.zip"), whole.left(whole.size() / 2)));
        QList<QByteArray> rows = csv.split('\n');
        std::swap(rows[10], rows[11]);
        QVERIFY(writeFile(dir.filePath("back/Accelerometer.csv"), rows.join('\n')));
        rows = csv.split('\n');
        rows[20] = "0.2,abc,1,2";
        QVERIFY(writeFile(dir.filePath("text/Accelerometer.csv"), rows.join('\n')));
        QVERIFY(QDir().mkpath(dir.filePath("empty")));
        const std::pair<const char*, const char*> cases[] = {
            {"cut.zip", "cut.zip: not a readable zip archive"},
            {"back", "Accelerometer.csv:line 12: time stamps go back"},
            {"text",
             "Accelerometer.csv:line 21, column 'Acceleration x (m/s^2)': expected a number, found 'abc'"},
            {"empty", "empty: is a folder with no phone sensor table"}};
        for (const auto& [name, expected] : cases) {
            try {
                (void)readRecording(dir.filePath(name).toStdString(), {});
                QFAIL(name);
            } catch (const ReadError& e) {
                QVERIFY2(QString(e.what()).contains(expected), e.what());
            }
        }
    }
};

QTEST_GUILESS_MAIN(TestPhoneReader)
#include "tst_phone_reader.moc"
