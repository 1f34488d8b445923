// swaylab-cli as a whole process: exit codes, messages, the JSON contract, atomic outputs.
#include <QCryptographicHash>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

namespace {
struct Run {
    int code;
    QByteArray out, err;
};
Run cli(const QStringList& args) {
    QProcess p;
    p.start(SWAYLAB_CLI, args);
    p.waitForFinished(120000);
    return {p.exitCode(), p.readAllStandardOutput(), p.readAllStandardError()};
}
}  // namespace

class TestCli : public QObject {
    Q_OBJECT
  private slots:
    void versionHelpAndUsageErrors() {
        auto r = cli({"--version"});
        QCOMPARE(r.code, 0);
        QVERIFY(r.out.startsWith("swaylab-cli 0."));
        r = cli({"--help"});
        QCOMPARE(r.code, 0);
        QVERIFY(r.out.contains("analyze"));
        r = cli({"frobnicate"});
        QCOMPARE(r.code, 2);
        QCOMPARE(r.err.count('\n'), 1);
        r = cli({"analyze", "--ellipse", "oval", "x.txt"});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("prediction|confidence|chi2"));
        r = cli({"simulate", "--bogus"});
        QCOMPARE(r.code, 2);
        for (const char* c : {"simulate", "analyze", "convert", "import", "patients", "trials", "demo"})
            QCOMPARE(cli({c, "--help"}).code, 0);
    }
    // `analyze` of text runs in the lean swaylab-cli (no Qt loaded); swaylab-cli-full gives the same
    // document. Several inputs are analysed in parallel: each trial equals its single-input run, in
    // input order. The lean program hashes the bytes it parsed: the same SHA-256 as Qt's.
    void leanAnalyzeMatchesFullCli() {
        QTemporaryDir dir;
        const QString h5 = dir.filePath("t.h5"), csv = dir.filePath("t.csv"), csv2 = dir.filePath("u.csv");
        QCOMPARE(cli({"simulate", "--out", h5, "--duration", "30", "--seed", "5", "--no-imu"}).code, 0);
        QCOMPARE(cli({"convert", h5, csv}).code, 0);
        QCOMPARE(cli({"simulate", "--out", h5, "--duration", "20", "--seed", "6", "--no-imu"}).code, 0);
        QCOMPARE(cli({"convert", h5, csv2}).code, 0);
        const QString full = QFileInfo(SWAYLAB_CLI).absolutePath() + "/swaylab-cli-full";
        auto run = [&](const QString& exe, const QStringList& inputs) {
            QProcess p;
            p.start(exe, QStringList{"analyze"} + inputs +
                             QStringList{"--json", "--height-cm", "170", "--mass-kg", "70"});
            p.waitForFinished(60000);
            return Run{p.exitCode(), p.readAllStandardOutput(), p.readAllStandardError()};
        };
        const Run lean = run(SWAYLAB_CLI, {csv}), viaFull = run(full, {csv});
        QCOMPARE(lean.code, 0);
        QCOMPARE(viaFull.code, 0);
        const QJsonObject a = QJsonDocument::fromJson(lean.out).object(),
                          c = QJsonDocument::fromJson(viaFull.out).object();
        QVERIFY(!a.isEmpty());
        QCOMPARE(a, c);
        const QJsonObject t = a["trials"].toArray().at(0).toObject();
        QVERIFY(t["measures"].toObject().size() > 100);
        QFile f(csv);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(t["sha256"].toString(),
                 QString(QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256).toHex()));
        const Run both = run(SWAYLAB_CLI, {csv2, csv, csv2}), second = run(SWAYLAB_CLI, {csv2});
        QCOMPARE(both.code, 0);
        const QJsonArray trials = QJsonDocument::fromJson(both.out).object()["trials"].toArray();
        QCOMPARE(trials.size(), 3);
        const QJsonObject u =
            QJsonDocument::fromJson(second.out).object()["trials"].toArray().at(0).toObject();
        QCOMPARE(trials.at(0).toObject(), u);
        QCOMPARE(trials.at(1).toObject(), t);
        QCOMPARE(trials.at(2).toObject(), u);
        // An HDF5 input among text ones: the lean program hands the whole command over (found in
        // the first block it reads) and prints nothing itself; an error in another input is then
        // reported once, by swaylab-cli-full.
        const Run mixed = run(SWAYLAB_CLI, {csv, h5}), mixedFull = run(full, {csv, h5});
        QCOMPARE(mixed.code, 0);
        QCOMPARE(QJsonDocument::fromJson(mixed.out).object(),
                 QJsonDocument::fromJson(mixedFull.out).object());
        QCOMPARE(QJsonDocument::fromJson(mixed.out).object()["trials"].toArray().size(), 2);
        const Run missing = run(SWAYLAB_CLI, {dir.filePath("none.csv"), h5});
        QCOMPARE(missing.code, 1);
        QVERIFY(missing.out.isEmpty());
        QVERIFY2(missing.err.contains("none.csv") && missing.err.count('\n') == 1, missing.err.constData());
        // HDF5 through a pipe: the full program could not re-read it, so a clear error here.
        QFile h5file(h5);
        QVERIFY(h5file.open(QIODevice::ReadOnly));
        QProcess piped;
        piped.start(SWAYLAB_CLI, {"analyze", "/dev/stdin", "--json"});
        QVERIFY(piped.waitForStarted());
        piped.write(h5file.readAll());
        piped.closeWriteChannel();
        QVERIFY(piped.waitForFinished(60000));
        QCOMPARE(piped.exitCode(), 1);
        QVERIFY2(piped.readAllStandardError().contains("expected an HDF5 file"), "no pipe message");
    }
    void simulateAnalyzeJsonContract() {
        QTemporaryDir dir;
        const QString t = dir.filePath("t.h5");
        auto r = cli({"simulate", "--out", t, "--duration", "30", "--seed", "3", "--condition", "ec-firm"});
        QCOMPARE(r.code, 0);
        r = cli({"analyze", t, "--json"});
        QCOMPARE(r.code, 0);
        const QJsonObject doc = QJsonDocument::fromJson(r.out).object();
        const QJsonObject trial = doc["trials"].toArray().at(0).toObject();
        for (const char* k :
             {"input", "sha256", "software_version", "conventions", "subject", "quality", "measures"})
            QVERIFY2(trial.contains(k), k);
        QCOMPARE(trial["sha256"].toString().size(), 64);
        QCOMPARE(trial["conventions"].toObject()["ellipse"].toString(), QString("prediction"));
        // Every flag says where its samples are; the COM's edges at both ends of the 30 s.
        bool edges = false;
        for (const QJsonValue& fv : trial["quality"].toArray()) {
            const QJsonObject f = fv.toObject();
            for (const char* k : {"id", "severity", "count", "first_time_s", "spans_s", "message"})
                QVERIFY2(f.contains(k), k);
            QVERIFY(f["spans_s"].isArray());
            if (f["id"].toString() != "com_edges") continue;
            edges = true;
            const QJsonArray s = f["spans_s"].toArray();
            QCOMPARE(s.size(), 2);
            QCOMPARE(s.at(0).toArray().at(0).toDouble(), 0.0);
            QCOMPARE(s.at(1).toArray().at(1).toDouble(), 30.0);
            const double seconds =
                s.at(0).toArray().at(1).toDouble() + 30.0 - s.at(1).toArray().at(0).toDouble();
            QVERIFY(std::abs(seconds * 100 - f["count"].toDouble()) < 1e-6);  // 100 Hz
        }
        QVERIFY(edges);
        const QJsonObject m = trial["measures"].toObject();
        for (const char* id : {"cop.mean_distance.ap",
                               "cop.rms",
                               "cop.range",
                               "cop.path_length.ml",
                               "cop.mean_velocity",
                               "cop.mean_frequency.ml",
                               "cop.ellipse_area_95",
                               "cop.circle_area_95",
                               "cop.sway_area_rate",
                               "cop.fractal_dimension",
                               "cop.total_power.ap",
                               "cop.f50.ml",
                               "cop.f95.ap",
                               "cop.centroid_frequency.ml",
                               "cop.frequency_dispersion.ap",
                               "cop.mean_power_frequency",
                               "cop.sda_short_diffusion.ap",
                               "cop.sda_long_scaling.ml",
                               "cop.sda_critical_time.ap",
                               "com.equilibrium_score",
                               "com.rms.ap",
                               "com_zero_point.rms.ap",
                               "imu.acc_rms.ap",
                               "imu.sway_angle_rms.ml"}) {
            QVERIFY2(m.contains(id), id);
            QVERIFY2(m[id].toObject()["value"].isDouble(), id);
            QVERIFY(!m[id].toObject()["unit"].toString().isEmpty());
        }
        QCOMPARE(m["cop.ellipse_area_95"].toObject()["unit"].toString(), QString("m^2"));
        // --preset changes the recorded conventions.
        r = cli({"analyze", t, "--json", "--preset", "prieto1996"});
        const QJsonObject t2 = QJsonDocument::fromJson(r.out).object()["trials"].toArray().at(0).toObject();
        QCOMPARE(t2["conventions"].toObject()["ellipse"].toString(), QString("confidence"));
    }
    void convertCsvHasTheContractColumns() {
        QTemporaryDir dir;
        const QString t = dir.filePath("t.h5"), csv = dir.filePath("t.csv");
        QCOMPARE(cli({"simulate", "--out", t, "--duration", "12"}).code, 0);
        const auto r = cli({"convert", t, csv});
        QCOMPARE(r.code, 0);
        QFile f(csv);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray header = f.readLine();
        for (const char* c : {"time[s]", "fx[N]", "mz[N.m]", "cop_ap[m]", "cop_ml[m]", "com_ap_ip_filter[m]",
                              "com_ml_zero_point[m]", "imu_angle_ap[rad]", "imu_com_ml[m]"})
            QVERIFY2(header.contains(c), c);
        int rows = 0;
        while (!f.atEnd()) {
            f.readLine();
            ++rows;
        }
        QCOMPARE(rows, 1200);
    }
    void badInputNamesTheFileAndLine() {
        QTemporaryDir dir;
        const QString bad = dir.filePath("bad.csv");
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("time,cop_ap,cop_ml\n0,0.001,0.002\n0.01,abc,0.002\n");
        f.close();
        const auto r = cli({"analyze", bad});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("bad.csv:line 3, column 'cop_ap'"), r.err.constData());
        QVERIFY(r.err.contains("expected a number"));
        // convert to a file: nothing written on failure.
        QCOMPARE(cli({"convert", bad, dir.filePath("out.csv")}).code, 1);
        QVERIFY(!QFile::exists(dir.filePath("out.csv")));
    }
    void demoStoresAnAnalysedStudy() {
        QTemporaryDir dir;
        const QString s = dir.filePath("study");
        const auto r = cli({"demo", "--out", s});
        QCOMPARE(r.code, 0);
        QVERIFY(r.out.contains("Romberg quotient"));
        QVERIFY(QFile::exists(s + "/study.sqlite"));
        QVERIFY(QFile::exists(s + "/exports/demo-results.json"));
        const auto t = cli({"trials", "--study", s, "--json"});
        QCOMPARE(t.code, 0);
        QCOMPARE(QJsonDocument::fromJson(t.out).array().size(), 2);
    }
    void bdsImportAndAnalyze() {
        const QString f = QString(SWAYLAB_SHARED_DATA) + "/bds/BDS00001.txt";
        if (!QFile::exists(f)) QSKIP("../shared/data/bds is absent");
        const auto r = cli({"analyze", f, "--json", "--height-cm", "157.5", "--mass-kg", "54.2"});
        QCOMPARE(r.code, 0);
        const auto m = QJsonDocument::fromJson(r.out)
                           .object()["trials"]
                           .toArray()
                           .at(0)
                           .toObject()["measures"]
                           .toObject();
        QVERIFY(std::abs(m["cop.ellipse_area_95"].toObject()["value"].toDouble() * 1e4 - 0.9446915167229832) <
                1e-9);
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"
