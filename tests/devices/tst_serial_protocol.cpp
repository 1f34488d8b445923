// The protocol without the port: docs/serial-protocol.md's examples (the test reads the document),
// each rule of the header, the units, and the sequence numbers' time stamps. The expected values are
// the document's: its unit factors, its sequence rules, the examples' own numbers.
#include <QFile>
#include <QRegularExpression>
#include <QtTest>
#include <cmath>

#include "swaylab/devices/serial_protocol.h"

using namespace swaylab;
using namespace swaylab::serial;

namespace {
std::string withSum(const std::string& payload) {
    return payload + "*" + checksum(payload);
}
// A version-2 header for four load cells in `unit` at 100 Hz, 0.4 × 0.4 m.
std::string cellsHeader(const std::string& unit = "N", const std::string& extra = "") {
    return withSum("#SWAYLAB,2,PLATE=100,PCH=tl[" + unit + "]:0.01;tr[" + unit + "]:0.01;bl[" + unit +
                   "]:0.01;br[" + unit + "]:0.01,CELLS=0.400x0.400" + extra);
}
std::string p(std::uint32_t seq, double v = 100.0) {
    const std::string n = std::to_string(v);
    return withSum("P" + std::to_string(seq) + "," + n + "," + n + "," + n + "," + n);
}
struct Block {
    std::string kind;
    std::vector<std::string> lines;
};
// The fenced blocks of the document: ```swaylab-session, ```swaylab-lines, ```swaylab-invalid.
std::vector<Block> documentBlocks() {
    QFile f(QStringLiteral(SWAYLAB_SOURCE_DIR "/docs/serial-protocol.md"));
    if (!f.open(QIODevice::ReadOnly)) return {};
    std::vector<Block> out;
    Block* open = nullptr;
    for (const QByteArray& raw : f.readAll().split('\n')) {
        const std::string line = raw.toStdString();
        if (!open && line.rfind("```swaylab-", 0) == 0) {
            out.push_back({line.substr(11), {}});
            open = &out.back();
        } else if (open && line.rfind("```", 0) == 0) {
            open = nullptr;
        } else if (open) {
            open->lines.push_back(line);
        }
    }
    return out;
}
}  // namespace

class TestSerialProtocol : public QObject {
    Q_OBJECT
  private slots:
    void everyExampleOfTheDocument() {
        const auto blocks = documentBlocks();
        QVERIFY2(blocks.size() >= 4, "docs/serial-protocol.md has its example blocks");
        int sessions = 0, valid = 0, invalid = 0;
        for (const Block& b : blocks) {
            if (b.kind == "session") {
                // From its header on, without a single fault.
                Decoder d;
                for (const auto& l : b.lines) {
                    const auto ev = d.feed(l);
                    QVERIFY2(ev == Decoder::Event::Header || ev == Decoder::Event::Sample,
                             (l + ": " + d.detail()).c_str());
                }
                QCOMPARE(d.counters().faults(), std::uint64_t{0});
                QCOMPARE(d.counters().samples() + 1, static_cast<std::uint64_t>(b.lines.size()));
                ++sessions;
            } else if (b.kind == "lines") {
                for (const auto& l : b.lines) {
                    const Line x = parseLine(l);
                    QVERIFY2(x.kind == Line::Header || x.kind == Line::Data, (l + ": " + x.error).c_str());
                    ++valid;
                }
            } else if (b.kind == "invalid") {
                for (const auto& l : b.lines) {
                    const Line x = parseLine(l);
                    QVERIFY2(x.kind != Line::Header && x.kind != Line::Data, l.c_str());
                    QVERIFY(!x.error.empty());
                    ++invalid;
                }
            } else {
                QFAIL(("an example block of an unknown kind: " + b.kind).c_str());
            }
        }
        QCOMPARE(sessions, 2);
        QCOMPARE(valid, 4);
        QCOMPARE(invalid, 8);
        // The first example, in SI: kg-force to newtons (× 9.80665), deg/s to rad/s, at their own rates.
        Decoder d;
        for (const auto& l : blocks[0].lines) d.feed(l);
        const Recording r = d.takeBlock();
        QCOMPARE(r.fs, 80.0);
        QVERIFY(r.load_cells && r.imu);
        QCOMPARE(r.load_cells->length_ap, 0.4);
        QCOMPARE(r.load_cells->width_ml, 0.4);
        QCOMPARE(r.load_cells->tl[0], 17.462 * 9.80665);
        QCOMPARE(r.load_cells->br[1], 17.260 * 9.80665);
        QCOMPARE(r.time, (Series{0.0, 1.0 / 80}));
        QCOMPARE(r.imu->fs, 100.0);
        QCOMPARE(r.imu->time, (Series{0.0, 0.01}));
        QCOMPARE(r.imu->gyro_ap[1], 0.12 * M_PI / 180);
        QCOMPARE(r.metadata.at("imu.height_m"), std::string("0.550000"));
        QCOMPARE(r.metadata.at("channel.tl.unit_sent"), std::string("kg"));
    }
    void theReferenceFirmwaresHeaderIsValid() {
        // devices/firmware/swaylab-hx711: its header as sendHeader() composes it (its string
        // literals in order, the measured rate as it prints it, CELLS from kCells), with and
        // without the IMU, and a data line of each stream as it prints them.
        QFile f(QStringLiteral(SWAYLAB_SOURCE_DIR "/devices/firmware/swaylab-hx711/swaylab-hx711.ino"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QString src = QString::fromUtf8(f.readAll());
        const auto cells = QRegularExpression(R"re(kCells = "([^"]+)")re").match(src);
        QVERIFY(cells.hasMatch());
        const qsizetype b = src.indexOf("void sendHeader() {");
        const qsizetype e = src.indexOf("\n}\n", b);
        QVERIFY(b > 0 && e > b);
        std::string plate, imu;
        auto it = QRegularExpression(R"re("([^"]*)")re").globalMatch(src.mid(b, e - b));
        while (it.hasNext()) {
            const std::string lit = it.next().captured(1).toStdString();
            std::string& to = lit.rfind(",IMU=", 0) == 0 || !imu.empty() ? imu : plate;
            to += lit;
            if (lit.size() >= 6 && lit.substr(lit.size() - 6) == "PLATE=") to += "80.02";
            if (lit.size() >= 6 && lit.substr(lit.size() - 6) == "CELLS=")
                to += cells.captured(1).toStdString();
        }
        QVERIFY(plate.find("PCH=") != std::string::npos && imu.find("ICH=") != std::string::npos);
        for (const std::string& h : {plate, plate + imu}) {
            Decoder d;
            QVERIFY2(d.feed(withSum(h)) == Decoder::Event::Header, (h + ": " + d.fatal()).c_str());
            QCOMPARE(d.header()->hasImu(), h.size() > plate.size());
            QCOMPARE(d.feed(withSum("P0,12.345,-0.001,0.000,71.250")), Decoder::Event::Sample);
            if (d.header()->hasImu())
                QCOMPARE(d.feed(withSum("I0,-0.01234,0.00061,0.99994,-0.0076,0.1221,0.0000")),
                         Decoder::Event::Sample);
        }
    }
    void theWrapIsNoGap() {
        // The document's wrap lines, after a first sample: 4294967295 then 0 are consecutive.
        Decoder d;
        d.feed(
            withSum("#SWAYLAB,2,PLATE=1000,PCH=fx[N]:0.01;fy[N]:0.01;fz[N]:0.01;mx[N.m]:0.001;my[N.m]:0.001,"
                    "DEPTH=0.04"));
        for (std::uint32_t s : {4294967294u, 4294967295u, 0u, 1u})
            d.feed(withSum("P" + std::to_string(s) + ",1,2,700,3,4"));
        QCOMPARE(d.counters().plate_samples, std::uint64_t{4});
        QCOMPARE(d.counters().gaps, std::uint64_t{1});            // the first sample's: numbered from 0
        QCOMPARE(d.counters().lost, std::uint64_t{4294967294u});  // ... so k > 0 means k lost
        const Recording r = d.takeBlock();
        QCOMPARE(r.time.size(), std::size_t{4});
        // (at 4.29e6 s, a double's stamps are good to ~1e-9 s)
        for (std::size_t i = 1; i < 4; ++i) QVERIFY(std::abs(r.time[i] - r.time[i - 1] - 0.001) < 1e-8);
        // The transducer 40 mm below the surface: the origin's offset, z down.
        QCOMPARE(r.geometry.at(0).surface_from_origin_down, -0.04);
        QCOMPARE(r.plates.at(0).mz, (Series{0, 0, 0, 0}));  // optional: 0 when not sent
    }
    void aGapStaysAGapAndLateOrRepeatedSamplesAreCounted() {
        Decoder d;
        QCOMPARE(d.feed(cellsHeader()), Decoder::Event::Header);
        for (std::uint32_t s = 0; s < 10; ++s) QCOMPARE(d.feed(p(s)), Decoder::Event::Sample);
        QCOMPARE(d.feed(p(25)), Decoder::Event::Gap);  // 10 … 24 lost
        QCOMPARE(d.feed(p(25)), Decoder::Event::Duplicate);
        QCOMPARE(d.feed(p(20)), Decoder::Event::Late);
        QCOMPARE(d.feed(p(26)), Decoder::Event::Sample);
        const auto& c = d.counters();
        QCOMPARE(c.gaps, std::uint64_t{1});
        QCOMPARE(c.lost, std::uint64_t{15});
        QCOMPARE(c.duplicate, std::uint64_t{1});
        QCOMPARE(c.late, std::uint64_t{1});
        QCOMPARE(c.plate_samples, std::uint64_t{12});
        const Recording r = d.takeBlock();
        QCOMPARE(r.time.back(), 0.26);
        QCOMPARE(r.time[10], 0.25);  // sample 25 at its own time, not at 10/rate
        QCOMPARE(r.metadata.at("link.lost_samples"), std::string("15"));
        QCOMPARE(r.metadata.at("link.gap_spans"), std::string("P:0.100000-0.250000"));
        // The analysis's flag from that metadata, with the span.
        QualityReport q;
        checkLink(r.metadata, q);
        const QualityFlag* f = q.find("link_lost");
        QVERIFY(f);
        QCOMPARE(f->count, std::size_t{15});
        QCOMPARE(f->spans.size(), std::size_t{1});
        QCOMPARE(f->spans[0].start_s, 0.1);
        QCOMPARE(f->spans[0].end_s, 0.25);
        QVERIFY(q.has("link_late"));
        QVERIFY(!q.has("link_corrupt"));
    }
    void unitsAreConvertedOrRefused() {
        const std::pair<const char*, double> known[] = {
            {"N", 1.0}, {"kN", 1000.0}, {"kg", 9.80665}, {"kgf", 9.80665}, {"lbf", 4.4482216152605}};
        for (const auto& [unit, factor] : known) {
            Decoder d;
            QCOMPARE(d.feed(cellsHeader(unit)), Decoder::Event::Header);
            d.feed(p(0, 12.5));
            const Recording r = d.takeBlock();
            QCOMPARE(r.load_cells->tl[0], 12.5 * factor);
            QCOMPARE(r.metadata.at("channel.tl.resolution"), std::to_string(0.01 * factor));
        }
        for (const char* unit : {"stone", "n", "newton", ""}) {
            Decoder d;
            QCOMPARE(d.feed(cellsHeader(unit)), Decoder::Event::Fatal);
            QVERIFY2(d.fatal().find("channel tl") != std::string::npos, d.fatal().c_str());
        }
        // Version 1 too (its units were stored as newtons whatever they said).
        Decoder v1;
        v1.feed("#SWAYLAB,1,RATE=100,CHANNELS=tl[lbf];tr[lbf];bl[lbf];br[lbf]");
        v1.feed(withSum("0,10,10,10,10"));
        QCOMPARE(v1.takeBlock().load_cells->tr[0], 10 * 4.4482216152605);
        Decoder v1bad;
        QCOMPARE(v1bad.feed("#SWAYLAB,1,RATE=100,CHANNELS=tl[stone];tr;bl;br"), Decoder::Event::Fatal);
        // Gyroscope and accelerometer units.
        Decoder imu;
        QCOMPARE(imu.feed(withSum("#SWAYLAB,2,IMU=50,ICH=acc_ap[g]:0.001;acc_ml[mg]:1;acc_v[m/s2]:0.01;"
                                  "gyro_ap[dps]:0.1;gyro_ml[deg/s]:0.1;gyro_v[rad/s]:0.001")),
                 Decoder::Event::Header);
        imu.feed(withSum("I0,0.5,250,9.81,90,-45,0.25"));
        const Recording r = imu.takeBlock();
        QCOMPARE(r.imu->acc_ap[0], 0.5 * 9.80665);
        QCOMPARE(r.imu->acc_ml[0], 250 * 9.80665e-3);
        QCOMPARE(r.imu->gyro_ap[0], 90 * M_PI / 180);
        QCOMPARE(r.imu->gyro_ml[0], -45 * M_PI / 180);
    }
    void headersAreRefusedNamingWhatIsWrong() {
        const std::pair<std::string, std::string> cases[] = {
            {"PLATE=100,PCH=tl[N]:0.01;tr[N]:0.01;bl[N]:0.01;br[N]:0.01;temp[C]:0.1,CELLS=0.4x0.4",
             "unknown channel 'temp'"},
            {"PLATE=100,PCH=fz[N]:0.01,DEPTH=0", "missing fx fy mx my"},
            {"PLATE=100,PCH=tl[N]:0.01;tr[N]:0.01;bl[N]:0.01,CELLS=0.4x0.4", "missing br"},
            {"PLATE=100,PCH=tl[N]:0.01;tr[N]:0.01;bl[N]:0.01;br[N]:0.01", "without CELLS"},
            {"PLATE=100,PCH=fx[N]:0.01;fy[N]:0.01;fz[N]:0.01;mx[N.m]:0.01;my[N.m]:0.01", "without DEPTH"},
            {"IMU=100,ICH=acc_ap[m/s^2]:0.01;acc_ml[m/s^2]:0.01", "missing acc_v"},
            {"IMU=100,ICH=acc_ap[m/s^2]:0.01;acc_ml[m/s^2]:0.01;acc_v[m/s^2]:0.01;gyro_ap[rad/s]:0.01",
             "missing gyro_ml gyro_v"},
            {"PLATE=100,PCH=tl[N];tr[N]:0.01;bl[N]:0.01;br[N]:0.01,CELLS=0.4x0.4", "no resolution"},
            {"PLATE=100,PCH=acc_ap[g]:0.01;acc_ml[g]:0.01;acc_v[g]:0.01", "belongs in ICH"},
            {"PLATE=0,PCH=tl[N]:0.01;tr[N]:0.01;bl[N]:0.01;br[N]:0.01,CELLS=0.4x0.4", "PLATE must be"},
            {"PCH=tl[N]:0.01;tr[N]:0.01;bl[N]:0.01;br[N]:0.01,CELLS=0.4x0.4", "without PLATE"},
            {"PLATE=100,PCH=tl[N]:0.01;tl[N]:0.01;bl[N]:0.01;br[N]:0.01,CELLS=0.4x0.4", "declared twice"},
            {"PLATE=100,COLOUR=red,PCH=tl[N]:0.01;tr[N]:0.01;bl[N]:0.01;br[N]:0.01,CELLS=0.4x0.4",
             "unknown field COLOUR"},
        };
        for (const auto& [fields, why] : cases) {
            Decoder d;
            QCOMPARE(d.feed(withSum("#SWAYLAB,2," + fields)), Decoder::Event::Fatal);
            QVERIFY2(d.fatal().find(why) != std::string::npos, (fields + " → " + d.fatal()).c_str());
        }
        // A version-2 header needs its checksum.
        QCOMPARE(
            parseLine("#SWAYLAB,2,PLATE=100,PCH=tl[N]:0.01;tr[N]:0.01;bl[N]:0.01;br[N]:0.01,CELLS=0.4x0.4")
                .kind,
            Line::BadHeader);
    }
    void anImuAloneAndTwoRates() {
        Decoder d;
        QCOMPARE(
            d.feed(withSum("#SWAYLAB,2,IMU=50,ICH=acc_ap[m/s^2]:0.01;acc_ml[m/s^2]:0.01;acc_v[m/s^2]:0.01")),
            Decoder::Event::Header);
        for (int s = 0; s < 5; ++s) d.feed(withSum("I" + std::to_string(s) + ",0.1,0.2,9.8"));
        QCOMPARE(d.feed(p(0)), Decoder::Event::Garbage);  // no plate stream declared
        const Recording r = d.takeBlock();
        QCOMPARE(r.samples(), std::size_t{0});
        QCOMPARE(r.recordedSamples(), std::size_t{5});
        QVERIFY(!r.imu->hasGyro());
        QCOMPARE(r.imu->time.back(), 0.08);
    }
    void aChangedHeaderStopsOnceSamplesCame() {
        Decoder d;
        d.feed(cellsHeader());
        QCOMPARE(d.feed(cellsHeader("N", ",SIZE=0.5x0.5")), Decoder::Event::Header);  // before samples: taken
        d.feed(p(0));
        QCOMPARE(d.feed(cellsHeader("N", ",SIZE=0.5x0.5")), Decoder::Event::Header);  // the same again
        QCOMPARE(d.feed(cellsHeader("kg")), Decoder::Event::Fatal);
        QVERIFY(d.fatal().find("changed its header") != std::string::npos);
        QCOMPARE(d.feed(p(1)), Decoder::Event::Fatal);  // nothing after it
        QCOMPARE(d.counters().plate_samples, std::uint64_t{1});
    }
    void linesTheGrammarRefuses() {
        QCOMPARE(parseLine(p(0)).kind, Line::Data);
        QCOMPARE(parseLine(p(0).substr(0, p(0).size() - 2) + "zz").kind, Line::BadChecksum);
        // Lower-case checksums are accepted.
        const std::string payload = "P3,1.5,2,3,4";
        std::string lower = checksum(payload);
        for (char& c : lower) c = static_cast<char>(std::tolower(c));
        QCOMPARE(parseLine(payload + "*" + lower).kind, Line::Data);
        for (const std::string bad :
             {"P1,1.5,nan,3,4", "P1,1.5,inf,3,4", "P1,1.5,+2,3,4", "P1,1.5,2.,3,4", "P1,1.5,.5,3,4",
              "P1,1e1234,2,3,4", "P4294967296,1,2,3,4", "P-1,1,2,3,4", "P1", "P1,", "X1,1,2,3,4"})
            QVERIFY2(parseLine(withSum(bad)).kind == Line::Garbage, bad.c_str());
        QCOMPARE(parseLine(withSum("P1,1.5e-3,-2E+2,3,4")).values, (std::vector<double>{1.5e-3, -200, 3, 4}));
        QCOMPARE(parseLine(std::string(600, '1')).kind, Line::Garbage);
    }
};

QTEST_MAIN(TestSerialProtocol)
#include "tst_serial_protocol.moc"
