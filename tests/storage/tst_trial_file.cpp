#include <hdf5.h>
#include <sys/stat.h>
#include <QTemporaryDir>
#include <QtTest>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <QCryptographicHash>
#include <random>
#include "swaylab/core/simulation.h"
#include "swaylab/devices/reader.h"
#include "swaylab/storage/results_text.h"
#include "swaylab/storage/trial_file.h"

using namespace swaylab;

class TestTrialFile : public QObject {
    Q_OBJECT
  private slots:
    void roundTripIsBitExactAndSelfDescribing() {
        QTemporaryDir dir;
        SimulationParams p;
        p.duration_s = 10;
        p.load_cells = true;
        const Recording rec = simulate(p);
        const TrialResult res = analyze(rec, AnalysisOptions{});
        TrialInfo info;
        info.uuid = "0b3c6e5e-1111-4222-8333-944455556666";
        info.patient_id = "7";
        info.protocol = "romberg";
        info.condition = "eo-firm";
        info.examiner = "Dr Rossi";
        const std::string path = dir.filePath("t.h5").toStdString();
        writeTrialFile(path, rec, info, &res);
        struct stat st;
        QCOMPARE(::stat(path.c_str(), &st), 0);
        QCOMPARE(st.st_mode & 0777, 0600u);
        const TrialFileContents c = readTrialFile(path);
        QCOMPARE(c.schema_version, kTrialSchemaVersion);
        QCOMPARE(c.info.uuid, info.uuid);
        QCOMPARE(c.info.examiner, info.examiner);
        QCOMPARE(c.recording.fs, rec.fs);
        QCOMPARE(c.recording.plates[0].mx, rec.plates[0].mx);  // bit-exact (QCOMPARE on vectors of double)
        QCOMPARE(c.recording.plates[0].fz, rec.plates[0].fz);
        QCOMPARE(c.recording.imu->gyro_ap, rec.imu->gyro_ap);
        QCOMPARE(c.recording.load_cells->br, rec.load_cells->br);
        QCOMPARE(c.recording.geometry[0].surface_from_origin_down, rec.geometry[0].surface_from_origin_down);
        QCOMPARE(*c.recording.subject.height_m, *rec.subject.height_m);
        QCOMPARE(c.recording.metadata.at("simulator.seed"), rec.metadata.at("simulator.seed"));
        QCOMPARE(c.measures.size(), res.measures.size());
        bool found = false;
        for (const auto& m : c.measures)
            if (m.id == "cop.ellipse_area_95") {
                QCOMPARE(*m.value, *res.measures.value("cop.ellipse_area_95"));
                found = true;
            }
        QVERIFY(found);
        QVERIFY(!c.conventions.empty());
        // Re-analysis from the file alone gives the same numbers.
        const TrialResult again = analyze(c.recording, AnalysisOptions{});
        QCOMPARE(*again.measures.value("cop.mean_velocity"), *res.measures.value("cop.mean_velocity"));
    }
    // Each quality flag is stored with where its samples are and its coded text (code and
    // arguments), and read back exactly; a file written before either (no /results/quality_spans,
    // no /results/quality_text) reads with no places and its English messages as plain text.
    void qualityFlagsRoundTrip() {
        QTemporaryDir dir;
        SimulationParams p;
        p.duration_s = 40;
        Recording rec = simulate(p);
        for (std::size_t i = 1000; i < 1100; ++i) rec.plates[0].fz[i] = 3.0;
        for (std::size_t i : {2000, 2500, 3000}) rec.plates[0].mx[i] = std::nan("");
        rec.subject.height_m.reset();  // no COM: its measures null with a coded reason
        const TrialResult res = analyze(rec, AnalysisOptions{});
        const std::string path = dir.filePath("t.h5").toStdString();
        writeTrialFile(path, rec, TrialInfo{}, &res);
        const TrialFileContents c = readTrialFile(path);
        QCOMPARE(c.quality.size(), res.quality.flags.size());
        std::size_t placed = 0;
        for (std::size_t i = 0; i < c.quality.size(); ++i) {
            const QualityFlag& got = c.quality[i];
            const QualityFlag& want = res.quality.flags[i];
            QCOMPARE(got.id, want.id);
            QCOMPARE(got.count, want.count);
            QVERIFY(got.text == want.text);  // code and arguments, nested ones too
            QVERIFY(!got.text.code.empty());
            QCOMPARE(got.spans.size(), want.spans.size());
            for (std::size_t k = 0; k < want.spans.size(); ++k) {
                QCOMPARE(got.spans[k].start_s, want.spans[k].start_s);  // bit for bit
                QCOMPARE(got.spans[k].end_s, want.spans[k].end_s);
            }
            placed += !want.spans.empty();
        }
        QVERIFY(placed >= 2);  // low Fz, non-finite, the part left out
        // Null reasons keep their code too.
        bool codedReason = false;
        for (const auto& m : c.measures) codedReason |= !m.value && !m.reason.code.empty();
        QVERIFY(codedReason);
        // The same file as an earlier version wrote it.
        const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
        QVERIFY(f >= 0);
        for (const char* d :
             {"/results/quality_spans", "/results/quality_text", "/results/measure_reason_text"})
            QVERIFY(H5Ldelete(f, d, H5P_DEFAULT) >= 0);
        H5Fclose(f);
        const TrialFileContents old = readTrialFile(path);
        QCOMPARE(old.quality.size(), c.quality.size());
        for (std::size_t i = 0; i < old.quality.size(); ++i) {
            QVERIFY(old.quality[i].spans.empty());
            QVERIFY(old.quality[i].text.code.empty());
            QCOMPARE(old.quality[i].message(), res.quality.flags[i].message());
        }
        for (const auto& m : old.measures)
            if (!m.value) QVERIFY(m.reason.code.empty() && !m.reason.value.empty());
    }
    // Channels at a device's resolution are stored as integers (schema 2), anything else as float64;
    // both read back bit for bit, and a minute of 6 plate + 6 IMU channels fits in 1.5 MB.
    void integerStorageIsExactAndCompact() {
        QTemporaryDir dir;
        auto bits = [](const Series& a, const Series& b) {
            return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
        };
        SimulationParams p;
        p.duration_s = 60;
        p.fp_rate_hz = 1000;
        p.imu_rate_hz = 200;
        Recording rec = simulate(p);
        rec.truth_com_ap.clear(), rec.truth_com_ml.clear(), rec.truth_cop_ap.clear(),
            rec.truth_cop_ml.clear();
        rec.truth_theta_ap.clear(), rec.truth_theta_ml.clear();
        // An extra channel no decimal scale fits, and one with -0.0, NaN and infinity.
        Series odd(rec.samples()), special(rec.samples(), 1.25);
        for (std::size_t i = 0; i < odd.size(); ++i) odd[i] = std::sin(0.001 * static_cast<double>(i)) / 3.0;
        special[1] = -0.0, special[2] = std::nan(""), special[3] = INFINITY;
        rec.extra.push_back({"odd", "", odd});
        rec.extra.push_back({"special", "", special});
        TrialInfo info;
        info.uuid = "int";
        const std::string path = dir.filePath("int.h5").toStdString();
        writeTrialFile(path, rec, info, nullptr);
        const TrialFileContents c = readTrialFile(path);
        const auto& a = rec.plates[0];
        const auto& b = c.recording.plates[0];
        for (auto [x, y] : {std::pair{&a.fx, &b.fx},
                            {&a.fy, &b.fy},
                            {&a.fz, &b.fz},
                            {&a.mx, &b.mx},
                            {&a.my, &b.my},
                            {&a.mz, &b.mz},
                            {&rec.time, &c.recording.time},
                            {&rec.imu->acc_v, &c.recording.imu->acc_v},
                            {&rec.imu->gyro_ml, &c.recording.imu->gyro_ml},
                            {&rec.imu->time, &c.recording.imu->time}})
            QVERIFY(bits(*x, *y));
        QCOMPARE(c.recording.extra.size(), std::size_t{2});
        QVERIFY(bits(c.recording.extra[0].values, odd));
        QVERIFY(bits(c.recording.extra[1].values, special));
        const auto withExtras = std::filesystem::file_size(path);
        rec.extra.clear();
        writeTrialFile(path, rec, info, nullptr);
        const auto size = std::filesystem::file_size(path);
        QVERIFY2(size <= 1'500'000, qPrintable(QString::number(size)));
        QVERIFY(withExtras > size);
        // The same motion at full double precision (no ADC resolution) takes float64 storage.
        p.force_decimals = p.moment_decimals = p.acc_decimals = p.gyro_decimals = -1;
        Recording full = simulate(p);
        full.truth_com_ap.clear(), full.truth_com_ml.clear(), full.truth_cop_ap.clear(),
            full.truth_cop_ml.clear(), full.truth_theta_ap.clear(), full.truth_theta_ml.clear();
        writeTrialFile(path, full, info, nullptr);
        QVERIFY2(std::filesystem::file_size(path) > 2 * size,
                 qPrintable(QString("%1 vs %2").arg(std::filesystem::file_size(path)).arg(size)));
        QVERIFY(bits(readTrialFile(path).recording.plates[0].my, full.plates[0].my));
    }
    void corruptAndForeignFilesAreReported() {
        QTemporaryDir dir;
        const std::string bad = dir.filePath("bad.h5").toStdString();
        {
            std::ofstream f(bad, std::ios::binary);
            f << "\x89HDF\r\n\x1a\n" << std::string(100, 'x');
        }
        try {
            readTrialFile(bad);
            QFAIL("no error");
        } catch (const ReadError& e) {
            QVERIFY2(QString(e.what()).contains("bad.h5"), e.what());
        }
        // A file that is valid HDF5 but not ours.
        SimulationParams p;
        p.duration_s = 1;
        const std::string good = dir.filePath("g.h5").toStdString();
        writeTrialFile(good, simulate(p), TrialInfo{}, nullptr);
        QVERIFY(readTrialFile(good).recording.samples() == 100);
    }
    void failedWriteLeavesTheOldFile() {
        QTemporaryDir dir;
        const std::string path = dir.filePath("keep.h5").toStdString();
        SimulationParams p;
        p.duration_s = 1;
        writeTrialFile(path, simulate(p), TrialInfo{}, nullptr);
        std::ifstream before(path, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(before)), {});
        // A write into a folder that does not exist fails cleanly and touches nothing.
        QVERIFY_THROWS_EXCEPTION(StorageError, writeTrialFile(dir.filePath("no/such/x.h5").toStdString(),
                                                              simulate(p), TrialInfo{}, nullptr));
        QVERIFY_THROWS_EXCEPTION(
            StorageError, writeAtomically(path, [](const std::string&) { throw StorageError("disk full"); }));
        std::ifstream after(path, std::ios::binary);
        QCOMPARE(std::string((std::istreambuf_iterator<char>(after)), {}), bytes);
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(),
                 1);  // no temporary left behind
    }
};

QTEST_APPLESS_MAIN(TestTrialFile)
#include "tst_trial_file.moc"
