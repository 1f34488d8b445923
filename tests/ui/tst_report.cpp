// The clinical report from `swaylab-cli report` on a study with the real BDS trials (eyes open and
// eyes closed, firm), checked through the text pdftotext extracts: the patient, the conditions,
// the measure names with values and units, the Romberg quotient, the norms; the anonymised variant;
// and the normative comparison itself (z-score by hand, refusal on other conventions).
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <cmath>

#include "separate_entry.h"
#include "swaylab/storage/exports.h"
#include "swaylab/storage/study.h"
#include "swaylab/ui/norms.h"
#include "swaylab/ui/report.h"

using namespace swaylab;

namespace {
const QString kData = QStringLiteral(SWAYLAB_SHARED_DATA "/bds");
QString run(const QStringList& args, int* code = nullptr) {
    QProcess p;
    p.start(QStringLiteral(SWAYLAB_CLI), args);
    p.waitForFinished(120000);
    if (code) *code = p.exitCode();
    return QString::fromUtf8(p.readAllStandardOutput() + p.readAllStandardError());
}
QString pdfText(const QString& pdf) {
    QProcess p;
    p.start("pdftotext", {"-layout", pdf, "-"});
    p.waitForFinished(60000);
    return QString::fromUtf8(p.readAllStandardOutput());
}
double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}
}  // namespace

class TestReport : public QObject {
    Q_OBJECT
  private slots:
    void zScoreByHandAndRefusal() {
        const auto tables = builtinNormTables();
        QCOMPARE(tables.size(), std::size_t{2});
        const NormTable& bds = tables[0];
        QVERIFY(bds.citation.contains("PeerJ 4:e2648"));
        const auto describe = Conventions::preset_bds().describe();
        // 0.945 cm² for a 33-year-old, eyes open firm: (0.945 − 2.492) / 2.149.
        const auto c = compareWithNorms(bds, "cop.ellipse_area_95", 0.945e-4, 33, "eo-firm", describe);
        QVERIFY(!c.refused);
        QCOMPARE(c.group, QString("young"));
        QCOMPARE(normGroupName(c.group), QString("young adults"));  // as the report and review show it
        QVERIFY(std::abs(*c.z - (0.945 - 2.492) / 2.149) < 1e-12);
        // The percentile from the BDS subjects' own (../shared/data/README.md: young, eyes open firm,
        // area P5 0.675, P25 1.126): 5 + 20·(0.945 − 0.675)/(1.126 − 0.675), not the normal
        // approximation's 23.7 (the area's SD is close to its mean).
        QCOMPARE(c.method, PercentileMethod::SubjectPercentiles);
        QVERIFY2(std::abs(*c.percentile - (5 + 20 * (0.945 - 0.675) / (1.126 - 0.675))) < 1e-9,
                 qPrintable(QString::number(*c.percentile)));
        QCOMPARE(c.band, NormBand::Typical);
        // Between P75 (3.076) and P95 (5.932): borderline; above P95: outside, flagged beyond.
        QCOMPARE(compareWithNorms(bds, "cop.ellipse_area_95", 4.0e-4, 33, "eo-firm", describe).band,
                 NormBand::Borderline);
        const auto far = compareWithNorms(bds, "cop.ellipse_area_95", 9.0e-4, 33, "eo-firm", describe);
        QCOMPARE(far.band, NormBand::Outside);
        QVERIFY(far.beyondTable && *far.percentile == 95);
        // Old group, eyes closed foam, velocity 7 cm/s: z = (7 − 4.375)/1.111, above P95 (6.263).
        const auto o = compareWithNorms(bds, "cop.mean_velocity", 0.07, 71, "ec-foam", describe);
        QCOMPARE(o.group, QString("old"));
        QVERIFY(std::abs(*o.z - (7 - 4.375) / 1.111) < 1e-12);
        QCOMPARE(o.band, NormBand::Outside);
        // PDS has mean ± SD only: a log-normal with that mean and SD. Young, eyes open rigid, area
        // 2.55 ± 1.24 cm²: σ² = ln(1 + (1.24/2.55)²), μ = ln 2.55 − σ²/2; at 2.0 cm², Φ((ln 2 − μ)/σ).
        const NormTable& pds = tables[1];
        const auto l = compareWithNorms(pds, "cop.ellipse_area_95", 2.0e-4, 30, "eo-firm", describe);
        QVERIFY2(!l.refused, qPrintable(l.reason));
        QCOMPARE(l.method, PercentileMethod::LogNormal);
        const double s2 = std::log(1 + (1.24 / 2.55) * (1.24 / 2.55)), mu = std::log(2.55) - s2 / 2;
        QVERIFY(std::abs(*l.percentile - 100 * normalCdf((std::log(2.0) - mu) / std::sqrt(s2))) < 1e-9);
        // Another ellipse convention: refused, and the reason names the option.
        Conventions other = Conventions::preset_bds();
        other.set("ellipse", "confidence");
        const auto r =
            compareWithNorms(bds, "cop.ellipse_area_95", 0.945e-4, 33, "eo-firm", other.describe());
        QVERIFY(r.refused);
        QVERIFY(!r.z);
        QVERIFY2(r.reason.contains("ellipse: confidence") && r.reason.contains("prediction"),
                 qPrintable(r.reason));
        // A condition without norms is said, not guessed.
        const auto n = compareWithNorms(bds, "cop.mean_velocity", 0.01, 33, "tandem-eo", describe);
        QVERIFY(n.refused && n.reason.contains("no norm"));
    }
    // The report's COP/COM time series are drawn on the recording's time axis: a trial analysed from
    // 21 s on (its longest valid stretch, or after a trim) has its time ticks from 21 s, as the review
    // screen and the quality flags give it; they started at 0 whatever the trial's start. With the
    // axis from start_time the same signals drawn with start_time 0 and 21 differ (the ticks, their
    // grid lines); with the old axis they were the same image.
    void timeSeriesAxisIsTheRecordingsTime() {
        TrialResult r;
        r.fs = 100.0;
        for (int i = 0; i < 3000; ++i) {
            r.cop.ap.push_back(0.004 * std::sin(0.01 * i));
            r.cop.ml.push_back(0.002 * std::cos(0.013 * i));
        }
        const QImage fromZero = timeSeriesImage(r, QSize(1100, 860), false);
        r.start_time = 21.0;
        const QImage from21 = timeSeriesImage(r, QSize(1100, 860), false);
        QCOMPARE(from21.size(), fromZero.size());
        QVERIFY2(from21 != fromZero, "the time axis does not follow the analysed stretch's start");
        r.start_time = 0.0;
        QVERIFY(timeSeriesImage(r, QSize(1100, 860), false) == fromZero);  // drawing is deterministic
    }
    // The closing method and conventions block is never cut across two pages (it used to start at
    // the foot of one page and leave its last lines alone on the next). Each quality flag moves it
    // down one line: 0..69 flags take its start across a page boundary.
    void methodBlockStaysOnOnePage() {
        QTemporaryDir dir;
        auto pageText = [](const QString& pdf, int page) {
            QProcess p;
            p.start("pdftotext",
                    {"-layout", "-f", QString::number(page), "-l", QString::number(page), pdf, "-"});
            p.waitForFinished(60000);
            return QString::fromUtf8(p.readAllStandardOutput());
        };
        int moved = 0;  // reports whose method block starts a page of its own
        for (int flags = 0; flags < 70; ++flags) {
            ReportData d;
            d.displayName = QStringLiteral("Test Patient");
            d.visitDate = QStringLiteral("2026-12-16");
            d.version = QStringLiteral("test");
            d.normsCitation = QStringLiteral(
                "Santos DA, Duarte M (2016). A public data set of human balance "
                "evaluations. PeerJ 4:e2648.");
            d.conventionsText =
                QStringLiteral("preset = bds; ellipse = prediction; velocity_divisor = n; ").repeated(6);
            for (int i = 0; i < flags; ++i)
                d.quality << QStringLiteral("Eyes open, trial %1: a quality flag").arg(i + 1);
            const QString pdf = dir.filePath(QStringLiteral("r%1.pdf").arg(flags));
            const int pages = writeReportPdf(d, ReportOptions{}, pdf);
            int method = 0, conventions = 0;
            for (int page = 1; page <= pages; ++page) {
                const QString t = pageText(pdf, page);
                for (const QString& line : t.split('\n'))
                    if (line.trimmed() == QLatin1String("Method")) method = page;
                if (t.contains(QLatin1String("Conventions:"))) conventions = page;
            }
            QVERIFY2(method > 0 && method == conventions,
                     qPrintable(QString("%1 flags: Method on page %2, Conventions on page %3")
                                    .arg(flags)
                                    .arg(method)
                                    .arg(conventions)));
            moved += method > 1 && pageText(pdf, method).trimmed().startsWith(QLatin1String("Method"));
        }
        QVERIFY(moved > 0);  // some of them needed the block moved to a page of its own
    }
    void cliReportOnRealBdsTrials() {
        SWAYLAB_SEPARATE_ENTRY();
        if (!QFileInfo::exists(kData + "/BDS00001.txt"))
            QSKIP("../shared/data/bds is absent: no real trials to report on");
        if (QStandardPaths::findExecutable("pdftotext").isEmpty())
            QFAIL("pdftotext (poppler-utils) is missing");
        QTemporaryDir dir;
        const QString study = dir.filePath("study");
        int code = 0;
        run({"patients", "--study", study, "add", "--name", "Sofia Marino", "--height-cm", "157.5",
             "--mass-kg", "54.2", "--birth-date", "1993-05-02", "--sex", "F", "--mrn", "BDS-1"},
            &code);
        QCOMPARE(code, 0);
        QStringList eo = {"import", "--study", study, "--patient", "1", "--condition", "eo-firm"};
        QStringList ec = {"import", "--study", study, "--patient", "1", "--condition", "ec-firm"};
        for (int i = 1; i <= 3; ++i) eo << kData + QString("/BDS%1.txt").arg(i, 5, 10, QChar('0'));
        for (int i = 4; i <= 6; ++i) ec << kData + QString("/BDS%1.txt").arg(i, 5, 10, QChar('0'));
        run(eo, &code);
        QCOMPARE(code, 0);
        run(ec, &code);
        QCOMPARE(code, 0);
        // The imported trials are numbered per condition and day, as a guided protocol numbers them.
        {
            const QJsonArray a =
                QJsonDocument::fromJson(run({"trials", "--study", study, "--json"}).toUtf8()).array();
            QStringList reps;
            for (const auto& v : a) {
                const QJsonObject o = v.toObject();
                reps << o["condition"].toString() + QString::number(o["repetition"].toInt());
            }
            reps.sort();
            QCOMPARE(reps,
                     (QStringList{"ec-firm1", "ec-firm2", "ec-firm3", "eo-firm1", "eo-firm2", "eo-firm3"}));
        }
        // An eyes-open trial on foam in which the subject half stepped off for a second (Fz 5 N from
        // 20 to 21 s): its warnings are in the report's quality section, in their own words.
        {
            QFile in(kData + "/BDS00001.txt"), out(dir.filePath("stepped.txt"));
            QVERIFY(in.open(QIODevice::ReadOnly) && out.open(QIODevice::WriteOnly));
            int row = 0;
            while (!in.atEnd()) {
                QByteArray line = in.readLine();
                if (row >= 2001 && row <= 2100) {  // rows 2001–2100: 20.01–21.00 s
                    QList<QByteArray> f = line.split('\t');
                    f[3] = "5.000000";
                    line = f.join('\t');
                }
                out.write(line);
                ++row;
            }
        }
        run({"import", "--study", study, "--patient", "1", "--condition", "eo-foam",
             dir.filePath("stepped.txt")},
            &code);
        QCOMPARE(code, 0);
        const QString pdf = dir.filePath("report.pdf");
        const QString out = run({"report", "--study", study, "--patient", "1", "--out", pdf, "--clinic",
                                 "Ambulatorio di Posturografia", "--examiner", "Dr. L. Ferri"},
                                &code);
        QVERIFY2(code == 0, qPrintable(out));
        QVERIFY(out.contains("page(s)"));
        const QString text = pdfText(pdf);
        for (const char* s : {"Sofia Marino", "BDS-1", "Ambulatorio di Posturografia", "Dr. L. Ferri",
                              "Eyes open, firm surface", "Eyes closed, firm surface", "95 % ellipse area",
                              "mean velocity", "mean power frequency", "cm²", "cm/s", "Hz",
                              "Romberg quotient", "Santos", "Page 1 of", "preset bds"})
            QVERIFY2(text.contains(QString::fromUtf8(s)), s);
        QVERIFY2(text.contains(QRegularExpression(
                     "foam surface, trial 1:\\s+100 sample\\(s\\) with vertical force below")),
                 qPrintable(text.mid(text.indexOf("Quality"), 600)));
        // ... and where: as stored in the trial file with the flags.
        QVERIFY2(text.contains(QRegularExpression(
                     "with vertical force below[^()]*\\([^()]*\\)\\s+\\(at\\s+20\\.0–21\\.0\\s+s\\)")),
                 qPrintable(text.mid(text.indexOf("Quality"), 600)));
        // The values are the medians of the authors' published values for these trials.
        QFile ref(kData + "/reference_values.csv");
        QVERIFY(ref.open(QIODevice::ReadOnly));
        const QStringList header = QString::fromUtf8(ref.readLine()).trimmed().split(',');
        const int colFile = 0, colArea = static_cast<int>(header.indexOf("COParea_cm2")),
                  colVel = static_cast<int>(header.indexOf("COPvelo_cm_s"));
        QVERIFY(colArea > 0 && colVel > 0);
        std::vector<double> areaEo, areaEc, velEo;
        while (!ref.atEnd()) {
            const QStringList f = QString::fromUtf8(ref.readLine()).trimmed().split(',');
            if (f.size() <= std::max(colArea, colVel)) continue;
            const int n = QString(f[colFile]).remove(QRegularExpression("[^0-9]")).toInt();
            if (n >= 1 && n <= 3)
                areaEo.push_back(f[colArea].toDouble()), velEo.push_back(f[colVel].toDouble());
            if (n >= 4 && n <= 6) areaEc.push_back(f[colArea].toDouble());
        }
        QCOMPARE(areaEo.size(), std::size_t{3});
        const QString a = QString::number(median(areaEo), 'f', 3), v = QString::number(median(velEo), 'f', 3);
        QVERIFY2(text.contains(
                     QRegularExpression("95 % ellipse area\\s+" + QRegularExpression::escape(a) + "\\s+cm²")),
                 qPrintable("area " + a));
        QVERIFY2(text.contains(QRegularExpression("COP mean velocity\\s+" + QRegularExpression::escape(v) +
                                                  "\\s+cm/s")),
                 qPrintable("velocity " + v));
        const QString rq = QString::number(median(areaEc) / median(areaEo), 'f', 2);
        QVERIFY2(text.contains(QRegularExpression("Romberg quotient.*95 % ellipse area: " +
                                                  QRegularExpression::escape(rq))),
                 qPrintable("Romberg " + rq));
        // z against the BDS young eyes-open norm, by hand.
        const QString z = QString::number((median(areaEo) - 2.492) / 2.149, 'f', 2);
        QVERIFY2(text.contains(z), qPrintable("z " + z));
        // Anonymised: no name, MRN or birth date.
        const QString anon = dir.filePath("anon.pdf");
        run({"report", "--study", study, "--patient", "BDS-1", "--out", anon, "--anonymise"}, &code);
        QCOMPARE(code, 0);
        const QString at = pdfText(anon);
        QVERIFY(!at.contains("Sofia") && !at.contains("Marino") && !at.contains("BDS-1") &&
                !at.contains("1993"));
        // One pseudonym: the research export's, and the visit as days since the first, no date.
        {
            Study st(study);
            const qint64 id = st.listPatients().front().id;
            QVERIFY2(at.contains("Patient " + patientPseudonym(st, id)), qPrintable(at.left(400)));
        }
        QVERIFY(at.contains("day 0 since the first visit"));
        QVERIFY2(!at.contains(QRegularExpression("20[0-9][0-9]-[01][0-9]-[0-3][0-9]")),
                 "a date in the report");
        QVERIFY(at.contains("33 years"));
        // Reports hold a name, an MRN and a birth date: owner-only files, in an owner-only exports/.
        QCOMPARE(QFileInfo(anon).permissions() & QFileDevice::Permissions(0x0077),
                 QFileDevice::Permissions{});
        const QString byDefault = run({"report", "--study", study, "--patient", "BDS-1"}, &code).trimmed();
        QCOMPARE(code, 0);
        const QString written = byDefault.section('\t', 0, 0);
        QVERIFY2(QFileInfo::exists(written), qPrintable(byDefault));
        QCOMPARE(QFileInfo(written).permissions() & QFileDevice::Permissions(0x0077),
                 QFileDevice::Permissions{});
        QCOMPARE(QFileInfo(QFileInfo(written).path()).permissions() & QFileDevice::Permissions(0x0077),
                 QFileDevice::Permissions{});
        // Bad input: an unknown patient is a clear error, no file.
        const QString bad =
            run({"report", "--study", study, "--patient", "99", "--out", dir.filePath("x.pdf")}, &code);
        QCOMPARE(code, 1);
        QVERIFY(bad.contains("no patient"));
        QVERIFY(!QFileInfo::exists(dir.filePath("x.pdf")));
    }
};

QTEST_MAIN(TestReport)
#include "tst_report.moc"
