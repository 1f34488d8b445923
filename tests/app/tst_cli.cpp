// swaylab-cli as a whole process: exit codes, messages, the JSON contract, atomic outputs.
#include <QCryptographicHash>
#include <QDate>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>
#include <tuple>

#include "pg_cluster.h"
#include "separate_entry.h"

// The same tests run against both engines: with SWAYLAB_TEST_REGISTRY=postgresql (the CTest entry
// tst_app_cli_postgresql) every study a command is given is first made with `study init` on a
// database of its own on a throw-away PostgreSQL server; else it is an SQLite study.
namespace {
struct Run {
    int code;
    QByteArray out, err;
};
bool onServer() {
    return qEnvironmentVariable("SWAYLAB_TEST_REGISTRY") == QLatin1String("postgresql");
}
std::unique_ptr<swaylab::test::PgCluster> cluster;  // stopped in cleanupTestCase
swaylab::test::PgCluster* server() {
    if (!cluster) cluster = std::make_unique<swaylab::test::PgCluster>();
    return cluster.get();
}
Run run(const QStringList& args) {
    QProcess p;
    p.start(SWAYLAB_CLI, args);
    p.waitForFinished(120000);
    return {p.exitCode(), p.readAllStandardOutput(), p.readAllStandardError()};
}
Run cli(const QStringList& args) {
    if (onServer()) {
        const qsizetype at = args.indexOf(args.value(0) == "demo" ? "--out" : "--study");
        const QString study = at >= 0 ? args.value(at + 1) : QString();
        if (!study.isEmpty() && !QFileInfo::exists(study) && args.value(0) != "study") {
            const Run init = run(
                {"study", "init", "--study", study, "--registry", server()->url(server()->createDatabase())});
            if (init.code != 0) return init;
        }
    }
    QProcess p;
    p.start(SWAYLAB_CLI, args);
    p.waitForFinished(120000);
    return {p.exitCode(), p.readAllStandardOutput(), p.readAllStandardError()};
}
}  // namespace

class TestCli : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        if (!onServer()) return;
        if (const QString why = swaylab::test::PgCluster::unavailableReason(); !why.isEmpty())
            QSKIP(qPrintable(why));
        QVERIFY2(server()->error().isEmpty(), qPrintable(server()->error()));
    }
    void cleanupTestCase() { cluster.reset(); }
    // What a user mistypes is refused with one line saying what is wrong, on every path into the
    // registry: a tab in a name (it broke `patients list`), 30 February, a birth date in the
    // future; `record` with a protocol or a condition that does not exist (both were recorded).
    void mistypedPatientsAndProtocolsAreRefused() {
        QTemporaryDir dir;
        const QString study = dir.filePath("s");
        auto add = [&](const QString& name, const QString& birth) {
            return cli({"patients", "--study", study, "add", "--name", name, "--height-cm", "170",
                        "--mass-kg", "70", "--birth-date", birth});
        };
        for (const auto& [name, birth, why] :
             {std::tuple{QString("Anna\tRossi"), QString("1950-01-01"), "control character"},
              std::tuple{QString("Anna\nRossi"), QString("1950-01-01"), "control character"},
              std::tuple{QString("Anna Rossi"), QString("2024-02-30"), "is not a date"},
              std::tuple{QString("Anna Rossi"), QDate::currentDate().addDays(1).toString(Qt::ISODate),
                         "in the future"},
              std::tuple{QString("Anna Rossi"), QString("1890-01-01"), "over 120"}}) {
            const auto r = add(name, birth);
            QCOMPARE(r.code, 1);
            QVERIFY2(r.out.isEmpty(), r.out.constData());
            QCOMPARE(r.err.count('\n'), 1);
            QVERIFY2(r.err.contains(why), r.err.constData());
        }
        const auto ok = add("Anna Rossi", "1950-01-01");
        QCOMPARE(ok.code, 0);
        const auto edit = cli({"patients", "--study", study, "edit", ok.out.trimmed(), "--name", "A\tB"});
        QCOMPARE(edit.code, 1);
        const auto bogus =
            cli({"record", "--study", study, "--patient", ok.out.trimmed(), "--protocol", "bogus"});
        QCOMPARE(bogus.code, 2);
        QVERIFY2(bogus.err.contains("no protocol 'bogus'") && bogus.err.contains("romberg"),
                 bogus.err.constData());
        const auto cond = cli({"record", "--study", study, "--patient", ok.out.trimmed(), "--protocol",
                               "romberg", "--condition", "xx"});
        QCOMPARE(cond.code, 2);
        QVERIFY2(cond.err.contains("no condition 'xx'") && cond.err.contains("ec-firm"),
                 cond.err.constData());
        QVERIFY(QDir(study + "/trials").entryList(QDir::Files).isEmpty());
    }
    void versionHelpAndUsageErrors() {
        auto r = cli({"--version"});
        QCOMPARE(r.code, 0);
        // The version and the commit built from: git's own HEAD when the source is a checkout.
        const auto m =
            QRegularExpression(R"(^swaylab-cli (\d+\.\d+\.\d+) \(git ([0-9a-f]{7,40}|unknown)(-dirty)?\)\n$)")
                .match(QString::fromUtf8(r.out));
        QVERIFY2(m.hasMatch(), r.out.constData());
        QProcess git;
        git.start("git", {"-C", SWAYLAB_SOURCE_DIR, "rev-parse", "HEAD"});
        if (git.waitForFinished(10000) && git.exitCode() == 0)
            QVERIFY2(git.readAllStandardOutput().startsWith(m.captured(2).toLatin1()),
                     qPrintable(m.captured(2)));
        // Every result records the same.
        QTemporaryDir vdir;
        QCOMPARE(cli({"simulate", "--out", vdir.filePath("t.h5"), "--duration", "5"}).code, 0);
        const auto json = QJsonDocument::fromJson(cli({"analyze", vdir.filePath("t.h5"), "--json"}).out);
        QCOMPARE(json["trials"][0]["software_version"].toString() + "\n",
                 QString::fromUtf8(r.out).mid(QString("swaylab-cli ").size()));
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
    // A visit of imports without a condition has a report: the trials listed, not compared with the
    // norms (it refused: "no trials of ... on ...").
    void aVisitWithoutConditionsHasAReport() {
        QTemporaryDir dir;
        const QString study = dir.filePath("s");
        QCOMPARE(cli({"patients", "--study", study, "add", "--name", "No Condition", "--height-cm", "170",
                      "--mass-kg", "70", "--mrn", "NC-1"})
                     .code,
                 0);
        QCOMPARE(cli({"simulate", "--out", dir.filePath("t.h5"), "--duration", "10"}).code, 0);
        QCOMPARE(cli({"import", "--study", study, "--patient", "NC-1", dir.filePath("t.h5")}).code, 0);
        const auto r = cli({"report", "--study", study, "--patient", "NC-1", "--out", dir.filePath("r.pdf")});
        QVERIFY2(r.code == 0, r.err.constData());
        QVERIFY(QFileInfo(dir.filePath("r.pdf")).size() > 1000);
    }
    // Several inputs are analysed in parallel: each trial equals its single-input run, in input
    // order, text and HDF5 alike. The recorded SHA-256 is the one coreutils' sha256sum gives.
    void parallelAnalyzeKeepsInputOrder() {
        QTemporaryDir dir;
        const QString h5 = dir.filePath("t.h5"), csv = dir.filePath("t.csv"), csv2 = dir.filePath("u.csv");
        QCOMPARE(cli({"simulate", "--out", h5, "--duration", "30", "--seed", "5", "--no-imu"}).code, 0);
        QCOMPARE(cli({"convert", h5, csv}).code, 0);
        QCOMPARE(cli({"simulate", "--out", h5, "--duration", "20", "--seed", "6", "--no-imu"}).code, 0);
        QCOMPARE(cli({"convert", h5, csv2}).code, 0);
        auto run = [&](const QStringList& inputs) {
            return cli(QStringList{"analyze"} + inputs +
                       QStringList{"--json", "--height-cm", "170", "--mass-kg", "70"});
        };
        const Run one = run({csv});
        QCOMPARE(one.code, 0);
        const QJsonObject t = QJsonDocument::fromJson(one.out).object()["trials"].toArray().at(0).toObject();
        QVERIFY(t["measures"].toObject().size() > 100);
        QProcess sum;
        sum.start("sha256sum", {csv});
        QVERIFY(sum.waitForFinished(10000));
        QCOMPARE(t["sha256"].toString(), QString::fromLatin1(sum.readAllStandardOutput().left(64)));
        const Run all = run({csv2, csv, h5, csv2}), second = run({csv2}), third = run({h5});
        QCOMPARE(all.code, 0);
        const QJsonArray trials = QJsonDocument::fromJson(all.out).object()["trials"].toArray();
        QCOMPARE(trials.size(), 4);
        auto first = [](const Run& r) {
            return QJsonDocument::fromJson(r.out).object()["trials"].toArray().at(0).toObject();
        };
        QCOMPARE(trials.at(0).toObject(), first(second));
        QCOMPARE(trials.at(1).toObject(), t);
        QCOMPARE(trials.at(2).toObject(), first(third));
        QCOMPARE(trials.at(3).toObject(), first(second));
        // A missing input: exit 1, nothing on stdout, one line naming it.
        const Run missing = run({dir.filePath("none.csv"), h5});
        QCOMPARE(missing.code, 1);
        QVERIFY(missing.out.isEmpty());
        QVERIFY2(missing.err.contains("none.csv") && missing.err.count('\n') == 1, missing.err.constData());
        // A pipe is not a recording file: refused at once, never waited on.
        QProcess piped;
        piped.start(SWAYLAB_CLI, {"analyze", "/dev/stdin", "--json"});
        QVERIFY(piped.waitForStarted());
        QVERIFY(piped.waitForFinished(60000));
        QCOMPARE(piped.exitCode(), 1);
        QVERIFY2(piped.readAllStandardError().contains("not a regular file"), "no pipe message");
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
    // --feature-names quijoux2021: each of the toolbox's 72 features under its name, in its units,
    // the value the measure's converted (cm, cm², cm²/Hz, 1/cm, deg); refused under other
    // conventions, naming them, and for an unknown scheme.
    void featureNamesGiveTheToolboxsNamesAndUnits() {
        QTemporaryDir dir;
        const QString t = dir.filePath("t.h5");
        QCOMPARE(cli({"simulate", "--out", t, "--duration", "30", "--seed", "4", "--no-imu"}).code, 0);
        auto r = cli({"analyze", t, "--feature-names", "quijoux2021"});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("--preset quijoux2021") && r.err.contains("moments_ddof"), r.err.constData());
        r = cli({"analyze", t, "--preset", "quijoux2021", "--feature-names", "toolbox"});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("expected quijoux2021"), r.err.constData());
        r = cli(
            {"analyze", t, "--preset", "quijoux2021", "--ellipse", "chi2", "--feature-names", "quijoux2021"});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("ellipse"), r.err.constData());
        for (const bool paper : {false, true}) {
            QStringList args = {"analyze",    t, "--json", "--preset", "quijoux2021", "--feature-names",
                                "quijoux2021"};
            if (paper)
                args << "--resample"
                     << "25"
                     << "--resample-method"
                     << "swarii"
                     << "--lowpass"
                     << "10";
            r = cli(args);
            QCOMPARE(r.code, 0);
            const QJsonObject trial =
                QJsonDocument::fromJson(r.out).object()["trials"].toArray().at(0).toObject();
            QCOMPARE(trial["feature_names"].toString(), QString("quijoux2021"));
            const QJsonObject f = trial["features"].toObject();
            const QJsonObject m = trial["measures"].toObject();
            QCOMPARE(f.size(), 72);
            auto check = [&](const char* name, const char* measure, const char* unit, const char* siUnit,
                             double k) {
                const QJsonObject o = f[name].toObject();
                QCOMPARE(o["measure"].toString(), QString(measure));
                QCOMPARE(o["unit"].toString(), QString(unit));
                QCOMPARE(m[measure].toObject()["unit"].toString(), QString(siUnit));
                const double si = m[measure].toObject()["value"].toDouble();
                QVERIFY2(std::abs(o["value"].toDouble() - si * k) <= 1e-14 * std::abs(si * k), name);
            };
            check("rms_AP", "cop.rms.ap", "cm", "m", 100);
            check("mean_distance_Radius", "cop.mean_distance", "cm", "m", 100);
            check("confidence_ellipse_area_ML_AND_AP", "cop.ellipse_area_95", "cm^2", "m^2", 1e4);
            check("principal_sway_direction_ML_AND_AP", "cop.sway_direction_angle", "deg", "rad", 180 / M_PI);
            check("LFS_ML_AND_AP", "cop.length_over_area", "1/cm", "1/m", 0.01);
            check("total_power_Power_Spectrum_Density_ML", "cop.total_power.ml", "cm^2/Hz", "m^2/Hz", 1e4);
            check("short_time_diffusion_Diffusion_AP", "cop.sda_short_diffusion.ap", "cm^2", "m^2", 1e4);
            check("critical_time_Diffusion_ML", "cop.sda_critical_time.ml", "s", "s", 1);
            check("zero_crossing_SPD_AP", "cop.velocity_zero_crossings.ap", "1", "1", 1);
            check("mean_peak_Sway_Density", "cop.sway_density_mean_peak", "s", "s", 1);
            bool swarii = false;
            for (const QJsonValue& q : trial["quality"].toArray())
                swarii |= q.toObject()["id"] == "resampled_swarii";
            QCOMPARE(swarii, paper);
            QCOMPARE(trial["conventions"].toObject()["sda_regions"].toString(), QString("least-rmse"));
        }
        r = cli({"analyze", t, "--preset", "quijoux2021", "--feature-names", "quijoux2021"});
        QCOMPARE(r.code, 0);
        QVERIFY(r.out.contains("quijoux2021 names:") && r.out.contains("rms_AP"));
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
    // Control bytes from a file name, an argument or a file never reach the terminal raw: an escape
    // sequence in a name could clear the screen or forge a line of output.
    void controlBytesAreNeverEchoedRaw() {
        QTemporaryDir dir;
        const QString weird = dir.filePath(QString::fromUtf8("we\x1b[2Jird\x07.csv"));
        QFile f(weird);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("time,cop_ap,cop_ml\n0,0.001,0.002\n0.01,abc,0.002\n");
        f.close();
        const auto r = cli({"analyze", weird});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("we?[2Jird?.csv:line 3"), r.err.constData());
        const auto u = cli({QString::fromUtf8("bo\x1bgus")});
        QCOMPARE(u.code, 2);
        QVERIFY2(u.err.contains("'bo?gus'"), u.err.constData());
        for (const QByteArray& text : {r.out, r.err, u.out, u.err})
            for (char c : text)
                QVERIFY2(static_cast<unsigned char>(c) >= 0x20 || c == '\n', text.constData());
    }
    void demoStoresAnAnalysedStudy() {
        QTemporaryDir dir;
        const QString s = dir.filePath("study");
        const auto r = cli({"demo", "--out", s});
        QCOMPARE(r.code, 0);
        QVERIFY(r.out.contains("Romberg quotient"));
        QVERIFY(QFile::exists(s + (onServer() ? "/registry.conf" : "/study.sqlite")));
        QCOMPARE(QFile::exists(s + "/study.sqlite"), !onServer());
        QVERIFY(QFile::exists(s + "/exports/demo-results.json"));
        const auto t = cli({"trials", "--study", s, "--json"});
        QCOMPARE(t.code, 0);
        QCOMPARE(QJsonDocument::fromJson(t.out).array().size(), 2);
    }
    void bdsImportAndAnalyze() {
        SWAYLAB_SEPARATE_ENTRY();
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
