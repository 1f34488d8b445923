// Review, norms, trends and exports in the real widgets: a trial with its ellipse and table, a
// z-score matching a hand calculation from the norms table, a comparison refused on other
// conventions, trends over three visits with the MDC, plot exports in PNG/SVG/PDF, the table as
// tab-separated text, the review stored in the study, and the report from the GUI.
#include <qcustomplot.h>

#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QProcess>
#include <QRegularExpression>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QtTest>
#include <numbers>

#include <QPrinter>
#include "closed_forms.h"
#include "swaylab/core/analysis.h"
#include "swaylab/core/simulation.h"
#include "swaylab/storage/study.h"
#include "swaylab/ui/main_window.h"
#include "swaylab/ui/patient_page.h"
#include "swaylab/ui/patients_panel.h"
#include "swaylab/ui/report.h"
#include "swaylab/ui/review_view.h"
#include "swaylab/ui/settings_dialog.h"
#include "swaylab/ui/trends_view.h"

using namespace swaylab;

namespace {
QString store(Study& s, qint64 pid, const QString& day, int rep, std::uint64_t seed, const Conventions& c,
              const char* condition = "eo-firm", double duration_s = 30) {
    SimulationParams sp;
    sp.duration_s = duration_s;
    sp.height_m = 1.70;
    sp.mass_kg = 68;
    sp.condition = condition;
    sp.seed = seed;
    const Recording rec = simulate(sp);
    AnalysisOptions o;
    o.conventions = c;
    const TrialResult r = analyze(rec, o);
    TrialInfo info;
    info.patient_id = std::to_string(pid);
    info.protocol = "quiet-stance";
    info.condition = condition;
    info.repetition = rep;
    info.recorded_utc = QStringLiteral("%1T10:0%2:00Z").arg(day).arg(rep).toStdString();
    info.examiner = "Dr. Test";
    return s.storeTrial(rec, info, &r);
}
// A patient of the older norm group (76 at the trials).
qint64 addOlderPatient(Study& s) {
    Patient p;
    p.name = "Rita Gallo";
    p.mrn = "RG-7";
    p.birth_date = "1950-06-01";
    p.height_cm = 162;
    p.mass_kg = 60;
    return s.addPatient(p);
}
// The main window at 1400 × 900 on screen with the trial in its review.
bool shownInReview(MainWindow& w, const QString& uuid) {
    w.resize(1400, 900);
    w.show();
    return QTest::qWaitForWindowExposed(&w) && w.review()->showTrial(w.study(), uuid);
}
}  // namespace

class TestReview : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("SwayLabTest");
        QCoreApplication::setApplicationName("tst_ui_review");
    }
    void reviewNormsTrendsExports() {
        QTemporaryDir dir;
        QStringList uuids;
        QString prieto;
        {
            Study s(dir.path());
            Patient p;
            p.name = "Carla Fontana";
            p.mrn = "CF-3";
            p.birth_date = "1985-02-10";  // 41 at the visits: young group
            p.height_cm = 170;
            p.mass_kg = 68;
            const qint64 pid = s.addPatient(p);
            int seed = 1;
            for (const char* day : {"2026-01-12", "2026-04-20", "2026-09-07"})
                for (int r = 1; r <= 3; ++r)
                    uuids << store(s, pid, day, r, static_cast<std::uint64_t>(seed++),
                                   Conventions::preset_bds());
            prieto = store(s, pid, "2026-09-07", 4, 99, Conventions::preset_prieto1996(), "ec-firm");
        }
        MainWindow w(dir.path());
        w.resize(1400, 900);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.patients()->selectPatient(w.study()->listPatients().front().id);
        QCOMPARE(w.patientPage()->trialCount(), 10);
        QCOMPARE(w.patientPage()->history()->topLevelItemCount(), 3);
        // Double-click the first trial of the first visit (newest first: 2026-09-07).
        QTreeWidget* tree = w.patientPage()->history();
        QTreeWidgetItem* item = nullptr;
        for (int i = 0; i < tree->topLevelItemCount() && !item; ++i)
            for (int c = 0; c < tree->topLevelItem(i)->childCount(); ++c)
                if (tree->topLevelItem(i)->child(c)->data(0, Qt::UserRole).toString() == uuids.front())
                    item = tree->topLevelItem(i)->child(c);
        QVERIFY(item);
        tree->scrollToItem(item);
        const QPoint at = tree->visualItemRect(item).center();
        QTest::mouseClick(tree->viewport(), Qt::LeftButton, Qt::NoModifier,
                          at);  // a double-click follows a press
        QTest::mouseDClick(tree->viewport(), Qt::LeftButton, Qt::NoModifier, at);
        QTRY_COMPARE(w.tabs()->currentWidget(), static_cast<QWidget*>(w.review()));
        ReviewView* rv = w.review();
        QCOMPARE(rv->uuid(), uuids.front());
        // 1. The ellipse drawn is the stored 95 % prediction ellipse; another convention redraws it.
        const auto file = readTrialFile(w.study()->trialPath(uuids.front()).toStdString());
        double stored = 0;
        for (const auto& m : file.measures)
            if (m.id == "cop.ellipse_area_95") stored = *m.value;
        QVERIFY(stored > 0);
        QVERIFY2(std::abs(rv->shownEllipseArea() - stored) < 1e-9 * stored,
                 qPrintable(QString("%1 vs %2").arg(rv->shownEllipseArea()).arg(stored)));
        QVERIFY(rv->plot("stabilogram")->plottableCount() >= 2);
        // Areas and power in squared units (QString::arg once read "%2²" as placeholder 22 and
        // dropped the ²: the legend gave the ellipse area in cm).
        {
            QString legend;
            for (int i = 0; i < rv->plot("stabilogram")->plottableCount(); ++i)
                legend += rv->plot("stabilogram")->plottable(i)->name() + '\n';
            QVERIFY2(legend.contains(QRegularExpression("95 % ellipse: [0-9.]+ (mm|cm)²")),
                     qPrintable(legend));
            QVERIFY2(rv->plot("spectrum")->yAxis->label().contains(QRegularExpression("(mm|cm)²/Hz")),
                     qPrintable(rv->plot("spectrum")->yAxis->label()));
            QVERIFY2(rv->plot("diffusion")->yAxis->label().contains(QRegularExpression("\\[(mm|cm)²\\]")),
                     qPrintable(rv->plot("diffusion")->yAxis->label()));
        }
        rv->ellipseChooser()->setCurrentIndex(rv->ellipseChooser()->findData("confidence"));
        {
            // The same COP, the confidence ellipse of Prieto et al. 1996 computed here directly:
            // 2π·F(0.95; 2, n−2)·√(s_ap²·s_ml² − s_apml²), F(0.95; 2, m) = (m/2)·(0.05^(−2/m) − 1).
            AnalysisOptions o;
            o.all_com_methods = false;
            const TrialResult r = analyze(file.recording, o);
            const Series& ap = r.cop.ap;
            const Series& ml = r.cop.ml;
            const double n = static_cast<double>(ap.size());
            double ma = 0, mm = 0;
            for (std::size_t i = 0; i < ap.size(); ++i) ma += ap[i] / n, mm += ml[i] / n;
            double saa = 0, smm = 0, sam = 0;
            for (std::size_t i = 0; i < ap.size(); ++i) {
                saa += (ap[i] - ma) * (ap[i] - ma);
                smm += (ml[i] - mm) * (ml[i] - mm);
                sam += (ap[i] - ma) * (ml[i] - mm);
            }
            const double d = n - Conventions::preset_bds().moments_ddof;  // the preset's divisor
            const double f95 = closed_form::f95TwoDf(n - 2);
            const double expected =
                2 * std::numbers::pi * f95 * std::sqrt((saa / d) * (smm / d) - (sam / d) * (sam / d));
            QVERIFY(std::abs(rv->shownEllipseArea() - expected) < 1e-9 * expected);
            QVERIFY(std::abs(expected - stored) > 1e-7 * stored);  // close for long trials, not equal
        }
        // Every COM method is selectable and drawn.
        QVERIFY(rv->comChooser()->count() >= 4);
        rv->comChooser()->setCurrentIndex(rv->comChooser()->findData("zero_point"));
        QVERIFY(rv->plot("timeseries")->graphCount() == 4);
        QCOMPARE(rv->plot("spectrum")->graphCount(), 2);
        // Diffusion: the MSD of each axis, its two log–log fits, and the critical points.
        QCOMPARE(rv->plot("diffusion")->graphCount(), 2 + 4 + 1);
        {
            QCustomPlot* d = rv->plot("diffusion");
            const QCPGraph* cp = d->graph(d->graphCount() - 1);
            QCOMPARE(cp->dataCount(), 2);
            // At the stored critical points of the COP, ap and ml (the plot keeps them by Δt).
            const auto stored = readTrialFile(w.study()->trialPath(uuids.front()).toStdString());
            for (const char* id : {"cop.sda_critical_time.ap", "cop.sda_critical_time.ml"}) {
                double tc = 0;
                for (const auto& m : stored.measures)
                    if (m.id == id && m.value) tc = *m.value;
                QVERIFY2(tc > 0, id);
                const bool shown = std::abs(cp->data()->at(0)->key - tc) < 1e-9 * tc ||
                                   std::abs(cp->data()->at(1)->key - tc) < 1e-9 * tc;
                QVERIFY2(shown, qPrintable(QString("%1: %2 not among %3, %4")
                                               .arg(id)
                                               .arg(tc)
                                               .arg(cp->data()->at(0)->key)
                                               .arg(cp->data()->at(1)->key)));
            }
        }
        // 2. The table: id, name, value, unit; and the z-score by hand from the BDS table
        //    (young, eyes open, firm: 2.492 ± 2.149 cm²).
        QTableWidget* t = rv->table();
        int areaRow = -1;
        for (int r = 0; r < t->rowCount(); ++r)
            if (t->item(r, 6)->text() == "cop.ellipse_area_95") areaRow = r;
        QVERIFY(areaRow >= 0);
        QCOMPARE(t->item(areaRow, 2)->text(), QString("cm²"));
        QVERIFY(std::abs(t->item(areaRow, 1)->data(Qt::UserRole).toDouble() - stored * 1e4) < 1e-9);
        const double zHand = (stored * 1e4 - 2.492) / 2.149;
        QVERIFY(t->item(areaRow, 4));
        QVERIFY2(std::abs(t->item(areaRow, 4)->data(Qt::UserRole).toDouble() - zHand) < 1e-12,
                 qPrintable(t->item(areaRow, 4)->text()));
        QCOMPARE(t->item(areaRow, 4)->text(), QString::number(zHand, 'f', 2));
        // 3. Copy as tab-separated text.
        rv->copyTable();
        const QString tsv = QApplication::clipboard()->text();
        QVERIFY(tsv.startsWith("Measure\tValue\tUnit\tNorm\tz\tBand\tId\tNote\n"));
        QVERIFY(tsv.contains("\tcop.ellipse_area_95\t\n"));  // computed: no note
        // 4. Exports in each format.
        for (const char* ext : {"png", "svg", "pdf"}) {
            const QString f = dir.filePath(QString("stab.%1").arg(ext));
            QVERIFY2(rv->exportPlot("stabilogram", f), ext);
            QFile in(f);
            QVERIFY(in.open(QIODevice::ReadOnly));
            const QByteArray head = in.read(400);
            if (QString(ext) == "png") QVERIFY(!QImage(f).isNull() && QImage(f).width() >= 640);
            if (QString(ext) == "svg") QVERIFY(head.contains("<svg"));
            if (QString(ext) == "pdf") QVERIFY(head.startsWith("%PDF"));
        }
        QVERIFY(rv->exportPlot("timeseries", dir.filePath("ts.svg")));
        // 5. Review: reject with a reason, stored and audited; the list shows it.
        QVERIFY(rv->setReview("rejected", "patient talked"));
        QCOMPARE(w.study()->trial(uuids.front())->review_status, QString("rejected"));
        QCOMPARE(w.study()->trial(uuids.front())->review_reason, QString("patient talked"));
        QVERIFY_THROWS_EXCEPTION(std::exception, w.study()->setReview(uuids.front(), "rejected", "", ""));
        QVERIFY(rv->setReview("accepted", ""));
        // 6. Refused: a trial analysed with the prieto1996 preset is not compared with the BDS norms.
        QVERIFY(rv->showTrial(w.study(), prieto));
        QVERIFY2(rv->normStatus()->text().contains("not compared") &&
                     rv->normStatus()->text().contains("ellipse: confidence"),
                 qPrintable(rv->normStatus()->text()));
        for (int r = 0; r < rv->table()->rowCount(); ++r)
            if (rv->table()->item(r, 6)->text() == "cop.ellipse_area_95") QVERIFY(!rv->table()->item(r, 4));
        // 7. Trends over the three visits, with the MDC from the repetitions.
        TrendsView* tv = w.trends();
        tv->conditionChooser()->setCurrentIndex(tv->conditionChooser()->findData("eo-firm"));
        tv->measureChooser()->setCurrentIndex(tv->measureChooser()->findData("cop.mean_velocity"));
        QCOMPARE(tv->trend().points.size(), std::size_t{3});
        QCOMPARE(tv->trend().points[0].day, QString("2026-01-12"));
        QVERIFY(tv->trend().mdc && *tv->trend().mdc > 0);
        QCOMPARE(tv->trend().points[0].trials, 3);
        QCOMPARE(tv->plot()->graph(0)->dataCount(), 3);
        // Hand check of the MDC: pooled within-visit SD of the velocities, × 1.96·√2.
        double ss = 0;
        int dof = 0;
        for (int v = 0; v < 3; ++v) {
            std::vector<double> x;
            for (int r = 0; r < 3; ++r) {
                const auto f = readTrialFile(w.study()->trialPath(uuids[v * 3 + r]).toStdString());
                for (const auto& m : f.measures)
                    if (m.id == "cop.mean_velocity") x.push_back(*m.value);
            }
            const double mean = (x[0] + x[1] + x[2]) / 3;
            for (double y : x) ss += (y - mean) * (y - mean);
            dof += 2;
        }
        QVERIFY(std::abs(*tv->trend().mdc - 1.96 * std::sqrt(2.0) * std::sqrt(ss / dof)) < 1e-12);
        // 8. The report from the GUI, as PDF.
        const int exported = w.exportReport(dir.filePath("gui-report.pdf"), false);
        // The count the GUI reports is the PDF's own (pdfinfo, poppler-utils).
        const auto pdfPages = [](const QString& pdf) {
            QProcess p;
            p.start("pdfinfo", {pdf});
            p.waitForFinished(30000);
            const auto m =
                QRegularExpression(R"(Pages:\s+(\d+))").match(QString::fromUtf8(p.readAllStandardOutput()));
            return m.hasMatch() ? m.captured(1).toInt() : -1;
        };
        QCOMPARE(exported, pdfPages(dir.filePath("gui-report.pdf")));
        QVERIFY(exported >= 2);  // a summary page and the visit's conditions
        QFile pdf(dir.filePath("gui-report.pdf"));
        QVERIFY(pdf.open(QIODevice::ReadOnly) && pdf.read(4) == "%PDF");
        // The session summary on the patient page (latest visit).
        QVERIFY(!w.patientPage()->sessionSummary()->text().isEmpty());
        // Print path: the same renderer on a QPrinter (PDF output here; a real printer in the clinic).
        {
            QPrinter printer(QPrinter::HighResolution);
            printer.setOutputFormat(QPrinter::PdfFormat);
            printer.setOutputFileName(dir.filePath("printed.pdf"));
            printer.setPageSize(QPageSize(QPageSize::A4));
            const ReportOptions o;
            const int pages =
                renderReport(buildReport(*w.study(), w.patients()->selectedPatientId(), {}, o), o, &printer);
            QCOMPARE(pages, exported);  // the same report on the printer: the same pages
        }
        QCOMPARE(pdfPages(dir.filePath("printed.pdf")), exported);
    }
    // A measure that could not be computed: its unit in the Unit column, "not computed" as the value
    // and the reason in the last column (and both tooltips). The reason was in the Unit column, sized
    // to its contents: on a short trial the Norm, z and Band columns were pushed out of view.
    void nullMeasuresLeaveTheNormColumnsInView() {
        QTemporaryDir dir;
        QString uuid;
        {
            Study s(dir.path());
            const qint64 pid = addOlderPatient(s);
            // 12 s: too short for the stabilogram diffusion analysis (20 s), long enough for the rest.
            uuid = store(s, pid, "2026-03-02", 1, 5, Conventions::preset_bds(), "eo-firm", 12);
        }
        MainWindow w(dir.path());
        QVERIFY(shownInReview(w, uuid));
        ReviewView* rv = w.review();
        w.tabs()->setCurrentWidget(rv);
        rv->researchSwitch()->setChecked(true);  // the full research set
        QCoreApplication::processEvents();
        QTableWidget* t = rv->table();
        QCOMPARE(t->columnCount(), 8);
        QCOMPARE(t->horizontalHeaderItem(7)->text(), QString("Note"));
        int nullRow = -1, normedRow = -1;
        for (int r = 0; r < t->rowCount(); ++r) {
            if (t->item(r, 6)->text() == "cop.sda_short_diffusion.ap") nullRow = r;
            if (t->item(r, 6)->text() == "cop.ellipse_area_95") normedRow = r;
        }
        QVERIFY(nullRow >= 0 && normedRow >= 0);
        QCOMPARE(t->item(nullRow, 1)->text(), QString("not computed"));
        QVERIFY(!t->item(nullRow, 1)->data(Qt::UserRole).isValid());  // no number to sort or copy
        QCOMPARE(t->item(nullRow, 2)->text(), QString("cm²/s"));
        const QString why = t->item(nullRow, 7)->text();
        QVERIFY2(why.startsWith("trial too short for diffusion analysis: 12") && why.endsWith("< 20 s"),
                 qPrintable(why));
        QCOMPARE(t->item(nullRow, 1)->toolTip(), why);
        QCOMPARE(t->item(nullRow, 7)->toolTip(), why);
        // The Unit column as narrow as its units, and the norm of a computed measure in view.
        QVERIFY2(t->columnWidth(2) < t->fontMetrics().horizontalAdvance(why) / 3,
                 qPrintable(QString::number(t->columnWidth(2))));
        QVERIFY(t->item(normedRow, 3) && t->item(normedRow, 3)->text().contains(QStringLiteral(" ± ")));
        t->scrollToItem(t->item(normedRow, 0));
        QCoreApplication::processEvents();
        QVERIFY2(t->horizontalHeader()->sectionViewportPosition(3) + 40 < t->viewport()->width(),
                 qPrintable(QString("Norm column at %1 of %2 px")
                                .arg(t->horizontalHeader()->sectionViewportPosition(3))
                                .arg(t->viewport()->width())));
        // Long names: the name column at most half of the table, the whole name in the tooltip.
        QVERIFY(t->columnWidth(0) <= std::max(160, t->viewport()->width() / 2));
        for (int r = 0; r < t->rowCount(); ++r) QCOMPARE(t->item(r, 0)->toolTip(), t->item(r, 0)->text());
        // Copied, the row keeps its reason.
        QVERIFY(rv->tableText().contains("\tcop.sda_short_diffusion.ap\t" + why + "\n"));
    }
    // The time series shade where the flagged samples are: a trial off the plate at 10–11 s is
    // analysed from 11 s, and a NaN at 20 s is masked: 20 s is shaded, 11–22 s is not (the flag of
    // the 11 s left out was shaded from 11 s on for its 1100 samples).
    void flaggedSamplesAreShadedWhereTheyAre() {
        QTemporaryDir dir;
        QString uuid;
        {
            Study s(dir.path());
            const qint64 pid = addOlderPatient(s);
            SimulationParams sp;
            sp.duration_s = 40;
            Recording rec = simulate(sp);
            for (std::size_t i = 1000; i < 1100; ++i) rec.plates[0].fz[i] = 3.0;
            rec.plates[0].mx[2000] = std::nan("");
            const TrialResult r = analyze(rec, AnalysisOptions{});
            QCOMPARE(r.start_time, 11.0);
            TrialInfo info;
            info.patient_id = std::to_string(pid);
            info.condition = "eo-firm";
            uuid = s.storeTrial(rec, info, &r);
        }
        MainWindow w(dir.path());
        QVERIFY(shownInReview(w, uuid));
        ReviewView* rv = w.review();
        QCustomPlot* series = rv->plot("timeseries");
        QVector<QPair<double, double>> shaded;
        for (int i = 0; i < series->itemCount(); ++i)
            if (auto* r = qobject_cast<QCPItemRect*>(series->item(i)))
                shaded << qMakePair(r->topLeft->coords().x(), r->bottomRight->coords().x());
        auto covers = [&](double t) {
            int k = 0;
            for (const auto& [a, b] : shaded) k += a <= t && t < b;
            return k;
        };
        QVERIFY2(covers(20.02) == 2, qPrintable(QString::number(covers(20.02))));  // ap and ml
        for (double t : {11.5, 15.0, 21.0, 30.0, 39.0})
            QVERIFY2(covers(t) == 0, qPrintable(QString::number(t)));
        // The warnings say the same places.
        const QString flags = rv->findChild<QLabel*>("qualityFlags")->text();
        for (const char* where : {"below 34.32 N (off the plate or stepping; COP masked) (at 10.0–11.0 s)",
                                  "(masked) (at 20.0 s)", "stretch 11–40 s (left out: 0.0–11.0 s)"})
            QVERIFY2(flags.contains(QString::fromUtf8(where)), qPrintable(flags));
    }
    // A trunk IMU recorded alone (a phone export): the review opens on the trunk's sway angle with
    // both traces over the trial, and the clinical table lists the trunk's measures (with the
    // angle in degrees) instead of plate measures that cannot be computed. The angle plot was empty
    // and the table all "not computed".
    void imuRecordedAloneOpensOnTheTrunk() {
        QTemporaryDir dir;
        QString uuid;
        double rmsAp = 0;
        {
            Study s(dir.path());
            const qint64 pid = addOlderPatient(s);
            SimulationParams sp;
            sp.duration_s = 30;
            Recording rec = simulate(sp);
            rec.plates.clear();
            rec.geometry.clear();
            rec.time.clear();
            rec.fs = 0;
            AnalysisOptions o;
            o.height_m = 1.62;
            const TrialResult r = analyze(rec, o);
            rmsAp = *r.measures.value("imu.sway_angle_rms.ap");
            TrialInfo info;
            info.patient_id = std::to_string(pid);
            info.condition = "eo-firm";
            uuid = s.storeTrial(rec, info, &r);
            QCOMPARE(s.trial(uuid)->duration_s, 30.0);
        }
        MainWindow w(dir.path());
        QVERIFY(shownInReview(w, uuid));
        ReviewView* rv = w.review();
        auto* tabs = rv->findChild<QTabWidget*>("reviewPlots");
        QCOMPARE(tabs->currentWidget(), static_cast<QWidget*>(rv->plot("imu")));
        QCustomPlot* imu = rv->plot("imu");
        QCOMPARE(imu->graphCount(), 2);
        QVERIFY(imu->graph(0)->dataCount() > 2900);
        auto* table = rv->findChild<QTableWidget*>("clinicalTable");
        QVERIFY(table->rowCount() >= 4);
        QCOMPARE(table->item(0, 0)->data(Qt::UserRole).toString(), QString("imu.sway_angle_rms.ap"));
        const QString shown = QLocale().toString(rmsAp * 180 / 3.14159265358979323846, 'f', 3);
        // A plate trial next opens on its stabilogram again.
        QString plate;
        {
            Study s(dir.path());
            plate = store(s, s.listPatients().front().id, "2026-03-02", 1, 4, Conventions{});
        }
        QVERIFY(rv->showTrial(w.study(), plate));
        QCOMPARE(tabs->currentIndex(), 0);
        QVERIFY(rv->showTrial(w.study(), uuid));
        QVERIFY2(table->item(0, 1)->text().startsWith(shown.left(4)),
                 qPrintable(table->item(0, 1)->text() + " vs " + shown));
    }
    void settingsRoundTrip() {
        AppSettings s;
        s.plate.length_ap = 0.6;
        s.plate.surface_from_origin_down = -0.041;
        s.preset = "prieto1996";
        s.ellipse = "chi2";
        s.anthropometry = "winter";
        s.forceOffset = "none";
        s.cm = false;
        s.clinic = "Clinica\nRiga 2";
        s.language = "it";
        s.save();
        SettingsDialog d(AppSettings::load());
        const AppSettings back = d.settings();
        QCOMPARE(back.plate.length_ap, 0.6);
        QCOMPARE(back.plate.surface_from_origin_down, -0.041);
        QCOMPARE(back.preset, QString("prieto1996"));
        QCOMPARE(back.ellipse, QString("chi2"));
        QVERIFY(!back.cm);
        QCOMPARE(back.language, QString("it"));
        const Conventions c = back.conventions();
        QCOMPARE(c.ellipse, EllipseKind::Chi2);
        QCOMPARE(c.preset, std::string("prieto1996"));
        QCOMPARE(c.anthropometry, Anthropometry::Winter);
        QCOMPARE(c.force_offset, ForceOffset::None);
        QCOMPARE(AppSettings{}.conventions().force_offset, ForceOffset::Mean);  // the default
        AppSettings{}.save();  // leave the defaults for the other tests
    }
};

QTEST_MAIN(TestReview)
#include "tst_review.moc"
