// Patients in the real widgets: create through the dialog with QTest keys, validation messages,
// edit, undo, incremental search, sorting, soft delete with confirmation, and the patient page.
#include <QCalendarWidget>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QUndoStack>
#include <QtTest>
#include <functional>

#include "swaylab/core/simulation.h"
#include "swaylab/storage/study.h"
#include "swaylab/ui/import_dialog.h"
#include "swaylab/ui/main_window.h"
#include "swaylab/ui/patient_page.h"
#include "swaylab/ui/patients_panel.h"

#include "fixtures.h"

using namespace swaylab;

namespace {
// Runs `f` on the next modal widget (dialog or message box) once it is shown.
void onNextModal(std::function<void(QWidget*)> f) {
    QTimer::singleShot(0, [f] {
        QWidget* w = nullptr;
        for (int i = 0; i < 200 && !(w = QApplication::activeModalWidget()); ++i) QTest::qWait(10);
        QVERIFY(w);
        f(w);
    });
}
void typeInto(QWidget* dialog, const char* field, const QString& text) {
    auto* e = dialog->findChild<QLineEdit*>(field);
    QVERIFY(e);
    e->selectAll();
    QTest::keyClick(e, Qt::Key_Delete);
    QTest::keyClicks(e, text);
}
QPushButton* button(QWidget* d, QDialogButtonBox::StandardButton b) {
    return d->findChild<QDialogButtonBox*>()->button(b);
}
}  // namespace

class TestPatients : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("SwayLabTest");
        QCoreApplication::setApplicationName("tst_ui_patients");
    }
    void validationMessages() {
        const QDate today(2026, 12, 13);
        Patient p;
        QStringList e = patientProblems(p, "", today);
        QVERIFY(e.join("\n").contains("Name is required"));
        QVERIFY(e.join("\n").contains("MRN"));
        QVERIFY(e.join("\n").contains("Birth date is required"));
        QVERIFY(e.join("\n").contains("Height must be between 50 and 250 cm"));
        QVERIFY(e.join("\n").contains("Mass must be between 10 and 300 kg"));
        p.name = "A";
        p.mrn = "1";
        p.height_cm = 170;
        p.mass_kg = 70;
        QVERIFY(patientProblems(p, "1970-02-30", today).join("").contains("is not a date"));
        QVERIFY(patientProblems(p, "2027-01-01", today).join("").contains("in the future"));
        QVERIFY(patientProblems(p, "1890-01-01", today).join("").contains("over 120"));
        QVERIFY(patientProblems(p, "1970-02-28", today).isEmpty());
        p.height_cm = 251;
        QCOMPARE(patientProblems(p, "1970-02-28", today).size(), 1);
    }
    // A birth date as a clinician types it: ISO, the locale's own order, day first with dots.
    void birthDatesAsTyped() {
        const QLocale it(QLocale::Italian, QLocale::Italy), us(QLocale::English, QLocale::UnitedStates);
        QCOMPARE(parseBirthDate("12/03/1956", it), QDate(1956, 3, 12));
        QCOMPARE(parseBirthDate("12/03/1956", us), QDate(1956, 12, 3));
        QCOMPARE(parseBirthDate("3/12/1956", us), QDate(1956, 3, 12));
        QCOMPARE(parseBirthDate("12.03.1956", us), QDate(1956, 3, 12));
        QCOMPARE(parseBirthDate(" 1956-03-12 ", it), QDate(1956, 3, 12));
        QVERIFY(!parseBirthDate("2024-02-30", it).isValid());
        QVERIFY(!parseBirthDate("31/02/1956", it).isValid());
        QVERIFY(!parseBirthDate("12/03/56", it).isValid());  // a birth year is never guessed
        QVERIFY(!parseBirthDate("yesterday", us).isValid());
    }
    // The dialog starts in Name, says how it read the date, stores ISO, and has a calendar.
    void dialogStartsInNameWithACalendar() {
        QLocale::setDefault(QLocale(QLocale::Italian, QLocale::Italy));
        PatientDialog d(Patient{});
        d.show();
        QVERIFY(QTest::qWaitForWindowExposed(&d));
        QTRY_COMPARE(QApplication::focusWidget(), static_cast<QWidget*>(d.field("name")));
        QTest::keyClicks(d.field("birthDate"), "12/03/1956");
        QCOMPARE(d.birthDateInWords()->text(), QString("12 marzo 1956"));
        QCOMPARE(d.patient().birth_date, QString("1956-03-12"));
        QTimer::singleShot(0, [] {
            auto* cal = qobject_cast<QDialog*>(QApplication::activeModalWidget());
            QVERIFY(cal && cal->objectName() == "birthCalendar");
            cal->findChild<QCalendarWidget*>("calendar")->setSelectedDate(QDate(1950, 5, 5));
            cal->accept();
        });
        d.openCalendar();
        QCOMPARE(d.patient().birth_date, QString("1950-05-05"));
        QLocale::setDefault(QLocale::c());
    }
    // A patient added by another process (here a second connection to the same registry, as the
    // CLI or another workstation has) appears without a restart.
    void listFollowsOtherWorkstations() {
        QTemporaryDir dir;
        MainWindow w(dir.path());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QCOMPARE(w.patients()->visibleRows(), 0);
        {
            Study other(dir.path());
            Patient p = test::patient("Luca Verdi", 180, 80, "LV-7");
            p.birth_date = "1948-07-01";
            other.addPatient(p);
        }
        QTRY_COMPARE_WITH_TIMEOUT(w.patients()->visibleRows(), 1, 6000);
    }
    void createEditSearchUndoDelete() {
        QTemporaryDir dir;
        MainWindow w(dir.path());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        PatientsPanel* panel = w.patients();
        // 1. Create through the dialog: a wrong height first, the message, then the fix.
        bool sawMessage = false;
        onNextModal([&](QWidget* d) {
            typeInto(d, "name", "Maria Rossi");
            typeInto(d, "mrn", "MRN-0042");
            typeInto(d, "birthDate", "1958-03-14");
            typeInto(d, "height", "1.62");  // metres by mistake
            typeInto(d, "mass", "61.5");
            QTest::mouseClick(button(d, QDialogButtonBox::Ok), Qt::LeftButton);
            QVERIFY(d->isVisible());  // refused, nothing lost
            const QString msg = d->findChild<QLabel*>("errors")->text();
            sawMessage = msg.contains("Height must be between 50 and 250 cm");
            QCOMPARE(d->findChild<QLineEdit*>("name")->text(), QString("Maria Rossi"));
            typeInto(d, "height", "162");
            QTest::mouseClick(button(d, QDialogButtonBox::Ok), Qt::LeftButton);
        });
        panel->newPatientDialog();
        QVERIFY(sawMessage);
        QCOMPARE(panel->visibleRows(), 1);
        const qint64 id = panel->selectedPatientId();
        QVERIFY(id > 0);
        auto stored = w.study()->patient(id);
        QVERIFY(stored);
        QCOMPARE(stored->height_cm, 162.0);
        QCOMPARE(stored->birth_date, QString("1958-03-14"));
        // More patients for search and sorting.
        for (auto [name, mrn] :
             {std::pair{"Giovanni Bianchi", "MRN-0007"}, std::pair{"Anna Verdi", "X-19"}}) {
            Patient p;
            p.name = name;
            p.mrn = mrn;
            p.birth_date = "1980-01-01";
            p.height_cm = 170;
            p.mass_kg = 70;
            panel->createPatient(p);
        }
        QCOMPARE(panel->visibleRows(), 3);
        // Sorted by name: Anna, Giovanni, Maria; click the header to reverse.
        QCOMPARE(panel->table()->model()->index(0, 0).data().toString(), QString("Anna Verdi"));
        panel->table()->sortByColumn(PatientsPanel::Name, Qt::DescendingOrder);
        QCOMPARE(panel->table()->model()->index(0, 0).data().toString(), QString("Maria Rossi"));
        // 2. Incremental search by name and by MRN, typed key by key.
        QTest::keyClicks(panel->searchField(), "ross");
        QCOMPARE(panel->visibleRows(), 1);
        panel->searchField()->clear();
        QTest::keyClicks(panel->searchField(), "mrn-00");
        QCOMPARE(panel->visibleRows(), 2);
        QTest::keyClicks(panel->searchField(), "07");
        QCOMPARE(panel->visibleRows(), 1);
        QCOMPARE(panel->table()->model()->index(0, 0).data().toString(), QString("Giovanni Bianchi"));
        panel->searchField()->clear();
        QCOMPARE(panel->visibleRows(), 3);
        // 3. Edit through the dialog, then undo and redo.
        panel->selectPatient(id);
        onNextModal([&](QWidget* d) {
            QCOMPARE(d->findChild<QLineEdit*>("mass")->text(), QString("61.5"));
            typeInto(d, "mass", "63");
            QTest::mouseClick(button(d, QDialogButtonBox::Ok), Qt::LeftButton);
        });
        panel->editSelectedDialog();
        QCOMPARE(w.study()->patient(id)->mass_kg, 63.0);
        QVERIFY(panel->undoStack()->canUndo());
        panel->undoStack()->undo();
        QCOMPARE(w.study()->patient(id)->mass_kg, 61.5);
        panel->undoStack()->redo();
        QCOMPARE(w.study()->patient(id)->mass_kg, 63.0);
        // 4. Cancel with changes asks first; "Cancel" on the question keeps the dialog open.
        panel->selectPatient(id);
        onNextModal([&](QWidget* d) {
            typeInto(d, "name", "Maria R.");
            onNextModal([](QWidget* q) {
                QVERIFY(q->objectName() == "discardBox");
                static_cast<QMessageBox*>(q)->button(QMessageBox::Discard)->click();
            });
            QTest::mouseClick(button(d, QDialogButtonBox::Cancel), Qt::LeftButton);
        });
        panel->editSelectedDialog();
        QCOMPARE(w.study()->patient(id)->name, QString("Maria Rossi"));  // discarded, stored record intact
        // 5. The patient page shows the demographics.
        panel->selectPatient(id);
        QVERIFY(w.patientPage()->demographics()->text().contains("Maria Rossi"));
        QVERIFY(w.patientPage()->demographics()->text().contains("MRN-0042"));
        QVERIFY(w.patientPage()->demographics()->text().contains("162 cm"));
        // 6. Soft delete: "Cancel" keeps, "Yes" hides, undo restores.
        onNextModal([](QWidget* q) { static_cast<QMessageBox*>(q)->button(QMessageBox::Cancel)->click(); });
        QVERIFY(!panel->deleteSelectedConfirmed());
        QCOMPARE(panel->visibleRows(), 3);
        panel->selectPatient(id);
        onNextModal([](QWidget* q) {
            QVERIFY(static_cast<QMessageBox*>(q)->text().contains("Maria Rossi"));
            static_cast<QMessageBox*>(q)->button(QMessageBox::Yes)->click();
        });
        QVERIFY(panel->deleteSelectedConfirmed());
        QCOMPARE(panel->visibleRows(), 2);
        QCOMPARE(w.study()->deletedPatients().size(), std::size_t{1});
        panel->undoStack()->undo();
        QCOMPARE(panel->visibleRows(), 3);
        QVERIFY(w.study()->deletedPatients().empty());
    }
    void patientPageHistoryAndDropImport() {
        QTemporaryDir dir;
        MainWindow w(dir.path());
        Patient p;
        p.name = "Luca Neri";
        p.mrn = "N-1";
        p.birth_date = "1950-05-05";
        p.height_cm = 175;
        p.mass_kg = 80;
        const qint64 id = w.patients()->createPatient(p);
        // Two recordings written with the project's own simulator and text writer path (CSV).
        QStringList files;
        for (int i = 0; i < 2; ++i) {
            SimulationParams sp;
            sp.duration_s = 20;
            sp.imu = false;
            sp.seed = 11 + i;
            const Recording r = simulate(sp);
            const QString f = dir.filePath(QString("rec%1.csv").arg(i));
            QFile out(f);
            QVERIFY(out.open(QIODevice::WriteOnly));
            out.write("time,fx,fy,fz,mx,my,mz\n");
            for (std::size_t k = 0; k < r.samples(); ++k) {
                const auto& pl = r.plates[0];
                out.write(QString("%1,%2,%3,%4,%5,%6,%7\n")
                              .arg(r.time[k], 0, 'f', 4)
                              .arg(pl.fx[k], 0, 'f', 5)
                              .arg(pl.fy[k], 0, 'f', 5)
                              .arg(pl.fz[k], 0, 'f', 5)
                              .arg(pl.mx[k], 0, 'f', 6)
                              .arg(pl.my[k], 0, 'f', 6)
                              .arg(pl.mz[k], 0, 'f', 6)
                              .toUtf8());
            }
        }
        files << dir.filePath("rec0.csv") << dir.filePath("rec1.csv") << dir.filePath("missing.csv");
        QStringList problems;
        QCOMPARE(w.importFiles(id, files, {}, &problems), 2);
        QCOMPARE(problems.size(), 1);
        QVERIFY2(problems[0].contains("missing.csv"), qPrintable(problems.join("\n")));
        w.patients()->selectPatient(id);
        QCOMPARE(w.patientPage()->trialCount(), 2);
        QCOMPARE(w.patientPage()->history()->topLevelItemCount(), 1);  // one visit today
        // A real drop event on the patient's row imports too.
        auto* view = w.patients()->table()->viewport();
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const QPoint at =
            w.patients()->table()->visualRect(w.patients()->table()->model()->index(0, 0)).center();
        QMimeData mime;
        mime.setUrls({QUrl::fromLocalFile(dir.filePath("rec0.csv"))});
        QDragEnterEvent enter(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(view, &enter);
        QVERIFY(enter.isAccepted());
        // The import dialog names the file and asks its condition: the examiner picks one.
        bool asked = false;
        QTimer::singleShot(100, [&asked] {
            for (QWidget* top : QApplication::topLevelWidgets())
                if (auto* d = qobject_cast<ImportDialog*>(top)) {
                    asked = d->table()->item(0, 0)->text() == "rec0.csv";
                    auto* box = qobject_cast<QComboBox*>(d->table()->cellWidget(0, 1));
                    box->setCurrentIndex(box->findData("ec-foam"));
                    d->accept();
                }
        });
        QDropEvent drop(QPointF(at), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(view, &drop);
        QTRY_COMPARE(w.patientPage()->trialCount(), 3);
        QVERIFY(asked);
        int ecFoam = 0;
        for (const TrialRow& t : w.study()->listTrials(id)) ecFoam += t.condition == "ec-foam";
        QCOMPARE(ecFoam, 1);
        // The row shows the file's name and the condition in words.
        bool shown = false;
        QTreeWidgetItem* visit = w.patientPage()->history()->topLevelItem(0);
        for (int i = 0; i < visit->childCount(); ++i)
            shown |= visit->child(i)->text(0).endsWith("rec0.csv") &&
                     visit->child(i)->text(2) == "Eyes closed, foam surface";
        QVERIFY(shown);
    }
};

QTEST_MAIN(TestPatients)
#include "tst_patients.moc"
