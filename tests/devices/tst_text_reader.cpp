#include <QtTest>

#include "swaylab/devices/reader.h"

using namespace swaylab;

class TestTextReader : public QObject {
    Q_OBJECT
  private slots:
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
        QVERIFY_THROWS_EXCEPTION(ReadError, parseDelimitedText("a,b\n1,2\n", "n.csv", {}));
        QVERIFY_THROWS_EXCEPTION(ReadError, readRecording("/nonexistent/file.csv"));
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
