// A clinic day in one MainWindow, offscreen: several protocols one after another (a second one
// crashed the window), an aborted run, and every simulated trial's trunk IMU on the trial's own time
// axis (it was shifted by the trial's start: the IMU stored from the device's start).
#include <qcustomplot.h>
#include <QComboBox>
#include <QDir>
#include <QLabel>
#include <QMessageBox>
#include <QPrinter>
#include <QProcess>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <map>

#include "swaylab/core/analysis.h"
#include "swaylab/core/dsp.h"
#include "swaylab/devices/simulator_device.h"
#include "swaylab/storage/exports.h"
#include "swaylab/storage/study.h"
#include "swaylab/ui/clinical_measures.h"
#include "swaylab/ui/guided_session.h"
#include "swaylab/ui/import_dialog.h"
#include "swaylab/ui/main_window.h"
#include "swaylab/ui/measure_text.h"
#include "swaylab/ui/patient_page.h"
#include "swaylab/ui/patients_panel.h"
#include "swaylab/ui/protocol.h"
#include "swaylab/ui/protocol_panel.h"
#include "swaylab/ui/report.h"
#include "swaylab/ui/review_view.h"
#include "swaylab/ui/trends_view.h"

#include "com_truth.h"
#include "gui_fixtures.h"

using namespace swaylab;

namespace {
using test::addPatient;
using test::fastOptions;
// The simulator for a patient; its first 1.5 s with an empty plate, so that each trial starts well
// after the device (the IMU was stored from the device's start).
GuidedSession::DeviceFactory simulator(double h, double m, int* calls = nullptr,
                                       SimulatorDevice::Pacing pacing = SimulatorDevice::Pacing::Fast,
                                       double speed = 1.0) {
    return [h, m, calls, pacing, speed](const ProtocolStep& s, const Protocol& p) {
        SimulationParams sp;
        sp.height_m = h / 100.0;
        sp.mass_kg = m;
        sp.condition = s.condition.simModel.toStdString();
        sp.duration_s = p.trialSeconds() + 12;
        sp.step_on_at_s = 1.5;
        sp.imu_rate_hz = 100;
        sp.seed = 300 + static_cast<std::uint64_t>(s.repetition) * 11 +
                  (calls ? static_cast<std::uint64_t>(*calls) : 0);
        if (calls) ++*calls;
        return std::make_unique<SimulatorDevice>(sp, pacing, 0.02, speed);
    };
}
// The text of a PDF (pdftotext, poppler-utils).
QString pdfText(const QString& pdf) {
    QProcess p;
    p.start("pdftotext", {"-layout", pdf, "-"});
    p.waitForFinished(30000);
    return QString::fromUtf8(p.readAllStandardOutput());
}
// The analysed IMU COM against the simulator's true COM [m] (com_truth.h).
double imuComError(const Recording& rec) {
    return com_truth::imuComRms(analyze(rec, AnalysisOptions{}), rec);
}
}  // namespace

class TestClinicDay : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("SwayLabTest");
        QCoreApplication::setApplicationName("tst_ui_clinic_day");
    }
    // A whole clinic day in one window, as a clinician works through it: two patients; Romberg,
    // mCTSIB (one trial redone), the limits of stability and quiet stance (Esc: first "Continue
    // recording", then "End protocol"), in that order; six recordings imported with their
    // conditions; every trial reviewed; the visit's report read back; trends over three visits.
    void aWholeClinicDayForTwoPatients() {
        QTemporaryDir dir;
        const QString shots = qEnvironmentVariable("SWAYLAB_SCREENSHOTS");  // README and guide pictures
        auto shot = [&](QWidget* wdg, const char* name) {
            if (!shots.isEmpty()) wdg->grab().save(QDir(shots).filePath(QString::fromLatin1(name) + ".png"));
        };
        MainWindow w(dir.path());
        w.resize(1280, 800);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const qint64 anna = addPatient(w, "Anna Bianchi", "AB-1", 162, 58);
        int calls = 0;
        // Romberg, unattended.
        GuidedSession* g = w.startProtocol("romberg", fastOptions(), simulator(162, 58, &calls));
        QVERIFY(g);
        QTRY_COMPARE_WITH_TIMEOUT(g->phase(), GuidedSession::Phase::Finished, 60000);
        // mCTSIB: after every trial the examiner is offered Redo and Keep and continue; the first
        // trial is redone, the others kept.
        GuidedOptions attended = fastOptions();
        attended.auto_continue = false;
        g = w.startProtocol("mctsib", attended, simulator(162, 58, &calls));
        QVERIFY(g);
        ProtocolPanel* panel = w.protocolPanel();
        for (int kept = 0, redone = 0; kept < 4;) {
            QTRY_COMPARE_WITH_TIMEOUT(g->phase(), GuidedSession::Phase::Stored, 60000);
            QVERIFY(panel->button("redoTrial")->isEnabled() && panel->button("keepTrial")->isEnabled());
            if (redone == 0) {
                QTest::mouseClick(panel->button("redoTrial"), Qt::LeftButton);
                ++redone;
            } else {
                QTest::mouseClick(panel->button("keepTrial"), Qt::LeftButton);
                ++kept;
            }
        }
        QTRY_COMPARE_WITH_TIMEOUT(g->phase(), GuidedSession::Phase::Finished, 10000);
        // The limits of stability in real time (6× faster): the simulated subject reacts to the cues.
        GuidedOptions los = fastOptions();
        los.fast = false;
        g = w.startProtocol("limits-of-stability", los,
                            simulator(162, 58, &calls, SimulatorDevice::Pacing::RealTime, 6.0));
        QVERIFY(g);
        QTRY_COMPARE_WITH_TIMEOUT(g->phase(), GuidedSession::Phase::Recording, 30000);
        QTest::qWait(3000);
        shot(&w, "limits-of-stability");
        QTRY_COMPARE_WITH_TIMEOUT(g->phase(), GuidedSession::Phase::Finished, 120000);
        // Quiet stance in real time: Esc asks; "Continue recording" goes on, "End protocol" ends it.
        GuidedOptions live = fastOptions();
        live.fast = false;
        g = w.startProtocol("quiet-stance", live,
                            simulator(162, 58, &calls, SimulatorDevice::Pacing::RealTime));
        QVERIFY(g);
        QTRY_COMPARE_WITH_TIMEOUT(g->phase(), GuidedSession::Phase::Recording, 30000);
        QTest::qWait(1500);
        shot(&w, "live-view");
        auto answer = [](const char* button) {
            QTimer::singleShot(200, [button] {
                auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
                QVERIFY(box && box->objectName() == "confirmEndRun");
                QTest::mouseClick(box->findChild<QPushButton*>(QString::fromLatin1(button)), Qt::LeftButton);
            });
        };
        QAction* esc = w.findChild<QAction*>("abortAction");
        QCOMPARE(esc->shortcut(), QKeySequence(Qt::Key_Escape));
        answer("continueRun");
        esc->trigger();
        QCOMPARE(g->phase(), GuidedSession::Phase::Recording);
        answer("endRun");
        esc->trigger();
        QTRY_COMPARE_WITH_TIMEOUT(g->phase(), GuidedSession::Phase::Aborted, 30000);
        g = w.startProtocol("quiet-stance", fastOptions(), simulator(162, 58, &calls));
        QVERIFY(g);
        QTRY_COMPARE_WITH_TIMEOUT(g->phase(), GuidedSession::Phase::Finished, 60000);

        // Six recordings imported, written by the project's own CSV writer from simulated trials;
        // the import dialog names each file and the examiner gives its condition.
        QStringList files, conditions;
        const QStringList kinds = {"eo-firm", "ec-firm", "eo-foam", "ec-foam", "eo-firm", "ec-firm"};
        for (int i = 0; i < kinds.size(); ++i) {
            SimulationParams sp;
            sp.height_m = 1.62, sp.mass_kg = 58, sp.duration_s = 30, sp.condition = kinds[i].toStdString();
            sp.seed = 900 + static_cast<std::uint64_t>(i);
            const Recording rec = test::deviceRecording(sp);
            const QString f = dir.filePath(QString("home-%1.csv").arg(i + 1));
            QFile out(f);
            QVERIFY(out.open(QIODevice::WriteOnly));
            out.write(QByteArray::fromStdString(trialCsv(rec, analyze(rec, AnalysisOptions{}))));
            files << f;
        }
        bool named = false;
        QTimer::singleShot(200, [&] {
            auto* d = qobject_cast<ImportDialog*>(QApplication::activeModalWidget());
            QVERIFY(d);
            named = d->table()->item(5, 0)->text() == "home-6.csv";
            for (int i = 0; i < kinds.size(); ++i) {
                auto* box = qobject_cast<QComboBox*>(d->table()->cellWidget(i, 1));
                box->setCurrentIndex(box->findData(kinds[i]));
            }
            d->accept();
        });
        QCOMPARE(w.askImport(anna, files), 6);
        QVERIFY(named);

        // Every trial: its protocol, condition and status; reviewed on the review screen.
        const auto trials = w.study()->listTrials(anna);
        QMap<QString, int> byProtocol;
        int aborted = 0, redone = 0, imported = 0;
        for (const TrialRow& t : trials) {
            ++byProtocol[t.protocol];
            aborted += t.status == "aborted";
            redone += t.review_status == "rejected";
            if (t.protocol == "import") {
                ++imported;
                QVERIFY2(kinds.contains(t.condition), qPrintable(t.condition));
            }
            QVERIFY(w.reviewTrial(t.uuid));
            QVERIFY2(w.review()->header()->text().contains(conditionLabel(t.condition)),
                     qPrintable(w.review()->header()->text()));
            QTableWidget* clinical = w.review()->clinicalTable();
            QVERIFY(clinical->rowCount() > 0);
            if (isLosTrial(t.protocol, t.condition)) {
                QCOMPARE(clinical->rowCount(), 9);  // eight directions and the composite
                shot(&w, "review-los");
            } else if (t.status == "complete") {
                QCOMPARE(clinical->item(0, 0)->data(Qt::UserRole).toString(), QString("cop.mean_velocity"));
                QVERIFY2(!clinical->item(0, 2)->text().isEmpty(), "no norm shown");
                if (t.condition == "ec-firm" && t.protocol == "romberg") shot(&w, "review");
            }
            if (t.protocol == "import") continue;
            // One time axis: the trial's first sample at 0, the device's time of it recorded (the
            // IMU was stored from the device's start, the plate from the trial's).
            const TrialFileContents c = readTrialFile(w.study()->trialPath(t.uuid).toStdString());
            const Recording& rec = c.recording;
            QVERIFY(!rec.time.empty());
            QVERIFY2(std::abs(rec.time.front()) < 1e-9, qPrintable(QString::number(rec.time.front())));
            QVERIFY(std::stod(rec.metadata.at("trial.device_time_start_s")) > 1.0);
            if (t.status != "complete" || t.protocol == "limits-of-stability") continue;
            QVERIFY(rec.imu);
            const double imuSeconds = static_cast<double>(rec.imu->size()) / rec.imu->fs;
            QVERIFY2(std::abs(imuSeconds - rec.duration()) < 0.05,
                     qPrintable(QString("IMU %1 s, plate %2 s").arg(imuSeconds).arg(rec.duration())));
            const double e = imuComError(rec);
            QVERIFY2(
                e < 1e-3,
                qPrintable(QString("%1 %2: IMU COM %3 mm RMS").arg(t.protocol, t.condition).arg(e * 1e3)));
        }
        QCOMPARE(byProtocol.value("romberg"), 2);
        QCOMPARE(byProtocol.value("mctsib"), 5);  // four conditions, one of them redone
        QCOMPARE(byProtocol.value("limits-of-stability"), 1);
        QCOMPARE(byProtocol.value("quiet-stance"), 4);  // the aborted one, then three repetitions
        QCOMPARE(imported, 6);
        QCOMPARE(aborted, 1);
        QCOMPARE(redone, 1);

        // The patient page: each trial in words, the session's quotients as in the report.
        w.patients()->selectPatient(anna);
        w.tabs()->setCurrentWidget(w.patientPage());
        QCOMPARE(w.patientPage()->trialCount(), static_cast<int>(trials.size()));
        shot(&w, "patients");
        // The visit's report: the conditions titled, the LOS results, the quotients and ratios.
        const ReportOptions ro;
        const ReportData data = buildReport(*w.study(), anna, {}, ro);
        const QString pdf = dir.filePath("visit.pdf");
        const int pages = writeReportPdf(data, ro, pdf);
        QVERIFY(pages >= 2);
        // The print preview lays out the same pages as the PDF.
        QPrinter printer(QPrinter::HighResolution);
        setUpReportPage(&printer);
        printer.setResolution(kReportDpi);
        printer.setOutputFormat(QPrinter::PdfFormat);
        printer.setOutputFileName(dir.filePath("preview.pdf"));
        QCOMPARE(renderReport(data, ro, &printer), pages);
        const QString text = pdfText(pdf);
        for (const char* s :
             {"The visit at a glance", "Eyes open, firm surface", "Eyes closed, firm surface",
              "Eyes open, foam", "Eyes closed, foam", "Limits of stability, trial 1", "Reaction", "Endpoint",
              "Directional", "Forward right", "Backward left", "Composite", "Signature", "Romberg quotient",
              "Visual ratio", "Vestibular ratio", "Somatosensory ratio", "Interpretation"})
            QVERIFY2(text.contains(s), qPrintable(QString("%1 not in the report").arg(s)));
        QVERIFY2(!text.contains(", :"), "an untitled condition");
        QVERIFY2(!text.contains("Equilibrium score, Limits"), "an equilibrium score for the LOS trial");
        if (!shots.isEmpty())  // page 1 as the README shows it (poppler-utils)
            QProcess::execute("pdftoppm", {"-png", "-r", "70", "-f", "1", "-l", "1", "-singlefile", pdf,
                                           QDir(shots).filePath("report-page1")});
        const SessionSummary summary = sessionSummary(trials, latestDay(trials));
        for (const QString& line : summary.lines())
            QVERIFY2(w.patientPage()->sessionSummary()->text().contains(line.toHtmlEscaped()),
                     qPrintable(line));
        // The mCTSIB's sensory ratios (and the Romberg quotient) from the trial files themselves: the
        // median COP velocity of each condition's complete, kept trials of the day, divided.
        std::map<QString, std::vector<double>> velocity;
        for (const auto& t : trials) {
            if (t.status != "complete" || t.review_status == "rejected" ||
                t.protocol == "limits-of-stability" || t.recorded_utc.left(10) != latestDay(trials))
                continue;
            for (const auto& m : readTrialFile(w.study()->trialPath(t.uuid).toStdString()).measures)
                if (m.id == "cop.mean_velocity" && m.value) velocity[t.condition].push_back(*m.value);
        }
        auto medianOf = [](std::vector<double> v) {
            std::sort(v.begin(), v.end());
            const std::size_t k = v.size();
            return k % 2 ? v[k / 2] : (v[k / 2 - 1] + v[k / 2]) / 2;
        };
        const std::map<QString, std::pair<QString, QString>> ratios = {
            {"Somatosensory ratio", {"ec-firm", "eo-firm"}},
            {"Visual ratio", {"eo-foam", "eo-firm"}},
            {"Vestibular ratio", {"ec-foam", "eo-firm"}}};
        int checked = 0;
        for (const auto& q : summary.quotients) {
            const auto r = ratios.find(q.name);
            if (r == ratios.end()) continue;
            QCOMPARE(q.measure, std::string("cop.mean_velocity"));
            const double want = medianOf(velocity[r->second.first]) / medianOf(velocity[r->second.second]);
            QVERIFY2(std::abs(q.value - want) < 1e-9 * want,
                     qPrintable(QString("%1: %2, from the files %3").arg(q.name).arg(q.value).arg(want)));
            ++checked;
        }
        QCOMPARE(checked, 3);

        // A second patient seen on three visits: the trends with their MDC band, never below zero.
        const qint64 luca = addPatient(w, "Luca Verdi", "LV-2", 178, 81);
        for (int visit = 0; visit < 3; ++visit)
            for (int rep = 0; rep < 3; ++rep) {
                SimulationParams sp;
                sp.height_m = 1.78, sp.mass_kg = 81, sp.duration_s = 30;
                sp.seed = 500 + static_cast<std::uint64_t>(visit * 10 + rep);
                const Recording rec = test::deviceRecording(sp);
                TrialInfo info;
                info.patient_id = std::to_string(luca);
                info.protocol = "quiet-stance";
                info.condition = "eo-firm";
                info.repetition = rep + 1;
                info.status = "complete";
                info.recorded_utc =
                    QDate(2026, 3 + 3 * visit, 10).toString(Qt::ISODate).toStdString() + "T09:00:00Z";
                const TrialResult r = analyze(rec, AnalysisOptions{});
                w.study()->storeTrial(rec, info, &r);
            }
        w.patients()->reload();
        w.patients()->selectPatient(luca);
        w.tabs()->setCurrentWidget(w.trends());
        const Trend& tr = w.trends()->trend();
        QCOMPARE(tr.points.size(), std::size_t{3});
        QVERIFY(tr.mdc.has_value());
        QCOMPARE(w.trends()->plot()->xAxis->tickVector().size(), 3);  // one tick per visit
        QVERIFY(w.trends()->plot()->yAxis->range().lower >= 0);
        shot(&w, "trends");
    }
};

QTEST_MAIN(TestClinicDay)
#include "tst_clinic_day.moc"
