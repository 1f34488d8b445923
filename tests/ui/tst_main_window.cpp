#include <qcustomplot.h>

#include <QElapsedTimer>
#include <QProgressDialog>
#include <QTemporaryDir>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTimer>
#include <QtTest>

#include <QAbstractButton>
#include <QHeaderView>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPainter>
#include <QPushButton>
#include <QStatusBar>
#include <QTableView>

#include "fixtures.h"
#include "swaylab/core/simulation.h"
#include "swaylab/storage/study.h"
#include "swaylab/storage/trial_file.h"
#include "swaylab/ui/acquisition_session.h"
#include "swaylab/ui/device_chooser.h"
#include "swaylab/ui/first_run_dialog.h"
#include "swaylab/ui/live_view.h"
#include "swaylab/ui/main_window.h"
#include "swaylab/ui/patients_panel.h"
#include "swaylab/ui/settings_dialog.h"

using namespace swaylab;

namespace {
// The analysis settings with Prieto's preset and confidence ellipse, saved (the re-analysis reads
// them); returned to be changed further.
AppSettings confidenceSettings(AppSettings st) {
    st.preset = "prieto1996";
    st.ellipse = "confidence";
    st.save();
    return st;
}
}  // namespace

class TestMainWindow : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("SwayLabTest");
        QCoreApplication::setApplicationName("tst_ui_main_window");
    }
    void livePlotReceivesSimulatedData() {
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        SimulationParams p;
        p.fp_rate_hz = 1000;
        p.imu_rate_hz = 200;
        w.startSimulator(p);
        // The device → worker thread → ring buffer → GUI timer path fills the plots.
        QTRY_VERIFY_WITH_TIMEOUT(w.liveView()->trailPoints() > 50, 5000);
        QTRY_VERIFY(w.liveView()->timeSeries()->graph(0)->dataCount() > 50);
        QVERIFY(w.liveView()->replots() > 3);
        QCOMPARE(w.session()->droppedSamples(), std::uint64_t{0});
        // Decimated for display: at most 100 Hz on screen, full rate in the recording.
        const auto n = w.liveView()->timeSeries()->graph(0)->dataCount();
        QVERIFY(w.session()->recording().samples() >= static_cast<std::size_t>(n) * 9);
        // COP in plausible millimetres around the plate centre.
        bool found = false;
        const auto range = w.liveView()->timeSeries()->graph(0)->getValueRange(found);
        QVERIFY(found);
        QVERIFY(range.lower > -100 && range.upper < 100);
        w.stopAcquisition();
        QVERIFY(!w.session()->running());
    }
    void spaceBarStartsAndStops() {
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        // Every device kind is offered; the simulator is the default.
        QCOMPARE(w.deviceChooser()->count(), 4);
        QCOMPARE(w.deviceChooser()->currentData().toString(), QString("sim"));
        QTest::keyClick(&w, Qt::Key_Space);
        QTRY_VERIFY(w.session()->running());
        QTest::keyClick(&w, Qt::Key_Space);
        QTRY_VERIFY(!w.session()->running());
    }
    void patientListShowsTheStudy() {
        QTemporaryDir dir;
        {
            Study s(dir.path());
            Patient p;
            p.name = "Anna Verdi";
            p.height_cm = 160;
            p.mass_kg = 55;
            s.addPatient(p);
        }
        MainWindow w(dir.path());
        QCOMPARE(w.patients()->visibleRows(), 1);
        QCOMPARE(w.patients()->table()->model()->index(0, PatientsPanel::Name).data().toString(),
                 QString("Anna Verdi"));
    }
    // Re-analysis cancelled from its progress dialog, as a user does: it stops with the trials in
    // hand, says how many it re-analysed, exactly those have the new conventions, and every
    // registry summary is still its file's.
    void reanalysisCancelledFromItsDialog() {
        QTemporaryDir dir;
        const int total = 30;
        {
            Study s(dir.path());
            const qint64 id = s.addPatient(test::patient("Cancel Dialog", 170, 70, "CD-1"));
            SimulationParams sp;
            sp.duration_s = 120;
            sp.fp_rate_hz = 500;  // long enough to re-analyse that the dialog shows midway
            sp.imu = false;
            test::storeSimulatedTrials(s, id, total, sp, 40);
        }
        const AppSettings saved = AppSettings::load();
        AppSettings st = confidenceSettings(saved);
        MainWindow w(dir.path());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        // The dialog shows after 300 ms; its Cancel button is clicked as soon as it is visible.
        bool clicked = false;
        QTimer poll;
        connect(&poll, &QTimer::timeout, &w, [&] {
            auto* dlg = w.findChild<QProgressDialog*>("reanalyzeProgress");
            if (!dlg || !dlg->isVisible() || clicked) return;
            if (auto* b = dlg->findChild<QPushButton*>()) {
                QTest::mouseClick(b, Qt::LeftButton);
                clicked = true;
            }
        });
        poll.start(20);
        QStringList problems;
        QElapsedTimer clock;
        clock.start();
        const int n = w.reanalyzeStudy(&problems);
        qInfo("re-analysis: %d of %d trials in %lld ms, then cancelled", n, total,
              static_cast<long long>(clock.elapsed()));
        poll.stop();
        st = saved;
        saved.save();
        QVERIFY(clicked);
        QVERIFY2(n >= 1 && n < total, qPrintable(QString::number(n)));
        QCOMPARE(w.statusBar()->currentMessage(),
                 QString("Re-analysis cancelled: %1 trial(s) re-analysed.").arg(n));
        int rewritten = 0;
        for (const auto& t : w.study()->listTrials()) {
            const auto c =
                readTrialFile(w.study()->trialPath(t.uuid).toStdString(), false, TrialSource::OwnStudy);
            for (const auto& [k, v] : c.conventions) rewritten += k == "ellipse" && v == "confidence";
            for (const auto& m : c.measures)
                if (m.id == "cop.ellipse_area_95")
                    QVERIFY2(t.summary_json.contains(QString::number(*m.value, 'g', 6).left(6)),
                             qPrintable(t.summary_json));
        }
        QCOMPARE(rewritten, n);
    }
    // File → Re-analyse study: every trial again with the analysis settings, in a worker thread;
    // a damaged trial file is named and the others are still re-analysed.
    void reanalyseStudyFromTheMenu() {
        QTemporaryDir dir;
        std::vector<QString> uuids;
        {
            Study s(dir.path());
            const qint64 id = s.addPatient(test::patient("Re Analysis", 170, 70, "RA-1"));
            SimulationParams sp;
            sp.duration_s = 12;
            uuids = test::storeSimulatedTrials(s, id, 3, sp, 20);
        }
        const AppSettings saved = AppSettings::load();
        AppSettings st = confidenceSettings(saved);
        MainWindow w(dir.path());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.findChild<QAction*>("reanalyzeAction"));
        QStringList problems;
        QCOMPARE(w.reanalyzeStudy(&problems), 3);
        QVERIFY2(problems.isEmpty(), qPrintable(problems.join("; ")));
        auto ellipseOf = [&](const QString& uuid) {
            for (const auto& [k, v] :
                 readTrialFile(w.study()->trialPath(uuid).toStdString(), false, TrialSource::OwnStudy)
                     .conventions)
                if (k == "ellipse") return QString::fromStdString(v);
            return QString();
        };
        for (const auto& u : uuids) QCOMPARE(ellipseOf(u), QString("confidence"));
        QVERIFY2(QRegularExpression(R"(^Re-analysed 3 trial\(s\) in \d+\.\d s \(preset \w+\)\.$)")
                     .match(w.statusBar()->currentMessage())
                     .hasMatch(),
                 qPrintable(w.statusBar()->currentMessage()));
        if (const QString shots = qEnvironmentVariable("SWAYLAB_SCREENSHOT_DIR"); !shots.isEmpty()) {
            // For the documentation: the File menu with the action, and the window after the run.
            QMenu* file = w.menuBar()->findChildren<QMenu*>().value(0);
            QVERIFY(file);
            file->popup(w.mapToGlobal(QPoint(10, 30)));
            QTest::qWait(200);
            QPixmap shot = w.grab();
            QPainter painter(&shot);
            painter.drawPixmap(w.mapFromGlobal(file->pos()), file->grab());
            painter.end();
            shot.save(shots + "/reanalyse-menu.png");
            file->hide();
        }
        // A damaged file: named in the problems, the other two re-analysed.
        {
            QFile f(w.study()->trialPath(uuids[1]));
            QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
            f.write("not an HDF5 file");
        }
        st.preset = "bds";
        st.ellipse = "prediction";
        st.save();
        QCOMPARE(w.reanalyzeStudy(&problems), 2);
        QCOMPARE(problems.size(), 1);
        QVERIFY2(problems[0].contains(uuids[1]), qPrintable(problems[0]));
        QCOMPARE(ellipseOf(uuids[0]), QString("prediction"));
        QTRY_VERIFY(w.findChild<QMessageBox*>("reanalyzeProblems"));
        saved.save();
    }
    void firstRunDialogGivesAFolder() {
        FirstRunDialog d;
        QVERIFY(!d.folderField()->text().isEmpty());
        QTemporaryDir dir;
        d.folderField()->setText(dir.filePath("new study"));
        QTimer::singleShot(0, &d, [&d] { d.findChild<QPushButton*>("openStudy")->click(); });
        QCOMPARE(d.exec(), int(QDialog::Accepted));
        QCOMPARE(d.studyDir(), dir.filePath("new study"));
        // The folder becomes a study when the main window opens it, and is remembered.
        MainWindow w(d.studyDir());
        QVERIFY(w.study());
        QVERIFY(QFileInfo::exists(dir.filePath("new study/study.sqlite")));
        QCOMPARE(QSettings().value("lastStudy").toString(),
                 QFileInfo(dir.filePath("new study")).absoluteFilePath());
    }
    // Help ▸ User guide (F1): the guide of docs/, with its pictures, in the program.
    void userGuideOpensOnF1() {
        QTemporaryDir dir;
        MainWindow w(dir.path());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QAction* guide = w.findChild<QAction*>("userGuideAction");
        QVERIFY(guide);
        QCOMPARE(guide->shortcut(), QKeySequence(QKeySequence::HelpContents));
        guide->trigger();
        auto* text = w.findChild<QTextBrowser*>("userGuideText");
        QVERIFY(text && text->isVisible());
        QVERIFY(text->toPlainText().contains("SwayLab user guide"));
        QVERIFY(text->toPlainText().contains("Keep and continue"));
        int pictures = 0;
        for (QTextBlock b = text->document()->begin(); b.isValid(); b = b.next())
            for (auto it = b.begin(); !it.atEnd(); ++it)
                if (it.fragment().charFormat().isImageFormat()) {
                    const QString name = it.fragment().charFormat().toImageFormat().name();
                    const QVariant img = text->document()->resource(QTextDocument::ImageResource, QUrl(name));
                    QVERIFY2(img.isValid() && !img.value<QImage>().isNull(), qPrintable(name));
                    ++pictures;
                }
        QVERIFY2(pictures >= 5, qPrintable(QString::number(pictures)));
    }
    void layoutIsSavedAndControlsHaveNames() {
        {
            MainWindow w;
            w.show();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            // Accessible names (screen readers) on every input control; buttons carry their text.
            for (QWidget* c : w.findChildren<QWidget*>()) {
                if (!c->isVisibleTo(&w)) continue;
                if (qobject_cast<QLineEdit*>(c) || qobject_cast<QComboBox*>(c) ||
                    qobject_cast<QAbstractItemView*>(c) || qobject_cast<QCustomPlot*>(c)) {
                    if (qobject_cast<QComboBox*>(c->parentWidget()) || qobject_cast<QHeaderView*>(c))
                        continue;
                    QVERIFY2(!c->accessibleName().isEmpty(),
                             qPrintable(c->metaObject()->className() + QString(" ") + c->objectName()));
                }
                if (auto* b = qobject_cast<QAbstractButton*>(c))
                    QVERIFY2(
                        !b->text().isEmpty() || !b->accessibleName().isEmpty() || !b->toolTip().isEmpty(),
                        qPrintable(b->objectName()));
            }
            w.resize(1180, 740);  // fits a 1280 × 800 screen
            w.close();
        }
        QVERIFY(!QSettings().value("mainWindow/geometry").toByteArray().isEmpty());
        MainWindow again;
        QVERIFY2(std::abs(again.width() - 1180) <= 2 && std::abs(again.height() - 740) <= 40,
                 qPrintable(QString("%1x%2").arg(again.width()).arg(again.height())));
    }
};

QTEST_MAIN(TestMainWindow)
#include "tst_main_window.moc"
