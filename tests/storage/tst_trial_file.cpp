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
        // A file that is valid HDF5 but not ours (written here with HDF5 itself: one dataset /x).
        const std::string foreign = dir.filePath("foreign.h5").toStdString();
        {
            const hid_t f = H5Fcreate(foreign.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
            QVERIFY(f >= 0);
            const hsize_t n = 4;
            const double v[4] = {1, 2, 3, 4};
            const hid_t sp = H5Screate_simple(1, &n, nullptr);
            const hid_t ds =
                H5Dcreate2(f, "/x", H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
            QVERIFY(H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) >= 0);
            H5Dclose(ds), H5Sclose(sp), H5Fclose(f);
        }
        try {
            (void)readTrialFile(foreign);
            QFAIL("an HDF5 file that is no trial file was read as one");
        } catch (const ReadError& e) {
            QVERIFY2(QString(e.what()).contains("foreign.h5"), e.what());
        }
        // And our own file beside it reads.
        SimulationParams p;
        p.duration_s = 1;
        const std::string good = dir.filePath("g.h5").toStdString();
        writeTrialFile(good, simulate(p), TrialInfo{}, nullptr);
        QCOMPARE(readTrialFile(good).recording.samples(), std::size_t{100});
    }
    // Trial files store every string fixed-length under the second seal (nothing from HDF5's global
    // heap, whose damage crashes HDF5 under a valid seal). A file of the first format (variable-
    // length strings, first seal; made here from a new one with HDF5 itself) is still read, with
    // the same contents; variable-length strings under the second seal are damage and refused.
    void olderVariableLengthFilesAreReadAndForgedOnesRefused() {
        QTemporaryDir dir;
        SimulationParams sp;
        sp.duration_s = 5;
        const Recording rec = simulate(sp);
        TrialInfo info;
        info.patient_id = "7";
        info.protocol = "romberg";
        info.condition = "ec-firm";
        info.examiner = "Dr Ünal";  // UTF-8 survives both forms
        const TrialResult r = analyze(rec, AnalysisOptions{});
        const std::string path = dir.filePath("new.h5").toStdString();
        writeTrialFile(path, rec, info, &r);
        const TrialFileContents fresh = readTrialFile(path);
        QByteArray bytes = [&] {
            QFile f(QString::fromStdString(path));
            f.open(QIODevice::ReadOnly);
            return f.readAll();
        }();
        const QByteArray seal2 = "\nSWAYLAB-SEAL2 sha256 ";
        const qsizetype at = bytes.lastIndexOf(seal2);
        QVERIFY2(at > 0 && bytes.size() - at == seal2.size() + 65, "the new file has the second seal");
        // The image, with every string attribute and string dataset rewritten variable-length.
        const QString image = dir.filePath("image.h5");
        {
            QFile f(image);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(bytes.left(at));
        }
        const hid_t file = H5Fopen(image.toUtf8().constData(), H5F_ACC_RDWR, H5P_DEFAULT);
        QVERIFY(file >= 0);
        std::vector<std::string> objects;
        H5Ovisit2(
            file, H5_INDEX_NAME, H5_ITER_INC,
            [](hid_t, const char* name, const H5O_info_t*, void* out) -> herr_t {
                static_cast<std::vector<std::string>*>(out)->push_back(name);
                return 0;
            },
            &objects, H5O_INFO_BASIC);
        const hid_t vlen = H5Tcopy(H5T_C_S1);
        H5Tset_size(vlen, H5T_VARIABLE);
        H5Tset_cset(vlen, H5T_CSET_UTF8);
        auto fixedText = [](hid_t type, const char* p) {
            return std::string(p, strnlen(p, H5Tget_size(type)));
        };
        int converted = 0;
        for (const std::string& o : objects) {
            const hid_t obj = H5Oopen(file, o.c_str(), H5P_DEFAULT);
            H5O_info_t oi;
            H5Oget_info2(obj, &oi, H5O_INFO_BASIC | H5O_INFO_NUM_ATTRS);
            std::vector<std::pair<std::string, std::string>> attrs;
            for (hsize_t k = 0; k < oi.num_attrs; ++k) {
                // In creation order where the file keeps it (as the writer made them), else by name.
                hid_t a =
                    H5Aopen_by_idx(obj, ".", H5_INDEX_CRT_ORDER, H5_ITER_INC, k, H5P_DEFAULT, H5P_DEFAULT);
                if (a < 0)
                    a = H5Aopen_by_idx(obj, ".", H5_INDEX_NAME, H5_ITER_INC, k, H5P_DEFAULT, H5P_DEFAULT);
                const hid_t t = H5Aget_type(a);
                if (H5Tget_class(t) == H5T_STRING && H5Tis_variable_str(t) == 0) {
                    std::string buf(H5Tget_size(t), '\0');
                    H5Aread(a, t, buf.data());
                    char name[256];
                    H5Aget_name(a, sizeof name, name);
                    attrs.emplace_back(name, fixedText(t, buf.data()));
                }
                H5Tclose(t);
                H5Aclose(a);
            }
            for (const auto& [name, value] : attrs) {
                H5Adelete(obj, name.c_str());
                const hid_t space = H5Screate(H5S_SCALAR);
                const hid_t a = H5Acreate2(obj, name.c_str(), vlen, space, H5P_DEFAULT, H5P_DEFAULT);
                const char* p = value.c_str();
                H5Awrite(a, vlen, &p);
                H5Aclose(a);
                H5Sclose(space);
                ++converted;
            }
            H5Oclose(obj);
            if (oi.type != H5O_TYPE_DATASET) continue;
            const hid_t ds = H5Dopen2(file, o.c_str(), H5P_DEFAULT);
            const hid_t t = H5Dget_type(ds);
            if (H5Tget_class(t) == H5T_STRING && H5Tis_variable_str(t) == 0) {
                const hid_t space = H5Dget_space(ds);
                const hssize_t n = H5Sget_simple_extent_npoints(space);
                const std::size_t size = H5Tget_size(t);
                std::string buf(static_cast<std::size_t>(n) * size, '\0');
                H5Dread(ds, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data());
                std::vector<std::string> values;
                for (hssize_t k = 0; k < n; ++k) values.push_back(fixedText(t, buf.data() + k * size));
                H5Dclose(ds);
                H5Ldelete(file, o.c_str(), H5P_DEFAULT);
                const hid_t nds =
                    H5Dcreate2(file, o.c_str(), vlen, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
                std::vector<const char*> ptrs;
                for (const auto& v : values) ptrs.push_back(v.c_str());
                if (n > 0) H5Dwrite(nds, vlen, H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data());
                H5Dclose(nds);
                H5Sclose(space);
                ++converted;
            } else {
                H5Dclose(ds);
            }
            H5Tclose(t);
        }
        H5Tclose(vlen);
        H5Fclose(file);
        QVERIFY2(converted > 20, qPrintable(QString::number(converted)));
        QByteArray legacy = [&] {
            QFile f(image);
            f.open(QIODevice::ReadOnly);
            return f.readAll();
        }();
        auto sealed = [&](const QByteArray& magic) {
            return legacy + magic + QCryptographicHash::hash(legacy, QCryptographicHash::Sha256).toHex() +
                   "\n";
        };
        auto save = [&](const QString& name, const QByteArray& b) {
            QFile f(dir.filePath(name));
            f.open(QIODevice::WriteOnly);
            f.write(b);
            return dir.filePath(name).toStdString();
        };
        // The first form, first seal: read (in a child process first), the same contents.
        const TrialFileContents old = readTrialFile(save("old.h5", sealed("\nSWAYLAB-SEAL sha256 ")));
        QCOMPARE(old.info.uuid, fresh.info.uuid);
        QCOMPARE(old.info.condition, std::string("ec-firm"));
        QCOMPARE(old.info.examiner, std::string("Dr Ünal"));
        // (The conversion above re-creates the attributes, so their order may differ: compared as sets.)
        auto sorted = [](auto v) {
            std::sort(v.begin(), v.end());
            return v;
        };
        QCOMPARE(sorted(old.conventions), sorted(fresh.conventions));
        QCOMPARE(old.recording.samples(), fresh.recording.samples());
        QCOMPARE(old.measures.size(), fresh.measures.size());
        for (std::size_t k = 0; k < old.measures.size(); ++k) {
            QCOMPARE(old.measures[k].id, fresh.measures[k].id);
            QCOMPARE(old.measures[k].unit, fresh.measures[k].unit);
            QCOMPARE(old.measures[k].value.has_value(), fresh.measures[k].value.has_value());
            if (old.measures[k].value) QCOMPARE(*old.measures[k].value, *fresh.measures[k].value);
        }
        // Variable-length strings under the second seal: damage, refused before any is read.
        try {
            (void)readTrialFile(save("forged.h5", sealed(seal2)));
            QFAIL("a variable-length string under the second seal was read");
        } catch (const ReadError& e) {
            QVERIFY2(std::string(e.what()).find("variable-length string in a file sealed as having none") !=
                         std::string::npos,
                     e.what());
        }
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
