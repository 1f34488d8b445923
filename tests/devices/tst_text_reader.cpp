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

#include "separate_entry.h"
#include "swaylab/core/analysis.h"
#include "swaylab/core/cop.h"
#include "swaylab/core/simulation.h"
#include "swaylab/devices/reader.h"

using namespace swaylab;

class TestTextReader : public QObject {
    Q_OBJECT
  private slots:
    // Every value is the double the C library's strtod gives for its text (an independent, correctly
    // rounded parser), bit for bit: plain decimals, blanks, '+', exponents, CRLF, 17–19 digits.
    void numbersReadAsStrtodReadsThem() {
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
        auto ref = [](const std::string& t) { return std::strtod(t.c_str(), nullptr); };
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
            // COP in cm: the unit factor applied to the value as read.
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
    // The real BDS trials: every value as strtod reads its text, in the published TSV and as CSV
    // with CRLF line ends.
    void realBdsTrialsReadAsStrtod() {
        SWAYLAB_SEPARATE_ENTRY();
        const std::string dir = std::string(SWAYLAB_SHARED_DATA) + "/bds";
        if (!QFileInfo::exists(QString::fromStdString(dir + "/BDS00001.txt")))
            QSKIP("../shared/data/bds is absent: the real-trial check needs the BDS files");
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
            // The reference: strtod over the rows, 9 numbers each.
            std::vector<double> ref;
            const char* p = text.c_str() + text.find('\n') + 1;
            for (char* end = nullptr;; p = end) {
                const double v = std::strtod(p, &end);
                if (end == p) break;
                ref.push_back(v);
            }
            QCOMPARE(ref.size(), std::size_t{6000} * 9);
            for (const std::string* t : {&text, static_cast<const std::string*>(&csv)}) {
                const Recording r = parseDelimitedText(*t, name, {});
                const SixAxis& pl = r.plates[0];
                for (std::size_t k = 0; k < 6000; ++k) {
                    const double got[9] = {r.time[k], pl.fx[k],           pl.fy[k],
                                           pl.fz[k],  pl.mx[k],           pl.my[k],
                                           pl.mz[k],  r.cop_ap[k] / 0.01, r.cop_ml[k] / 0.01};
                    for (int c = 0; c < 9; ++c) {
                        const double want = ref[k * 9 + static_cast<std::size_t>(c)];
                        // COP in cm × 0.01 / 0.01 may differ from the text's value in the last bit.
                        const bool ok =
                            c < 7 ? got[c] == want : std::abs(got[c] - want) <= 1e-15 * std::abs(want);
                        if (!ok)
                            QFAIL(qPrintable(QString("%1 row %2 column %3: %4 vs %5")
                                                 .arg(name)
                                                 .arg(k)
                                                 .arg(c)
                                                 .arg(got[c], 0, 'g', 17)
                                                 .arg(want, 0, 'g', 17)));
                    }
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
    // The PDS layout as published (dos Santos et al. 2017), read from the real files: two plates and
    // the net COP in a Y-up lab frame. Checked by physics, not by the reader's own frame: each
    // plate's COP from the six-axis formula must be the file's RCOP/LCOP (a sign or axis error in
    // the force or moment conversion moves it), and the load-weighted mean of the two plates' COPs
    // must be the file's net COP.
    void realPdsTrialsTwoPlatesAndNetCop() {
        SWAYLAB_SEPARATE_ENTRY();
        const std::string dir = std::string(SWAYLAB_SHARED_DATA) + "/pds";
        for (const char* name : {"/PDS13OR2grf.txt", "/PDS13CR2grf.txt"}) {
            const QString path = QString::fromStdString(dir + name);
            if (!QFileInfo::exists(path))
                QSKIP("../shared/data/pds is absent: the PDS check needs its files");
            const Recording r = readRecording(path.toStdString());
            QCOMPARE(r.metadata.at("source.layout"), std::string("pds"));
            QCOMPARE(r.fs, 100.0);
            QCOMPARE(r.samples(), std::size_t{6000});
            QCOMPARE(r.plates.size(), std::size_t{2});
            QCOMPARE(r.metadata.at("plate.0.name"), std::string("right foot"));
            // The columns as strtod reads them (header: 21 names, no units).
            QFile f(path);
            QVERIFY(f.open(QIODevice::ReadOnly));
            const std::string text = f.readAll().toStdString();
            std::vector<double> v;
            const char* p = text.c_str() + text.find('\n') + 1;
            for (char* end = nullptr;; p = end) {
                const double x = std::strtod(p, &end);
                if (end == p) break;
                v.push_back(x);
            }
            QCOMPARE(v.size(), std::size_t{6000} * 21);
            auto at = [&](std::size_t row, int col) { return v[row * 21 + static_cast<std::size_t>(col)]; };
            const CopSeries right = copFromSixAxis(r.plates[0], r.geometry[0], 20.0);
            const CopSeries left = copFromSixAxis(r.plates[1], r.geometry[1], 20.0);
            double worstPlate = 0, worstNet = 0;
            for (std::size_t k = 0; k < 6000; ++k) {
                // Columns: 2 RGRF_Y, 5 LGRF_Y, 10/12 RCOP_X/Z, 13/15 LCOP_X/Z, 16/18 COPNET_X/Z.
                QCOMPARE(r.plates[0].fz[k], at(k, 2));  // the vertical reaction pushes the plate down
                QCOMPARE(r.plates[1].fz[k], at(k, 5));
                worstPlate = std::max({worstPlate, std::abs(right.ap[k] - at(k, 10)),
                                       std::abs(right.ml[k] - at(k, 12)), std::abs(left.ap[k] - at(k, 13)),
                                       std::abs(left.ml[k] - at(k, 15))});
                const double fr = r.plates[0].fz[k], fl = r.plates[1].fz[k];
                worstNet = std::max({worstNet,
                                     std::abs((right.ap[k] * fr + left.ap[k] * fl) / (fr + fl) - at(k, 16)),
                                     std::abs((right.ml[k] * fr + left.ml[k] * fl) / (fr + fl) - at(k, 18))});
                QCOMPARE(r.cop_ap[k], at(k, 16));  // the net COP analysed as given
                QCOMPARE(r.cop_ml[k], at(k, 18));
            }
            QVERIFY2(worstPlate < 1e-15, qPrintable(QString::number(worstPlate)));
            // The authors' net COP agrees with the load-weighted plate COPs within 6 µm (values of six
            // decimals); a sign or axis error in either plate moves it by centimetres.
            QVERIFY2(worstNet < 1e-5, qPrintable(QString::number(worstNet)));
            // The right foot is on the right (ml +), the left on the left.
            QVERIFY(right.ml[0] > 0.05 && left.ml[0] < -0.05);
            // Nothing dropped: the net force and the vertical COP coordinates are kept.
            QCOMPARE(r.extra.size(), std::size_t{6});
        }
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
    // A FIFO without a writer, a device and an oversized line are refused at once: nothing blocks or
    // grows without bound.
    void nonRegularFilesAndLongLinesAreRefused() {
        QTemporaryDir dir;
        const std::string fifo = dir.filePath("fifo.csv").toStdString();
        QCOMPARE(::mkfifo(fifo.c_str(), 0600), 0);
        for (const std::string& path : {fifo, std::string("/dev/zero")}) {
            try {
                readRecording(path);
                QFAIL("no error");
            } catch (const ReadError& e) {
                QVERIFY2(QString(e.what()).contains("not a regular file"), e.what());
                QVERIFY2(QString(e.what()).startsWith(QString::fromStdString(path)), e.what());
            }
            ReadOptions text;
            text.format = "text";
            QVERIFY_THROWS_EXCEPTION(ReadError, readRecording(path, text));
        }
        std::string longLine = "time,cop_ap,cop_ml\n0,1," + std::string(100000, '1') + "\n";
        try {
            parseDelimitedText(longLine, "long.csv", {});
            QFAIL("no error");
        } catch (const ReadError& e) {
            QVERIFY2(
                QString(e.what()).contains("long.csv:line 2") && QString(e.what()).contains("longer than"),
                e.what());
        }
        // A file larger than the limit is refused before it is read.
        const QString big = dir.filePath("big.csv");
        QFile f(big);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("time,cop_ap,cop_ml\n0,1,2\n0.01,1,2\n");
        f.close();
        ReadOptions small;
        small.max_bytes = 10;
        try {
            readRecording(big.toStdString(), small);
            QFAIL("no error");
        } catch (const ReadError& e) {
            QVERIFY2(QString(e.what()).contains("file too large"), e.what());
        }
    }
    void byteOrderMarkAndSingleRow() {
        const Recording r =
            parseDelimitedText("\xEF\xBB\xBFtime,cop_ap,cop_ml\n0,1,2\n0.01,1,2\n", "bom.csv", {});
        QCOMPARE(r.samples(), std::size_t{2});
        try {
            parseDelimitedText("time,cop_ap,cop_ml\n0,1,2\n", "one.csv", {});
            QFAIL("no error");
        } catch (const ReadError& e) {
            QVERIFY2(QString(e.what()).contains("a single data row"), e.what());
        }
        try {
            parseDelimitedText("time,cop_ap,cop_ml\n0,1,2\n0,1,2\n0,1,2\n", "same.csv", {});
            QFAIL("no error");
        } catch (const ReadError& e) {
            QVERIFY2(QString(e.what()).contains("time stamps do not increase"), e.what());
        }
        // Control bytes in a bad cell are not echoed raw.
        try {
            parseDelimitedText("time,cop_ap,cop_ml\n0,1,\x1b[2J\n", "ctl.csv", {});
            QFAIL("no error");
        } catch (const ReadError& e) {
            QVERIFY2(std::string(e.what()).find('\x1b') == std::string::npos, e.what());
        }
    }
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
