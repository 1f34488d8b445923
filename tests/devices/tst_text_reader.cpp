#include <QtTest>

#include <sys/stat.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <random>
#include <stdexcept>
#include <thread>
#include <utility>

#include "swaylab/core/analysis.h"
#include "swaylab/core/cpu_features.h"
#include "swaylab/core/simulation.h"
#include "swaylab/devices/reader.h"

using namespace swaylab;

// One data row per decimal reader this CPU can run, in the column "reader".
void everyDecimalReader() {
    QTest::addColumn<QString>("reader");
    for (const std::string& r : decimalImplementations())
        QTest::newRow(r.c_str()) << QString::fromStdString(r);
}

// Selects the best decimal reader again when a test that chose another ends, however it ends.
struct BestDecimalReaderAfter {
    ~BestDecimalReaderAfter() { useDecimalImplementation(""); }
};

class TestTextReader : public QObject {
    Q_OBJECT
  private slots:
    // Rows of plain decimals take a one-pass fast path; every value must be the double from_chars
    // gives for its text, bit for bit, with rows the fast path refuses (blanks, '+', exponents, nan,
    // CRLF, 17–19 digits) mixed in and read by the general path. Every implementation of the fast
    // path this CPU can run (AVX-512, SSE4.1, scalar); one column has random digit strings of 1–23
    // digits, so numbers of 15, 16 and 17 bytes (the SSE4.1 and AVX-512 readers' limits) all occur.
    void plainRowsParseBitIdenticalToFromChars_data() { everyDecimalReader(); }
    void plainRowsParseBitIdenticalToFromChars() {
        QFETCH(QString, reader);
        useDecimalImplementation(reader.toStdString());
        const BestDecimalReaderAfter restore;
        QCOMPARE(QString(decimalImplementation()), reader);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, useDecimalImplementation("mmx"));
        QCOMPARE(QString(decimalImplementation()), reader);  // a refused name changes nothing
        std::mt19937_64 g(3);
        std::string text = "Time[s]\tFx[N]\tFy[N]\tFz[N]\tMx[Nm]\tMy[Nm]\tMz[Nm]\tCOPx[cm]\tCOPy[cm]\n";
        std::vector<std::vector<std::string>> tokens;
        // Odd but valid numbers: for the general path (blank, exponent, 17+ digits) or at the edges of
        // the fast paths' forms (signs, leading zeros, bare points, 14–16 bytes, negative zero).
        const char* odd[] = {" 1.5",
                             "+2.25",
                             "1e-3",
                             "-4.5E2",
                             "12345678901234567",
                             "1234567890123456789",
                             "-.5",
                             "7.",
                             "+.5",
                             "-0.000",
                             "00.10",
                             "-007.5",
                             "-1.23456789012",
                             "12345678.901234",
                             "-1234567.8901234",
                             "+123456789012.3"};
        for (int i = 0; i < 3000; ++i) {
            std::vector<std::string> row;
            char b[64];
            std::snprintf(b, sizeof b, "%.3f", 0.01 * (i + 1));
            row.push_back(b);
            for (int c = 1; c < 9; ++c) {
                const int decimals = static_cast<int>(g() % 10);
                const double v =
                    (static_cast<double>(g() % 2000001) - 1000000.0) / 997.0 * (c == 3 ? 1.0 : 0.1);
                std::snprintf(b, sizeof b, "%.*f", decimals, c == 3 ? 500.0 + std::abs(v) : v);
                if (c == 5) {  // random digits: 1–15 before the point, 0–8 after, either sign
                    std::string t = g() % 2 ? "-" : "";
                    const int whole = 1 + static_cast<int>(g() % 15), part = static_cast<int>(g() % 9);
                    for (int k = 0; k < whole; ++k) t += static_cast<char>('0' + g() % 10);
                    if (part || g() % 4 == 0) t += '.';
                    for (int k = 0; k < part; ++k) t += static_cast<char>('0' + g() % 10);
                    std::snprintf(b, sizeof b, "%s", t.c_str());
                }
                row.push_back(b);
            }
            if (i % 97 == 5 || i % 89 == 7) row[1 + i % 8] = odd[(i / 89) % std::size(odd)];
            tokens.push_back(row);
            for (int c = 0; c < 9; ++c)
                text += row[static_cast<std::size_t>(c)] + (c < 8 ? "\t" : (i % 89 == 1 ? "\r\n" : "\n"));
        }
        const Recording r = parseDelimitedText(text, "mem.txt", {});
        QCOMPARE(r.samples(), tokens.size());
        auto ref = [](std::string t) {
            while (!t.empty() && (t.front() == ' ' || t.front() == '+')) t.erase(0, 1);
            double v = 0;
            std::from_chars(t.data(), t.data() + t.size(), v);
            return v;
        };
        auto same = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
        for (std::size_t i = 0; i < tokens.size(); ++i) {
            const auto& t = tokens[i];
            QVERIFY2(same(r.time[i], ref(t[0])), qPrintable(QString::fromStdString(t[0])));
            const SixAxis& p = r.plates[0];
            const double got[6] = {p.fx[i], p.fy[i], p.fz[i], p.mx[i], p.my[i], p.mz[i]};
            for (int c = 0; c < 6; ++c)
                QVERIFY2(same(got[c], ref(t[static_cast<std::size_t>(c) + 1])),
                         qPrintable(QString("row %1 column %2: %3")
                                        .arg(i)
                                        .arg(c + 1)
                                        .arg(QString::fromStdString(t[static_cast<std::size_t>(c) + 1]))));
            // COP in cm: the unit factor applied to the value as read (fast rows go through a chunk).
            QVERIFY2(same(r.cop_ap[i], ref(t[7]) * 0.01) && same(r.cop_ml[i], ref(t[8]) * 0.01),
                     qPrintable(QString("row %1 COP").arg(i)));
        }
        // A bad value is still named with its line, whichever path met it.
        try {
            parseDelimitedText(text + "30.01\t1\t2\t3\t4\t5\t6x\t7\t8\n", "mem.txt", {});
            QFAIL("no error");
        } catch (const ReadError& e) {
            QVERIFY2(std::string(e.what()).find("line 3002") != std::string::npos, e.what());
        }
    }
    // Every decimal reader leaves the upper halves of the vector registers clear, on every way out
    // of its fast path: the AVX-512 reader left them in use when it handed a row to the SSE4.1
    // reader, and then all legacy-SSE code after it ran slowly (libm's cos ~150 ns a call instead of
    // 8 ns: the Hann window and FFT twiddles of a trial's first analysis took 0.7 ms instead of 0.05).
    void readersLeaveVectorUpperStateClear_data() { everyDecimalReader(); }
    void readersLeaveVectorUpperStateClear() {
        QFETCH(QString, reader);
        if (!cpu::vectorUpperStateInUse()) QSKIP("this CPU does not report its vector register state");
        useDecimalImplementation(reader.toStdString());
        const BestDecimalReaderAfter restore;
        std::string plain = "Time[s]\tFx[N]\tFy[N]\tFz[N]\tMx[Nm]\tMy[Nm]\tMz[Nm]\tCOPx[cm]\tCOPy[cm]\n";
        for (int i = 0; i < 400; ++i) {
            char b[160];
            std::snprintf(b, sizeof b, "%.3f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\n", 0.01 * i,
                          0.1 * i, -0.2 * i, 500.0 + i, 1.5, -2.5, 0.25, 0.001 * i, -0.002 * i);
            plain += b;
        }
        // Rows the fast path hands over, each followed by plain rows (so that a later row goes through
        // the fast path's own way out again) and each also as the last row but three.
        const std::string tail =
            "4.000\t1\t2\t600\t4\t5\t6\t7\t8\n4.010\t1\t2\t600\t4\t5\t6\t7\t8\n"
            "4.020\t1\t2\t600\t4\t5\t6\t7\t8\n";
        const std::vector<std::pair<const char*, std::string>> handedOver = {
            {"exponent", "3.990\t1e-3\t2\t600\t4\t5\t6\t7\t8\n"},
            {"16-byte number", "3.990\t-1234567.89012345\t2\t600\t4\t5\t6\t7\t8\n"},
            {"row of 128+ bytes", "3.990\t" + std::string(120, '1') + ".5\t2\t600\t4\t5\t6\t7\t8\n"},
            {"missing field", "3.990\t1\t2\t600\t4\t5\t6\t7\n"},
        };
        std::vector<std::pair<std::string, std::string>> texts = {{"plain rows", plain}};
        for (const auto& [what, row] : handedOver) {
            std::string middle = plain;
            middle.insert(middle.find("\n1.000\t") + 1, row);
            texts.emplace_back(std::string(what) + " in the middle", middle);
            texts.emplace_back(std::string(what) + " near the end", plain + row + tail);
        }
        for (const auto& [what, text] : texts) {
            cpu::clearVectorUpperState();
            try {
                const Recording r = parseDelimitedText(text, "mem.txt", {});
                QVERIFY(r.samples() >= 400);
            } catch (const ReadError&) {  // the missing field: an error, which must leave them clear too
                QVERIFY(what.find("missing") != std::string::npos);
            }
            QVERIFY2(!*cpu::vectorUpperStateInUse(),
                     qPrintable(reader + ", " + QString::fromStdString(what)));
        }
    }
    // The 12 real BDS trials, as published and rewritten with commas and CRLF line ends, read with
    // every decimal reader the CPU has: the same columns, bit for bit (the unit test above covers
    // the edge forms; this covers what the readers meet in practice).
    void realBdsTrialsReadIdenticallyByEveryReader() {
        const std::string dir = std::string(SWAYLAB_SHARED_DATA) + "/bds";
        if (!QFileInfo::exists(QString::fromStdString(dir + "/BDS00001.txt")))
            QSKIP("../shared/data/bds is absent: the real-trial cross-check needs the BDS files");
        const std::vector<std::string> readers = decimalImplementations();
        const BestDecimalReaderAfter restore;
        auto columns = [](const Recording& r) {
            std::string bytes;
            for (const Series* c : {&r.time, &r.plates[0].fx, &r.plates[0].fy, &r.plates[0].fz,
                                    &r.plates[0].mx, &r.plates[0].my, &r.plates[0].mz, &r.cop_ap, &r.cop_ml})
                bytes.append(reinterpret_cast<const char*>(c->data()), c->size() * sizeof(double));
            return bytes;
        };
        for (int i = 1; i <= 12; ++i) {
            char name[32];
            std::snprintf(name, sizeof name, "/BDS%05d.txt", i);
            QFile f(QString::fromStdString(dir + name));
            QVERIFY(f.open(QIODevice::ReadOnly));
            const std::string text = f.readAll().toStdString();
            std::string csv;  // commas and CRLF
            for (char ch : text) {
                if (ch == '\n' && (csv.empty() || csv.back() != '\r')) csv += '\r';
                csv += ch == '\t' ? ',' : ch;
            }
            for (const std::string* t : {&text, static_cast<const std::string*>(&csv)}) {
                useDecimalImplementation(readers[0]);
                const std::string first = columns(parseDelimitedText(*t, name, {}));
                QCOMPARE(first.size(), std::size_t{6000} * 9 * sizeof(double));
                for (std::size_t k = 1; k < readers.size(); ++k) {
                    useDecimalImplementation(readers[k]);
                    QVERIFY2(columns(parseDelimitedText(*t, name, {})) == first,
                             qPrintable(QString("%1 (%2): %3 differs from %4")
                                            .arg(name)
                                            .arg(t == &text ? "as published" : "commas, CRLF")
                                            .arg(readers[k].c_str(), readers[0].c_str())));
                }
            }
        }
    }
    void bdsLayoutWithUnits() {
        const std::string text =
            "Time[s]\tFx[N]\tFy[N]\tFz[N]\tMx[Nm]\tMy[Nm]\tMz[Nm]\tCOPx[cm]\tCOPy[cm]\n"
            "0.010\t-1.6\t-3.7\t539.0\t5.38\t43.06\t-0.57\t-7.98\t0.99\n"
            "0.020\t-1.6\t-3.7\t538.5\t5.37\t43.02\t-0.57\t-7.97\t0.99\n"
            "0.030\t-1.6\t-3.7\t538.1\t5.36\t43.00\t-0.57\t-7.96\t0.98\n";
        const Recording r = parseDelimitedText(text, "mem.txt", {});
        QCOMPARE(r.fs, 100.0);
        QCOMPARE(r.plates.size(), std::size_t{1});
        QCOMPARE(r.plates[0].fz[1], 538.5);
        QCOMPARE(r.cop_ap[0], -0.0798);  // cm → m
        QCOMPARE(r.metadata.at("source.layout"), std::string("bds"));
    }
    // The PDS layout (dos Santos et al. 2017): two plates and their resultant in a Y-vertical lab frame,
    // ground reaction forces, COP in m. The fixture is written here from a simulated trial: its single
    // plate is split between two plates (one under each foot) whose weighted COP is the trial's COP.
    void pdsLayoutTwoPlatesYVertical() {
        SimulationParams p;
        p.duration_s = 30.0;
        p.imu = false;
        p.seed = 11;
        const Recording sim = simulate(p);
        const CopSeries cop = copFromSixAxis(sim.plates[0], sim.geometry[0], 20.0);
        const std::size_t n = sim.samples();
        auto writePds = [&](bool withNet, bool withPlates) {
            std::string t = "Time[s]";
            for (const std::string s : {"1", "2", ""}) {
                if ((s.empty() && !withNet) || (!s.empty() && !withPlates)) continue;
                for (const char* q : {"Fx", "Fy", "Fz", "COPx", "COPz", "Ty"})
                    t += std::string("\t") + q + s + (q[0] == 'F' ? "[N]" : q[0] == 'C' ? "[m]" : "[Nm]");
            }
            t += "\n";
            char buf[64];
            auto add = [&](double v) {
                std::snprintf(buf, sizeof buf, "\t%.17g", v);
                t += buf;
            };
            for (std::size_t i = 0; i < n; ++i) {
                std::snprintf(buf, sizeof buf, "%.2f", static_cast<double>(i) / p.fp_rate_hz);
                t += buf;
                const SixAxis& a = sim.plates[0];
                const double w = 0.45 + 0.05 * std::sin(0.3 * static_cast<double>(i) / p.fp_rate_hz);
                const double ap1 = cop.ap[i] + 0.01, ml1 = -0.10;  // left foot
                const double ap2 = (cop.ap[i] - w * ap1) / (1 - w), ml2 = (cop.ml[i] - w * ml1) / (1 - w);
                if (withPlates) {
                    for (auto [f, ap, ml] : {std::tuple{w, ap1, ml1}, std::tuple{1 - w, ap2, ml2}}) {
                        // Reaction on the subject: X = ap, Y = up, Z = ml (right).
                        add(-f * a.fx[i]);
                        add(f * a.fz[i]);
                        add(-f * a.fy[i]);
                        add(ap);
                        add(ml);
                        add(f * cop.tz[i]);
                    }
                }
                if (withNet) {
                    add(-a.fx[i]);
                    add(a.fz[i]);
                    add(-a.fy[i]);
                    add(cop.ap[i]);
                    add(cop.ml[i]);
                    add(cop.tz[i]);
                }
                t += "\n";
            }
            return t;
        };
        const Recording full = parseDelimitedText(writePds(true, true), "PDS01OR1grf.txt", {});
        QCOMPARE(full.metadata.at("source.layout"), std::string("pds"));
        QCOMPARE(full.fs, 100.0);
        QCOMPARE(full.plates.size(), std::size_t{2});
        QVERIFY(full.extra.empty());
        QCOMPARE(full.cop_ap.size(), n);
        double maxErr = 0;
        for (std::size_t i = 0; i < n; ++i) {
            maxErr = std::max(
                {maxErr, std::abs(full.cop_ap[i] - cop.ap[i]), std::abs(full.cop_ml[i] - cop.ml[i]),
                 std::abs(full.plates[0].fz[i] + full.plates[1].fz[i] - sim.plates[0].fz[i]) * 1e-3,
                 std::abs(full.plates[0].fx[i] + full.plates[1].fx[i] - sim.plates[0].fx[i]) * 1e-3,
                 std::abs(full.plates[0].fy[i] + full.plates[1].fy[i] - sim.plates[0].fy[i]) * 1e-3});
        }
        QVERIFY2(maxErr < 1e-12, qPrintable(QString::number(maxErr)));

        // Each plate's COP and free moment come back in the internal frame (left foot at ml = -0.10 m).
        const CopSeries c1 = copFromSixAxis(full.plates[0], full.geometry[0], 20.0);
        QVERIFY(std::abs(c1.ml[100] + 0.10) < 1e-12);
        QVERIFY(std::abs(c1.ap[100] - (cop.ap[100] + 0.01)) < 1e-12);
        const double w100 = 0.45 + 0.05 * std::sin(0.3 * 1.0);
        QVERIFY(std::abs(c1.tz[100] - w100 * cop.tz[100]) < 1e-9);
        // Per-plate columns only: the net COP comes from the two plates (load-weighted).
        const Recording plates = parseDelimitedText(writePds(false, true), "plates.txt", {});
        QCOMPARE(plates.plates.size(), std::size_t{2});
        QVERIFY(plates.cop_ap.empty());
        // Resultant only: one plate.
        const Recording net = parseDelimitedText(writePds(true, false), "net.txt", {});
        QCOMPARE(net.plates.size(), std::size_t{1});

        // All three give the measures of the original trial.
        AnalysisOptions o;
        o.height_m = p.height_m;
        o.mass_kg = p.mass_kg;
        o.all_com_methods = false;
        Recording ref;
        ref.fs = sim.fs;
        ref.time = sim.time;
        ref.plates = sim.plates;
        ref.geometry = sim.geometry;
        const TrialResult r0 = analyze(ref, o);
        for (const Recording* r : {&full, &plates, &net}) {
            const TrialResult r1 = analyze(*r, o);
            for (const char* id : {"cop.ellipse_area_95", "cop.mean_velocity", "cop.mean_power_frequency",
                                   "com.rms.ap", "cop.rms.ml"}) {
                const auto a = r0.measures.value(id), b = r1.measures.value(id);
                QVERIFY2(a && b, id);
                QVERIFY2(std::abs(*a - *b) <= 1e-9 * std::abs(*a),
                         qPrintable(QString("%1: %2 vs %3").arg(id).arg(*a, 0, 'g', 17).arg(*b, 0, 'g', 17)));
            }
        }

        // A unit that does not fit is an error naming the column and the layout.
        try {
            parseDelimitedText("Time[s]\tFy[N]\tCOPx[m]\tCOPz[furlong]\n0\t700\t0\t0\n", "bad.txt", {});
            QFAIL("no error");
        } catch (const ReadError& e) {
            QVERIFY2(QString(e.what()).contains("COPz[furlong]") && QString(e.what()).contains("PDS"),
                     e.what());
        }
        // COPz alone is not a plate.
        QVERIFY_THROWS_EXCEPTION(ReadError,
                                 parseDelimitedText("Time[s]\tCOPz[m]\n0\t0\n0.01\t0\n", "z.txt", {}));
    }
    void genericCsvWithColumnMapAndDecimalComma() {
        const std::string text =
            "t;ant;lat;note\n"
            "0,00;1,5;-0,5;a1\n"
            "0,01;1,6;-0,4;7\n";
        ReadOptions o;
        o.columns = {{"time", "t"}, {"cop_ap", "ant"}, {"cop_ml", "lat"}};
        o.units = {{"cop_ap", "mm"}, {"cop_ml", "mm"}};
        // 'a1' is not a number: the error names the line and the column.
        try {
            parseDelimitedText(text, "x.csv", o);
            QFAIL("no error");
        } catch (const ReadError& e) {
            QVERIFY2(QString(e.what()).contains("x.csv:line 2, column 'note'"), e.what());
        }
        const std::string ok = "t;ant;lat;note\n0,00;1,5;-0,5;1\n0,01;1,6;-0,4;7\n";
        const Recording r = parseDelimitedText(ok, "x.csv", o);
        QCOMPARE(r.fs, 100.0);
        QCOMPARE(r.cop_ap[1], 1.6e-3);
        QCOMPARE(r.extra.size(), std::size_t{1});  // unknown columns are kept
        QCOMPARE(r.extra[0].name, std::string("note"));
    }
    void raggedRowsAndBadUnitsAreClearErrors() {
        try {
            parseDelimitedText("time,cop_ap,cop_ml\n0,1,2\n0.01,1\n", "r.csv", {});
            QFAIL("no error");
        } catch (const ReadError& e) {
            QVERIFY2(QString(e.what()).contains("line 3") && QString(e.what()).contains("expected 3 fields"),
                     e.what());
        }
        try {
            parseDelimitedText("time,cop_ap[furlong],cop_ml\n0,1,2\n", "u.csv", {});
            QFAIL("no error");
        } catch (const ReadError& e) {
            QVERIFY2(QString(e.what()).contains("m|cm|mm"), e.what());
        }
        QVERIFY_THROWS_EXCEPTION(ReadError, parseDelimitedText("", "e.csv", {}));
        // A folder given as input says so (not "empty file").
        const QString folder = QDir::tempPath();
        try {
            readRecording(folder.toStdString());
            QFAIL("no error");
        } catch (const ReadError& e) {
            QVERIFY2(QString(e.what()).contains("is a folder"), e.what());
        }
        QVERIFY_THROWS_EXCEPTION(ReadError, parseDelimitedText("a,b\n1,2\n", "n.csv", {}));
        QVERIFY_THROWS_EXCEPTION(ReadError, readRecording("/nonexistent/file.csv"));
    }
    // Files are read in blocks (FileBuffer::kBlock) and parsed as they come: the Recording equals the
    // one-shot parse of the whole text, every byte reaches onBytes once and in order (the digest),
    // a line longer than a block grows the buffer, the buffer is reused across files of different
    // sizes, and folders, missing, empty and oversized files give the same clear errors.
    void blockReadEqualsWholeTextParse() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        auto write = [&](const QString& name, const std::string& text) {
            const std::string path = dir.filePath(name).toStdString();
            std::FILE* f = std::fopen(path.c_str(), "wb");
            std::fwrite(text.data(), 1, text.size(), f);
            std::fclose(f);
            return path;
        };
        std::string big = "Time[s]\tFx[N]\tFy[N]\tFz[N]\tMx[Nm]\tMy[Nm]\tMz[Nm]\tCOPx[cm]\tCOPy[cm]\n";
        for (int i = 1; i <= 20000; ++i) {
            char row[160];
            std::snprintf(row, sizeof row, "%.2f\t-1.6\t-3.7\t%.1f\t5.38\t43.06\t-0.57\t%.2f\t%.2f%s",
                          i * 0.01, 530.0 + (i % 17), -7.0 - (i % 13) * 0.01, 0.5 + (i % 7) * 0.01,
                          i % 101 == 3 ? "\r\n" : "\n");
            big += row;
            if (i % 5000 == 0) big += "# a comment between rows\n";
        }
        // A comment line of 150 kB (longer than two blocks) before the header.
        const std::string longLine =
            "# " + std::string(150000, 'x') + "\ntime;cop_ap;cop_ml\n0;0,01;0,02\n0,01;0,011;0,019\n";
        const std::string small =
            "time,cop_ap,cop_ml\n0,0.01,0.02\n0.01,0.011,0.019\n0.02,0.012,0.018";  // no final newline
        const std::string pBig = write("big.txt", big), pSmall = write("small.csv", small),
                          pLong = write("long.csv", longLine);
        FileBuffer buffer;
        for (const auto& [path, text] :
             {std::pair{pSmall, small}, {pBig, big}, {pLong, longLine}, {pSmall, small}}) {
            std::string seen;
            bool all = false;
            const Recording a = readRecording(
                path, {}, buffer, [&](std::string_view b) { seen += b; }, all);
            const Recording b = parseDelimitedText(text, path, {});
            QVERIFY(all);
            QVERIFY(seen == text);
            QCOMPARE(a.samples(), b.samples());
            QCOMPARE(a.fs, b.fs);
            QVERIFY(a.cop_ap == b.cop_ap && a.cop_ml == b.cop_ml && a.time == b.time);
            QCOMPARE(a.plates.size(), b.plates.size());
            for (std::size_t k = 0; k < a.plates.size(); ++k) QVERIFY(a.plates[k].fz == b.plates[k].fz);
            QVERIFY(a.metadata == b.metadata);
        }
        QCOMPARE(readRecording(pBig).samples(), std::size_t{20000});
        QCOMPARE(readRecording(pLong).cop_ap[1], 0.011);  // decimal commas after a 150-kB line
        auto message = [&](const std::string& path, const ReadOptions& o = {}) {
            bool all = false;
            try {
                readRecording(path, o, buffer, nullptr, all);
            } catch (const ReadError& e) {
                return std::string(e.what());
            }
            return std::string("no error");
        };
        const std::string folder = message(dir.path().toStdString());
        QVERIFY2(folder.find("is a folder") != std::string::npos, folder.c_str());
        const std::string missing = message(dir.filePath("none.csv").toStdString());
        QVERIFY2(
            missing.find("none.csv") != std::string::npos && missing.find("cannot open") != std::string::npos,
            missing.c_str());
        const std::string empty = message(write("empty.csv", ""));
        QVERIFY2(empty.find("empty.csv") != std::string::npos && empty.find("empty") != std::string::npos,
                 empty.c_str());
        ReadOptions tiny;
        tiny.max_bytes = 100;
        const std::string large = message(pBig, tiny);
        QVERIFY2(large.find("too large") != std::string::npos, large.c_str());
        // A bad value far into the file is named with its line, whichever block it fell in.
        std::string bad = big;
        bad.insert(bad.find("\n180.00\t") + 1, "179.995\t1\t2\t3x\t4\t5\t6\t7\t8\n");
        const std::string badMsg = message(write("bad.txt", bad));
        std::size_t line =
            1 + static_cast<std::size_t>(std::count(
                    bad.begin(), bad.begin() + static_cast<std::ptrdiff_t>(bad.find("179.995")), '\n'));
        QVERIFY2(badMsg.find("bad.txt") != std::string::npos &&
                     badMsg.find("line " + std::to_string(line)) != std::string::npos &&
                     badMsg.find("3x") != std::string::npos,
                 badMsg.c_str());
    }
    // A pipe (size unknown, data in many small writes) reads like the file with the same bytes.
    void pipeReadsLikeAFile() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const std::string fifo = dir.filePath("live.csv").toStdString();
        QCOMPARE(::mkfifo(fifo.c_str(), 0600), 0);
        std::string text = "time,cop_ap[mm],cop_ml[mm]\n";
        for (int i = 0; i < 20000; ++i)
            text += std::to_string(i * 0.01) + "," + std::to_string(i % 97) + "." + std::to_string(i % 10) +
                    "," + std::to_string(-(i % 53)) + "\n";
        std::thread writer([&] {
            std::FILE* f = std::fopen(fifo.c_str(), "wb");
            for (std::size_t at = 0; at < text.size(); at += 1000) {
                std::fwrite(text.data() + at, 1, std::min<std::size_t>(1000, text.size() - at), f);
                std::fflush(f);
            }
            std::fclose(f);
        });
        std::string seen;
        FileBuffer buffer;
        bool all = false;
        const Recording r = readRecording(
            fifo, {}, buffer, [&](std::string_view b) { seen += b; }, all);
        writer.join();
        const Recording ref = parseDelimitedText(text, fifo, {});
        QVERIFY(all);
        QVERIFY(seen == text);
        QCOMPARE(r.samples(), std::size_t{20000});
        QVERIFY(r.cop_ap == ref.cop_ap && r.cop_ml == ref.cop_ml && r.time == ref.time);
    }
    // The parser fed in pieces of any size gives the one-shot result: pieces from 1 byte to 3 kB,
    // cut anywhere (inside numbers, between '\r' and '\n', inside the header).
    void piecewiseFeedEqualsOneShot() {
        std::string text =
            "# exported\nTime[s]\tFx[N]\tFy[N]\tFz[N]\tMx[Nm]\tMy[Nm]\tMz[Nm]\tCOPx[cm]\tCOPy[cm]\r\n";
        std::mt19937 g(11);
        for (int i = 1; i <= 3000; ++i)
            text += std::to_string(i * 0.01) + "\t-1.6\t-3.7\t" + std::to_string(500 + g() % 100) +
                    ".25\t5.38\t43.06\t-0.57\t" + std::to_string(-7.0 + (g() % 1000) * 1e-3) + "\t0.5\r\n";
        const Recording whole = parseDelimitedText(text, "p.txt", {});
        for (std::size_t maxPiece : {std::size_t{1}, std::size_t{7}, std::size_t{64}, std::size_t{3000}}) {
            DelimitedTextParser p("p.txt", {}, text.size());
            std::string pending;
            std::size_t at = 0;
            while (at < text.size()) {
                const std::size_t k = std::min(text.size() - at, 1 + g() % maxPiece);
                pending.append(text, at, k);
                at += k;
                const std::size_t used = p.feed(pending, at == text.size());
                pending.erase(0, used);
            }
            const Recording r = p.finish();
            QCOMPARE(r.samples(), whole.samples());
            QVERIFY(r.cop_ap == whole.cop_ap && r.time == whole.time && r.plates[0].fz == whole.plates[0].fz);
            QCOMPARE(r.fs, whole.fs);
        }
    }
    // The HDF5 signature where files put it: at 0, or after a user block of 512, 1024 or 2048 bytes.
    void hdf5SignatureAtItsOffsets() {
        const std::string sig("\x89HDF\r\n\x1a\n", 8);
        for (std::size_t off : {0, 512, 1024, 2048}) {
            std::string head(4096, 'x');
            head.replace(off, 8, sig);
            QVERIFY(looksHdf5(head));
            QVERIFY(!looksHdf5(head.substr(0, off + 7)));  // cut inside the signature
        }
        std::string elsewhere(4096, 'x');
        elsewhere.replace(100, 8, sig);
        QVERIFY(!looksHdf5(elsewhere));
        QVERIFY(!looksHdf5(""));
        QVERIFY(!looksHdf5("Time[s]\tFx[N]\n"));
    }
    void imuCsvInGAndDegreesPerSecond() {
        const std::string text =
            "time[s],acc_ap[g],acc_ml[g],acc_v[g],gyro_ap[deg/s],gyro_ml[deg/s],gyro_v[deg/s]\n"
            "0,0,0,1,180,0,0\n0.01,0,0,1,0,0,0\n";
        const Recording r = parseDelimitedText(text, "imu.csv", {});
        QVERIFY(r.imu);
        QCOMPARE(r.imu->acc_v[0], 9.80665);
        QVERIFY(std::abs(r.imu->gyro_ap[0] - M_PI) < 1e-12);
        QCOMPARE(r.samples(), std::size_t{0});  // no plate
    }
};

QTEST_APPLESS_MAIN(TestTextReader)
#include "tst_text_reader.moc"
