#include <QTemporaryDir>
#include <QtTest>

#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>

#include "separate_entry.h"
#include "swaylab/core/analysis.h"
#include "swaylab/core/simulation.h"
#include "swaylab/devices/c3d_reader.h"
#include "swaylab/devices/c3d_writer.h"

using namespace swaylab;

namespace {
const std::string kDir = std::string(SWAYLAB_SHARED_DATA) + "/c3d";
std::string slurp(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), {});
}
bool haveData() {
    return std::ifstream(kDir + "/oracle_first_sample_ezc3d.csv").good();
}
}  // namespace

class TestC3dReader : public QObject {
    Q_OBJECT
  private slots:
    void firstSampleMatchesTheEzc3dOracle() {
        SWAYLAB_SEPARATE_ENTRY();
        if (!haveData())
            QSKIP("../shared/data/c3d is absent: the C3D oracle check needs the public test files");
        std::ifstream in(kDir + "/oracle_first_sample_ezc3d.csv");
        std::string line;
        std::getline(in, line);
        int rows = 0;
        while (std::getline(in, line)) {
            std::vector<std::string> c;
            std::stringstream ss(line);
            for (std::string x; std::getline(ss, x, ',');) c.push_back(x);
            QCOMPARE(c.size(), std::size_t{18});
            const std::string file = kDir + "/ezc3d/" + c[0].substr(c[0].find('/') + 1);
            const C3dFile f = parseC3d(slurp(file), file, 0.0);  // no COP mask for the comparison
            const std::size_t plate = std::stoul(c[1]);
            QVERIFY(plate < f.plates.size());
            const C3dPlate& p = f.plates[plate];
            QCOMPARE(p.type, std::stoi(c[2]));
            // The oracle is in the file's units: N, N·m or N·mm, m or mm.
            const double mf = c[4] == "Nmm" ? 1e3 : 1.0, pf = c[5] == "mm" ? 1e3 : 1.0;
            const double got[15] = {p.fx[0],        p.fy[0],       p.fz[0],        p.mx[0] * mf,
                                    p.my[0] * mf,   p.mz[0] * mf,  p.copx[0] * pf, p.copy[0] * pf,
                                    p.copz[0] * pf, p.tzx[0] * mf, p.tzy[0] * mf,  p.tzz[0] * mf};
            const char* names[] = {"Fx",   "Fy",   "Fz",   "Mx",   "My",   "Mz",
                                   "CoPx", "CoPy", "CoPz", "Tz_x", "Tz_y", "Tz_z"};
            for (int k = 0; k < 12; ++k) {
                const double want = std::stod(c[6 + static_cast<std::size_t>(k)]);
                QVERIFY2(std::abs(got[k] - want) <= 1e-6 * std::max(1.0, std::abs(want)),
                         qPrintable(QString("%1 %2: %3 vs %4")
                                        .arg(QString::fromStdString(c[0]))
                                        .arg(names[k])
                                        .arg(got[k], 0, 'g', 15)
                                        .arg(want, 0, 'g', 15)));
            }
            ++rows;
        }
        QCOMPARE(rows, 2);
    }
    void type2AndType4DescribeTheSameForces() {
        SWAYLAB_SEPARATE_ENTRY();
        if (!haveData()) QSKIP("../shared/data/c3d is absent");
        const C3dFile t2 = parseC3d(slurp(kDir + "/c3d.org/TYPE-2.C3D"), "TYPE-2.C3D");
        const C3dFile t4 = parseC3d(slurp(kDir + "/c3d.org/TYPE-4.C3D"), "TYPE-4.C3D");
        QCOMPARE(t2.processor, std::string("dec"));
        QCOMPARE(t2.plates[0].fz.size(), t4.plates[0].fz.size());
        // Type 2 uses only the diagonal sensitivities, type 4 the full 6×6 matrix: the vertical force
        // agrees within 2 % RMS, the shear forces (most affected by cross-talk) within 10 %.
        const Series* a[] = {&t2.plates[0].fx, &t2.plates[0].fy, &t2.plates[0].fz};
        const Series* b[] = {&t4.plates[0].fx, &t4.plates[0].fy, &t4.plates[0].fz};
        const double tol[] = {0.10, 0.12, 0.02};
        for (int k = 0; k < 3; ++k) {
            double d = 0, m = 0;
            for (std::size_t i = 0; i < a[k]->size(); ++i) {
                d += std::pow((*a[k])[i] - (*b[k])[i], 2);
                m += std::pow((*a[k])[i], 2);
            }
            qInfo("TYPE-2 vs TYPE-4 axis %d: relative RMS difference %.4f", k, std::sqrt(d / m));
            QVERIFY(std::sqrt(d / m) < tol[k]);
        }
    }
    void type4ReproducesTheC3dOrgSpreadsheet() {
        SWAYLAB_SEPARATE_ENTRY();
        if (!haveData()) QSKIP("../shared/data/c3d is absent");
        // TYPE-4_xls_reference.csv: 22 raw ADC vectors (offset 2047) with the type-4 outputs of the
        // c3d.org spreadsheet. The volts-per-count of each channel is the spreadsheet's own; we take it
        // from the six rows where one channel alone moves, then predict all 22 rows with the
        // CAL_MATRIX as this reader parsed it from TYPE-4.C3D (DEC floats, column-major).
        const C3dFile f = parseC3d(slurp(kDir + "/c3d.org/TYPE-4.C3D"), "TYPE-4.C3D");
        QCOMPARE(f.plates.front().type, 4);
        double cal[6][6];
        std::memcpy(cal, f.plates.front().cal, sizeof cal);
        // data/README.md: one element is +4.609 in the file but −4.609498 in the spreadsheet. In the
        // orientation used here (row = output, column = channel) it couples the Fz channel into the Mz
        // output (the spreadsheet row moving only Fz has Mz = +536.5). The reader keeps the file's
        // value; the comparison uses the spreadsheet's.
        QVERIFY(std::abs(cal[5][2] - 4.609) < 1e-3);
        cal[5][2] = -4.609498;
        std::ifstream in(kDir + "/c3d.org/TYPE-4_xls_reference.csv");
        std::string line;
        std::getline(in, line);
        std::vector<std::array<double, 18>> rows;
        while (std::getline(in, line)) {
            std::array<double, 18> r{};
            std::stringstream ss(line);
            std::string x;
            std::getline(ss, x, ',');  // frame
            for (auto& v : r) {
                std::getline(ss, x, ',');
                v = std::stod(x);
            }
            rows.push_back(r);
        }
        QCOMPARE(rows.size(), std::size_t{22});
        double perCount[6] = {0, 0, 0, 0, 0, 0};
        for (const auto& r : rows) {
            int moved = -1, n = 0;
            for (int k = 0; k < 6; ++k)
                if (r[static_cast<std::size_t>(k)] != 2047.0) moved = k, ++n;
            if (n == 1)
                perCount[moved] = r[6 + static_cast<std::size_t>(moved)] / cal[moved][moved] /
                                  (r[static_cast<std::size_t>(moved)] - 2047.0);
        }
        for (double c : perCount) QVERIFY(c != 0.0);
        double worst = 0;
        for (const auto& r : rows) {
            double v[6];
            for (int k = 0; k < 6; ++k) v[k] = (r[static_cast<std::size_t>(k)] - 2047.0) * perCount[k];
            double scale = 1.0;
            for (int i = 0; i < 6; ++i) scale = std::max(scale, std::abs(r[6 + static_cast<std::size_t>(i)]));
            for (int i = 0; i < 6; ++i) {
                double pred = 0;
                for (int k = 0; k < 6; ++k) pred += cal[i][k] * v[k];
                const double err = std::abs(pred - r[6 + static_cast<std::size_t>(i)]) / scale;
                worst = std::max(worst, err);
                // The file's matrix has 4 significant digits: agreement to 5e-4 of the row's largest output.
                QVERIFY2(err < 5e-4, qPrintable(QString("output %1: %2 vs %3")
                                                    .arg(i)
                                                    .arg(pred)
                                                    .arg(r[6 + static_cast<std::size_t>(i)])));
            }
        }
        qInfo("type-4 spreadsheet: 22 rows × 6 outputs, worst error %.2e of the row's largest output", worst);
    }
    void everySampleFileReads() {
        SWAYLAB_SEPARATE_ENTRY();
        if (!haveData()) QSKIP("../shared/data/c3d is absent");
        for (const char* f :
             {"ezc3d/FP_Type1.c3d", "ezc3d/FP_Type3.c3d", "ezc3d/Kistler.c3d", "c3d.org/TYPE-2.C3D",
              "c3d.org/TYPE-4.C3D", "c3d.org/Eb015pi.c3d", "c3d.org/standing.C3D"}) {
            const Recording r = readRecording(kDir + "/" + f);
            QVERIFY2(r.fs > 0 && r.samples() > 0 && !r.plates.empty(), f);
            QCOMPARE(r.metadata.at("source.format"), std::string("c3d"));
        }
        // Eb015pi: Intel integer data with GEN_SCALE 0.5 and 'ntmm' moment units.
        const C3dFile eb = parseC3d(slurp(kDir + "/c3d.org/Eb015pi.c3d"), "Eb015pi.c3d");
        QCOMPARE(eb.processor, std::string("intel"));
        QVERIFY(!eb.floatData);
        QCOMPARE(eb.plates.size(), std::size_t{2});
        // standing.C3D is 2 s of quiet standing: body weight on the plates.
        const Recording st = readRecording(kDir + "/c3d.org/standing.C3D");
        double fz = 0;
        for (const auto& p : st.plates) fz += p.fz[0];
        QVERIFY2(fz > 300 && fz < 1500, qPrintable(QString::number(fz)));
    }
    // A data section shorter than the header's frame count (a copy cut short): read up to its last
    // whole frame and flagged "truncated: N of M frames" in the analysis (it was read as a shorter
    // trial without a word); no whole frame is an error.
    void truncatedDataSectionIsFlagged() {
        C3dWriteSpec w;
        w.point_rate_hz = 100;
        w.analog_per_frame = 2;
        w.labels = {"FX1", "FY1", "FZ1", "MX1", "MY1", "MZ1"};
        w.units = {"N", "N", "N", "Nmm", "Nmm", "Nmm"};
        w.analog.assign(6, Series(2 * 1500));
        for (std::size_t i = 0; i < w.analog[0].size(); ++i) {
            w.analog[0][i] = std::sin(0.01 * i), w.analog[1][i] = std::cos(0.013 * i), w.analog[2][i] = 700;
            for (int k = 3; k < 6; ++k)
                w.analog[static_cast<std::size_t>(k)][i] = 1e3 * std::sin(0.002 * k * i);
        }
        w.plates = {C3dWriteSpec::Plate{
            {1, 2, 3, 4, 5, 6}, {{250, -250, 0}, {-250, -250, 0}, {-250, 250, 0}, {250, 250, 0}}, {0, 0, 0}}};
        const std::string bytes = writeC3d(w);
        const std::size_t dataStart =
            (static_cast<unsigned char>(bytes[16]) + 256u * static_cast<unsigned char>(bytes[17]) - 1) * 512;
        const std::size_t perFrame = 2 * 6 * 4;  // float analog, no points
        QTemporaryDir dir;
        const std::string cut = dir.filePath("cut.c3d").toStdString();
        {
            std::ofstream o(cut, std::ios::binary);
            o << bytes.substr(0, dataStart + 1100 * perFrame + perFrame / 2);
        }
        const Recording r = readRecording(cut);
        QCOMPARE(r.samples(), std::size_t{2 * 1100});  // two analog samples a frame
        const TrialResult a = analyze(r, AnalysisOptions{});
        const QualityFlag* flag = nullptr;
        for (const auto& f : a.quality.flags)
            if (f.id == "truncated") flag = &f;
        QVERIFY(flag);
        QVERIFY2(flag->message().find("1100 of the 1500 frames") != std::string::npos,
                 flag->message().c_str());
        {
            std::ofstream o(cut, std::ios::binary | std::ios::trunc);
            o << bytes.substr(0, dataStart + perFrame / 2);
        }
        try {
            (void)readRecording(cut);
            QFAIL("a C3D without one whole frame was read");
        } catch (const ReadError& e) {
            QVERIFY2(std::string(e.what()).find("truncated data section") != std::string::npos, e.what());
        }
    }
    void ownWriterRoundTripsASimulatedTrial() {
        // A simulated plate written as a type-2 C3D (lab frame = plate frame turned so that z is up)
        // and read back: the COP the analysis sees equals the simulator's.
        SimulationParams p;
        p.duration_s = 10;
        p.fp_rate_hz = 1000;
        p.force_noise_n = p.fz_noise_n = p.moment_noise_nm = p.fz_drift_n = 0;
        p.plate.surface_from_origin_down = 0;  // C3D ORIGIN zero: moments about the surface centre
        const Recording sim = simulate(p);
        C3dWriteSpec w;
        w.point_rate_hz = 100;
        w.analog_per_frame = 10;
        w.labels = {"FX1", "FY1", "FZ1", "MX1", "MY1", "MZ1"};
        w.units = {"N", "N", "N", "Nmm", "Nmm", "Nmm"};
        const auto& s = sim.plates[0];
        // Plate axes x = ap, y = ml, z = down; lab X = ap, Y = −ml (left), Z = up; the force stored is the
        // action (on the plate), in plate axes, moments in N·mm.
        w.analog = {s.fx, s.fy, s.fz, s.mx, s.my, s.mz};
        for (int k = 3; k < 6; ++k)
            for (double& v : w.analog[static_cast<std::size_t>(k)]) v *= 1000.0;
        C3dWriteSpec::Plate pl{
            {1, 2, 3, 4, 5, 6}, {{250, -250, 0}, {-250, -250, 0}, {-250, 250, 0}, {250, 250, 0}}, {0, 0, 0}};
        w.plates = {pl};
        const std::string bytes = writeC3d(w);
        const C3dFile f = parseC3d(bytes, "own.c3d", 20.0);
        QCOMPARE(f.processor, std::string("intel"));
        QVERIFY(f.floatData);
        QCOMPARE(f.analogRate, 1000.0);
        QCOMPARE(f.plates.size(), std::size_t{1});
        QCOMPARE(f.plates[0].fz.size(), sim.samples());
        // Corners c0−c1 = +X → plate x = lab X; c0−c3 = −Y → plate y = lab −Y; z = x × y = lab −Z.
        for (std::size_t i = 0; i < sim.samples(); i += 111) {
            QVERIFY(std::abs(f.plates[0].copx[i] - sim.truth_cop_ap[i]) < 1e-6);
            QVERIFY(std::abs(-f.plates[0].copy[i] - sim.truth_cop_ml[i]) < 1e-6);
        }
    }
    // Files from the project's writer: type 4 with an identity CAL_MATRIX describes the same forces as
    // type 2; a CAL_MATRIX that is not 6×6 per plate, and analog channels the data section does not
    // hold, are clear errors (both were read past the data: found by fuzz_c3d).
    void type4AndInconsistentLayoutsFromOwnWriter() {
        C3dWriteSpec w;
        w.point_rate_hz = 100;
        w.analog_per_frame = 2;
        w.labels = {"FX1", "FY1", "FZ1", "MX1", "MY1", "MZ1"};
        w.units = {"N", "N", "N", "Nmm", "Nmm", "Nmm"};
        std::mt19937 g(7);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        w.analog.assign(6, Series(200));
        for (std::size_t i = 0; i < 200; ++i) {
            w.analog[0][i] = 5 * u(g), w.analog[1][i] = 5 * u(g), w.analog[2][i] = 600 + 20 * u(g);
            for (int k = 3; k < 6; ++k) w.analog[static_cast<std::size_t>(k)][i] = 2e4 * u(g);
        }
        C3dWriteSpec::Plate pl{{1, 2, 3, 4, 5, 6},
                               {{250, -250, 0}, {-250, -250, 0}, {-250, 250, 0}, {250, 250, 0}},
                               {0, 0, -40}};
        w.plates = {pl};
        const C3dFile t2 = parseC3d(writeC3d(w), "t2.c3d");
        w.plates[0].type = 4;
        std::vector<float> identity(36, 0.0f);
        for (int i = 0; i < 6; ++i) identity[static_cast<std::size_t>(i * 7)] = 1.0f;
        w.extra = {{"FORCE_PLATFORM", "CAL_MATRIX", {6, 6, 1}, identity},
                   {"SUBJECTS", "HEIGHT", {}, {1.75f}}};
        const C3dFile t4 = parseC3d(writeC3d(w), "t4.c3d");
        const C3dParameter* height = t4.param("SUBJECTS:HEIGHT");  // a group of its own
        QVERIFY(height && height->numbers.size() == 1 && height->numbers[0] == 1.75);
        QCOMPARE(t4.plates.size(), std::size_t{1});
        QCOMPARE(t4.plates[0].type, 4);
        QCOMPARE(t4.plates[0].fz.size(), t2.plates[0].fz.size());
        for (std::size_t i = 0; i < t2.plates[0].fz.size(); ++i) {
            QCOMPARE(t4.plates[0].fx[i], t2.plates[0].fx[i]);
            QCOMPARE(t4.plates[0].fz[i], t2.plates[0].fz[i]);
            QCOMPARE(t4.plates[0].my[i], t2.plates[0].my[i]);
            QCOMPARE(t4.plates[0].copx[i], t2.plates[0].copx[i]);
        }
        // The header's analog values per frame 0 while ANALOG:USED still says 6: the data section
        // holds no analog values, so the plate's channels do not exist (they were read past each frame).
        {
            std::string none = writeC3d(w);
            none[4] = none[5] = 0;  // analog values per frame: header bytes 4–5
            try {
                parseC3d(none, "no_analog.c3d");
                QFAIL("no error");
            } catch (const ReadError& e) {
                QVERIFY2(QString(e.what()).contains("no_analog.c3d") &&
                             QString(e.what()).contains("does not exist") &&
                             QString(e.what()).contains("0 analog channels"),
                         e.what());
            }
        }
        w.extra = {{"FORCE_PLATFORM", "CAL_MATRIX", {3, 3, 1}, std::vector<float>(9, 1.0f)}};
        try {
            parseC3d(writeC3d(w), "small_cal.c3d");
            QFAIL("no error");
        } catch (const ReadError& e) {
            QVERIFY2(QString(e.what()).contains("small_cal.c3d") && QString(e.what()).contains("plate 1") &&
                         QString(e.what()).contains("CAL_MATRIX (6×6 per plate)"),
                     e.what());
        }
    }
    void corruptFilesGiveClearErrors() {
        // Hand-made headers: no external data needed.
        std::string h(1024, '\0');
        h[0] = 2;
        h[1] = 0x50;
        h[512 + 3] = 99;  // unknown processor
        try {
            parseC3d(h, "x.c3d");
            QFAIL("no error");
        } catch (const ReadError& e) {
            QVERIFY2(
                QString(e.what()).contains("x.c3d:offset 515") && QString(e.what()).contains("processor"),
                e.what());
        }
        std::string bad = h;
        bad[0] = 100;  // parameter pointer beyond the end
        QVERIFY_THROWS_EXCEPTION(ReadError, parseC3d(bad, "p.c3d"));
        QVERIFY_THROWS_EXCEPTION(ReadError, parseC3d(std::string(100, 'x'), "short.c3d"));
    }
    // A real file cut short and one declaring an absurd frame count.
    void cutAndInflatedRealFileGiveErrorsOrShorterReads() {
        SWAYLAB_SEPARATE_ENTRY();
        if (!haveData()) QSKIP("../shared/data/c3d is absent");
        const std::string good = slurp(kDir + "/c3d.org/Eb015pi.c3d");
        // Truncated in the parameter section, and in the data section: errors or a shorter read, never a
        // crash.
        for (std::size_t cut : {std::size_t{600}, std::size_t{2000}, good.size() / 2, good.size() - 7}) {
            try {
                const C3dFile f = parseC3d(good.substr(0, cut), "cut.c3d");
                QVERIFY(f.frames < 450 || cut == good.size() - 7);
            } catch (const ReadError& e) {
                QVERIFY2(QString(e.what()).contains("cut.c3d"), e.what());
            }
        }
        // Absurd frame count: no allocation beyond what the file holds.
        std::string huge = good;
        huge[8] = static_cast<char>(0xff);
        huge[9] = static_cast<char>(0xff);
        const C3dFile f = parseC3d(huge, "huge.c3d");
        QVERIFY(f.frames < 460);  // capped at what the data section can hold (450 frames + block padding)
    }
};

QTEST_APPLESS_MAIN(TestC3dReader)
#include "tst_c3d_reader.moc"
