#include "swaylab/ui/patients_panel.h"

#include <QCalendarWidget>
#include <QComboBox>
#include <QDate>
#include <QDialogButtonBox>
#include <QDragEnterEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QTableView>
#include <QTimer>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include "swaylab/ui/measure_text.h"

namespace swaylab {

namespace {
constexpr int kSortRole = Qt::UserRole + 1;
// An example of the locale's short date form with a four-digit year ("23/04/1961", "4/23/1961").
QString birthExample() {
    QString f = QLocale().dateFormat(QLocale::ShortFormat);
    if (!f.contains(QLatin1String("yyyy"))) f.replace(QLatin1String("yy"), QLatin1String("yyyy"));
    return QLocale().toString(QDate(1961, 4, 23), f);
}
}  // namespace

QDate parseBirthDate(const QString& raw, const QLocale& locale) {
    const QString text = raw.trimmed();
    if (text.isEmpty()) return {};
    if (const QDate iso = QDate::fromString(text, QStringLiteral("yyyy-MM-dd")); iso.isValid()) return iso;
    // The locale's short form, with the year in four digits (a birth year is never guessed).
    QString f = locale.dateFormat(QLocale::ShortFormat);
    if (!f.contains(QLatin1String("yyyy"))) f.replace(QLatin1String("yy"), QLatin1String("yyyy"));
    for (const QString& form : {f, QString(f)
                                       .replace(QLatin1String("dd"), QLatin1String("d"))
                                       .replace(QLatin1String("MM"), QLatin1String("M"))})
        if (const QDate d = locale.toDate(text, form); d.isValid()) return d;
    for (const char* form : {"d/M/yyyy", "d.M.yyyy", "d-M-yyyy"})
        if (const QDate d = QDate::fromString(text, QString::fromLatin1(form)); d.isValid()) return d;
    return {};
}

QStringList patientProblems(const Patient& p, const QString& birthText, const QDate& today) {
    QStringList e;
    if (p.name.trimmed().isEmpty()) e << QObject::tr("Name is required.");
    if (p.mrn.trimmed().isEmpty()) e << QObject::tr("Medical record number (MRN) is required.");
    const QDate b = parseBirthDate(birthText);
    if (birthText.trimmed().isEmpty())
        e << QObject::tr("Birth date is required (e.g. %1).").arg(birthExample());
    else if (!b.isValid())
        e << QObject::tr("Birth date \"%1\" is not a date; write it as %2 or 1961-04-23.")
                 .arg(birthText, birthExample());
    else if (b > today)
        e << QObject::tr("Birth date %1 is in the future.").arg(b.toString(Qt::ISODate));
    else if (b < today.addYears(-120))
        e << QObject::tr("Birth date %1 gives an age over 120 years.").arg(b.toString(Qt::ISODate));
    if (!(p.height_cm >= 50 && p.height_cm <= 250))
        e << QObject::tr("Height must be between 50 and 250 cm (got %1).").arg(p.height_cm);
    if (!(p.mass_kg >= 10 && p.mass_kg <= 300))
        e << QObject::tr("Mass must be between 10 and 300 kg (got %1).").arg(p.mass_kg);
    return e;
}

// ---------------------------------------------------------------- dialog

PatientDialog::PatientDialog(const Patient& initial, QWidget* parent) : QDialog(parent), initial_(initial) {
    setObjectName("patientDialog");
    setWindowTitle(initial.id ? tr("Edit patient") : tr("New patient"));
    auto mk = [this](const char* name, const QString& text, const QString& accessible) {
        auto* e = new QLineEdit(text, this);
        e->setObjectName(QString::fromLatin1(name));
        e->setAccessibleName(accessible);
        return e;
    };
    mrn_ = mk("mrn", initial.mrn, tr("Medical record number"));
    name_ = mk("name", initial.name, tr("Name"));
    birth_ = mk("birthDate", initial.birth_date, tr("Birth date"));
    birth_->setPlaceholderText(tr("e.g. %1 or 1961-04-23").arg(birthExample()));
    birthWords_ = new QLabel(this);
    birthWords_->setObjectName("birthDateInWords");
    auto* calendar = new QToolButton(this);
    calendar->setObjectName("calendarButton");
    calendar->setText(tr("Calendar…"));
    calendar->setToolTip(tr("Choose the birth date on a calendar"));
    connect(calendar, &QToolButton::clicked, this, &PatientDialog::openCalendar);
    auto* birthRow = new QHBoxLayout;
    birthRow->addWidget(birth_, 1);
    birthRow->addWidget(calendar);
    auto showBirth = [this] {
        const QDate d = parseBirthDate(birth_->text());
        birthWords_->setText(d.isValid() ? dateInWords(d) : QString());
    };
    connect(birth_, &QLineEdit::textChanged, this, showBirth);
    showBirth();
    height_ = mk("height", initial.height_cm > 0 ? QString::number(initial.height_cm) : QString(),
                 tr("Height in cm"));
    mass_ = mk("mass", initial.mass_kg > 0 ? QString::number(initial.mass_kg) : QString(), tr("Mass in kg"));
    sex_ = new QComboBox(this);
    sex_->setObjectName("sex");
    sex_->setAccessibleName(tr("Sex"));
    sex_->addItem(tr("Female"), "F");
    sex_->addItem(tr("Male"), "M");
    sex_->addItem(tr("Other / not stated"), "X");
    sex_->setCurrentIndex(
        std::max(0, sex_->findData(initial.sex.isEmpty() ? QStringLiteral("X") : initial.sex)));
    side_ = new QComboBox(this);
    side_->setObjectName("dominantSide");
    side_->setAccessibleName(tr("Dominant side"));
    side_->addItem(tr("Not recorded"), "");
    side_->addItem(tr("Right"), "right");
    side_->addItem(tr("Left"), "left");
    side_->setCurrentIndex(std::max(0, side_->findData(initial.dominant_side)));
    notes_ = new QPlainTextEdit(initial.notes, this);
    notes_->setObjectName("notes");
    notes_->setAccessibleName(tr("Notes"));
    notes_->setMaximumHeight(80);
    errors_ = new QLabel(this);
    errors_->setObjectName("errors");
    errors_->setStyleSheet("color: #a00000;");
    errors_->setWordWrap(true);
    auto* form = new QFormLayout;
    form->addRow(tr("&Name:"), name_);
    form->addRow(tr("&MRN:"), mrn_);
    // A row of a layout gets a label without a buddy, which shows its '&': the label is the field's.
    auto* birthLabel = new QLabel(tr("&Birth date:"), this);
    birthLabel->setBuddy(birth_);
    form->addRow(birthLabel, birthRow);
    form->addRow(QString(), birthWords_);
    form->addRow(tr("&Sex:"), sex_);
    form->addRow(tr("&Height [cm]:"), height_);
    form->addRow(tr("M&ass [kg]:"), mass_);
    form->addRow(tr("&Dominant side:"), side_);
    form->addRow(tr("N&otes:"), notes_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->setObjectName("buttons");
    connect(buttons, &QDialogButtonBox::accepted, this, &PatientDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &PatientDialog::reject);
    auto* lay = new QVBoxLayout(this);
    lay->addLayout(form);
    lay->addWidget(errors_);
    lay->addWidget(buttons);
    setTabOrder(name_, mrn_);
    name_->setFocus();  // a clinician types the name first
    // Messages update as the user types, once a first attempt has shown them.
    for (QLineEdit* e : {mrn_, name_, birth_, height_, mass_})
        connect(e, &QLineEdit::textChanged, this, [this] {
            if (!errors_->text().isEmpty()) errors_->setText(problems().join("\n"));
        });
}

void PatientDialog::openCalendar() {
    QDialog d(this);
    d.setObjectName("birthCalendar");
    d.setWindowTitle(tr("Birth date"));
    auto* cal = new QCalendarWidget(&d);
    cal->setObjectName("calendar");
    cal->setMaximumDate(QDate::currentDate());
    cal->setMinimumDate(QDate::currentDate().addYears(-120));
    const QDate shown = parseBirthDate(birth_->text());
    cal->setSelectedDate(shown.isValid() ? shown : QDate::currentDate().addYears(-60));
    auto* lay = new QVBoxLayout(&d);
    lay->addWidget(cal);
    auto* bb = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &d);
    lay->addWidget(bb);
    connect(bb, &QDialogButtonBox::accepted, &d, &QDialog::accept);
    connect(bb, &QDialogButtonBox::rejected, &d, &QDialog::reject);
    connect(cal, &QCalendarWidget::activated, &d, &QDialog::accept);
    if (d.exec() == QDialog::Accepted) birth_->setText(cal->selectedDate().toString(Qt::ISODate));
}

QLineEdit* PatientDialog::field(const QString& objectName) const {
    return findChild<QLineEdit*>(objectName);
}

Patient PatientDialog::patient() const {
    Patient p = initial_;
    p.mrn = mrn_->text().trimmed();
    p.name = name_->text().trimmed();
    // Stored as ISO whatever form was typed; kept as typed when it is no date (problems() says so).
    const QDate b = parseBirthDate(birth_->text());
    p.birth_date = b.isValid() ? b.toString(Qt::ISODate) : birth_->text().trimmed();
    p.sex = sex_->currentData().toString();
    p.dominant_side = side_->currentData().toString();
    p.notes = notes_->toPlainText();
    bool ok = false;
    p.height_cm = QLocale().toDouble(height_->text().trimmed(), &ok);
    if (!ok) p.height_cm = height_->text().trimmed().toDouble(&ok);
    if (!ok) p.height_cm = -1;
    p.mass_kg = QLocale().toDouble(mass_->text().trimmed(), &ok);
    if (!ok) p.mass_kg = mass_->text().trimmed().toDouble(&ok);
    if (!ok) p.mass_kg = -1;
    return p;
}

QStringList PatientDialog::problems() const {
    QStringList e = patientProblems(patient(), birth_->text(), QDate::currentDate());
    if (patient().height_cm < 0 && !height_->text().trimmed().isEmpty())
        e.replaceInStrings(QRegularExpression("\\(got -1\\)"),
                           tr("(\"%1\" is not a number)").arg(height_->text()));
    return e;
}

bool PatientDialog::modified() const {
    const Patient p = patient();
    return p.mrn != initial_.mrn || p.name != initial_.name || p.birth_date != initial_.birth_date ||
           p.notes != initial_.notes ||
           p.sex != (initial_.sex.isEmpty() ? QStringLiteral("X") : initial_.sex) ||
           p.dominant_side != initial_.dominant_side ||
           (height_->text().trimmed() !=
            (initial_.height_cm > 0 ? QString::number(initial_.height_cm) : QString())) ||
           (mass_->text().trimmed() !=
            (initial_.mass_kg > 0 ? QString::number(initial_.mass_kg) : QString()));
}

void PatientDialog::accept() {
    const QStringList e = problems();
    if (!e.isEmpty()) {
        errors_->setText(e.join("\n"));
        return;  // the dialog stays open with everything typed
    }
    QDialog::accept();
}

void PatientDialog::reject() {
    if (modified()) {
        QMessageBox box(QMessageBox::Question, tr("Discard changes?"),
                        tr("You have changed this patient's record. Discard the changes?"),
                        QMessageBox::Discard | QMessageBox::Cancel, this);
        box.setObjectName("discardBox");
        box.setDefaultButton(QMessageBox::Cancel);
        if (box.exec() != QMessageBox::Discard) return;
    }
    QDialog::reject();
}

// ---------------------------------------------------------------- filter

bool PatientFilter::keysValid() const {
    return sourceModel() && search_.size() == static_cast<std::size_t>(sourceModel()->rowCount()) &&
           sortKeys_.size() == static_cast<std::size_t>(sourceModel()->columnCount());
}

bool PatientFilter::lessThan(const QModelIndex& left, const QModelIndex& right) const {
    if (!keysValid() || left.column() != right.column()) return QSortFilterProxyModel::lessThan(left, right);
    const auto& keys = sortKeys_[static_cast<std::size_t>(left.column())];
    return keys[static_cast<std::size_t>(left.row())] < keys[static_cast<std::size_t>(right.row())];
}

bool PatientFilter::filterAcceptsRow(int row, const QModelIndex& parent) const {
    const QString& q = query_;
    if (q.isEmpty()) return true;
    if (keysValid()) return search_[static_cast<std::size_t>(row)].contains(q);
    for (int c : {PatientsPanel::Name, PatientsPanel::Mrn})
        if (sourceModel()->index(row, c, parent).data().toString().contains(q, Qt::CaseInsensitive))
            return true;
    return false;
}

// ---------------------------------------------------------------- the list's model

// The live patients as table rows (name, MRN, born, sex, last visit); dates shown in the locale's
// short form, sorted by their ISO text (kSortRole); the id under Qt::UserRole of the name. A plain
// table model over the registry's rows: a clinic's 100,000 patients cost no item objects.
class PatientTableModel : public QAbstractTableModel {
  public:
    using QAbstractTableModel::QAbstractTableModel;
    void setPatients(std::vector<Patient> rows) {
        beginResetModel();
        rows_ = std::move(rows);
        endResetModel();
    }
    const std::vector<Patient>& patients() const { return rows_; }
    int rowCount(const QModelIndex& parent = {}) const override {
        return parent.isValid() ? 0 : static_cast<int>(rows_.size());
    }
    int columnCount(const QModelIndex& parent = {}) const override {
        return parent.isValid() ? 0 : PatientsPanel::ColumnCount;
    }
    static QString sortText(const Patient& p, int column) {
        switch (column) {
            case PatientsPanel::Name:
                return p.name;
            case PatientsPanel::Mrn:
                return p.mrn;
            case PatientsPanel::BirthDate:
                return p.birth_date;
            case PatientsPanel::Sex:
                return p.sex;
            default:
                return p.last_visit;
        }
    }
    QVariant data(const QModelIndex& index, int role) const override {
        if (!index.isValid() || index.row() >= rowCount()) return {};
        const Patient& p = rows_[static_cast<std::size_t>(index.row())];
        const int c = index.column();
        if (role == Qt::UserRole && c == PatientsPanel::Name) return p.id;
        if (role == kSortRole) return sortText(p, c);
        if (role != Qt::DisplayRole && role != Qt::ToolTipRole) return {};
        if (c == PatientsPanel::BirthDate || c == PatientsPanel::LastVisit) {
            const QString iso = sortText(p, c);
            const QDate d = QDate::fromString(iso.left(10), Qt::ISODate);
            return d.isValid() ? QLocale().toString(d, QLocale::ShortFormat) : iso;
        }
        return sortText(p, c);
    }
    QVariant headerData(int section, Qt::Orientation o, int role) const override {
        if (o != Qt::Horizontal || role != Qt::DisplayRole)
            return QAbstractTableModel::headerData(section, o, role);
        switch (section) {
            case PatientsPanel::Name:
                return PatientsPanel::tr("Name");
            case PatientsPanel::Mrn:
                return PatientsPanel::tr("MRN");
            case PatientsPanel::BirthDate:
                return PatientsPanel::tr("Born");
            case PatientsPanel::Sex:
                return PatientsPanel::tr("Sex");
            default:
                return PatientsPanel::tr("Last visit");
        }
    }

  private:
    std::vector<Patient> rows_;
};

// ---------------------------------------------------------------- undo commands

namespace {
class AddPatient : public QUndoCommand {
  public:
    AddPatient(PatientsPanel* panel, Study* s, Patient p)
        : QUndoCommand(QObject::tr("add patient %1").arg(p.name)), panel_(panel), s_(s), p_(std::move(p)) {}
    void redo() override {
        if (p_.id == 0)
            p_.id = s_->addPatient(p_);
        else
            s_->restorePatient(p_.id);
        panel_->reload();
    }
    void undo() override {
        s_->deletePatient(p_.id);
        panel_->reload();
    }
    qint64 patientId() const { return p_.id; }

  private:
    PatientsPanel* panel_;
    Study* s_;
    Patient p_;
};
class EditPatient : public QUndoCommand {
  public:
    EditPatient(PatientsPanel* panel, Study* s, Patient before, Patient after)
        : QUndoCommand(QObject::tr("edit patient %1").arg(after.name)),
          panel_(panel),
          s_(s),
          before_(std::move(before)),
          after_(std::move(after)) {}
    void redo() override {
        s_->editPatient(after_.id, after_);
        panel_->reload();
    }
    void undo() override {
        s_->editPatient(before_.id, before_);
        panel_->reload();
    }

  private:
    PatientsPanel* panel_;
    Study* s_;
    Patient before_, after_;
};
class DeletePatient : public QUndoCommand {
  public:
    DeletePatient(PatientsPanel* panel, Study* s, qint64 id, const QString& name)
        : QUndoCommand(QObject::tr("delete patient %1").arg(name)), panel_(panel), s_(s), id_(id) {}
    void redo() override {
        s_->deletePatient(id_);
        panel_->reload();
    }
    void undo() override {
        s_->restorePatient(id_);
        panel_->reload();
    }

  private:
    PatientsPanel* panel_;
    Study* s_;
    qint64 id_;
};
}  // namespace

// ---------------------------------------------------------------- panel

PatientsPanel::PatientsPanel(QWidget* parent) : QWidget(parent) {
    setObjectName("patientsPanel");
    model_ = new PatientTableModel(this);
    proxy_ = new PatientFilter(this);
    proxy_->setSourceModel(model_);
    proxy_->setSortCaseSensitivity(Qt::CaseInsensitive);
    proxy_->setSortRole(kSortRole);  // dates sort as dates, shown in the locale's form
    // Another workstation or the CLI changes the study: SQLite's data_version moves when another
    // connection commits; looked at every 2 s (a cheap pragma), the list follows.
    auto* poll = new QTimer(this);
    poll->setObjectName("studyPoll");
    poll->setInterval(2000);
    connect(poll, &QTimer::timeout, this, &PatientsPanel::followStudy);
    poll->start();
    search_ = new QLineEdit(this);
    search_->setObjectName("patientSearch");
    search_->setAccessibleName(tr("Search patients by name or MRN"));
    search_->setPlaceholderText(tr("Search name or MRN…  (Ctrl+F)"));
    search_->setClearButtonEnabled(true);
    connect(search_, &QLineEdit::textChanged, proxy_, &PatientFilter::setQuery);
    table_ = new QTableView(this);
    table_->setObjectName("patientTable");
    table_->setAccessibleName(tr("Patients"));
    table_->setModel(proxy_);
    table_->setSortingEnabled(true);
    table_->sortByColumn(Name, Qt::AscendingOrder);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setAlternatingRowColors(true);
    table_->setAcceptDrops(true);
    table_->viewport()->setAcceptDrops(true);
    table_->viewport()->installEventFilter(this);
    table_->setToolTip(tr("Drop recordings (C3D, CSV/TSV, HDF5) on a patient to import them"));
    connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this] { emit patientSelected(selectedPatientId()); });
    connect(table_, &QTableView::doubleClicked, this, &PatientsPanel::editSelectedDialog);
    undo_ = new QUndoStack(this);
    empty_ = new QLabel(this);
    empty_->setObjectName("patientsEmpty");
    empty_->setWordWrap(true);

    auto* add = new QPushButton(tr("&New…"), this);
    add->setObjectName("newPatient");
    add->setToolTip(tr("New patient (Ctrl+N)"));
    auto* edit = new QPushButton(tr("&Edit…"), this);
    edit->setObjectName("editPatient");
    auto* del = delete_ = new QPushButton(tr("&Delete"), this);
    del->setObjectName("deletePatient");
    del->setToolTip(tr("Move the patient to the deleted list (Del); undo with Ctrl+Z"));
    connect(add, &QPushButton::clicked, this, &PatientsPanel::newPatientDialog);
    connect(edit, &QPushButton::clicked, this, &PatientsPanel::editSelectedDialog);
    connect(del, &QPushButton::clicked, this, &PatientsPanel::deleteSelectedConfirmed);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(add);
    buttons->addWidget(edit);
    buttons->addWidget(del);
    auto* lay = new QVBoxLayout(this);
    lay->setContentsMargins(4, 4, 4, 4);
    lay->addWidget(search_);
    lay->addWidget(table_, 1);
    lay->addWidget(empty_);
    lay->addLayout(buttons);
    reload();
}

void PatientsPanel::setStudy(Study* study) {
    study_ = study;
    // On a server, only swaylab_admin deletes: the button is not offered to an examiner.
    try {
        canDelete_ = !study_ || study_->canDelete();
    } catch (const std::exception&) {
        canDelete_ = false;
    }
    delete_->setVisible(canDelete_);
    undo_->clear();
    reload();
}

void PatientsPanel::reload() {
    try {
        fill();
    } catch (const std::exception& e) {  // a registry server down: said in place, never a crash
        empty_->setText(tr("The registry cannot be read now: %1").arg(QString::fromStdString(e.what())));
        empty_->show();
    }
}

void PatientsPanel::fill() {
    const qint64 keep = selectedPatientId();
    if (!study_) {
        model_->setPatients({});
        empty_->setText(tr("No study is open. Use File ▸ New study or File ▸ Open study."));
        empty_->show();
        return;
    }
    // Read first: a registry that cannot be read now leaves the list as it was.
    const qint64 version = study_->dataVersion();
    std::vector<Patient> patients = study_->listPatients();
    seenVersion_ = version;
    // The rows' search and sort keys first, then the rows: the filter compares the keys.
    std::vector<QString> searchText;
    std::vector<std::vector<QString>> sortKeys(ColumnCount);
    searchText.reserve(patients.size());
    for (auto& k : sortKeys) k.reserve(patients.size());
    for (const auto& p : patients) {
        for (int c = 0; c < ColumnCount; ++c)
            sortKeys[static_cast<std::size_t>(c)].push_back(PatientTableModel::sortText(p, c).toCaseFolded());
        searchText.push_back((p.name + QLatin1Char('\n') + p.mrn).toCaseFolded());
    }
    proxy_->setSourceModel(nullptr);
    proxy_->setKeys(std::move(searchText), std::move(sortKeys));
    model_->setPatients(std::move(patients));
    proxy_->setSourceModel(model_);
    empty_->setText(model_->rowCount() == 0 ? tr("No patients yet: press New… to add the first.")
                                            : QString());
    empty_->setVisible(model_->rowCount() == 0);
    table_->resizeColumnsToContents();
    if (keep) selectPatient(keep);
    emit patientsChanged();
}

void PatientsPanel::followStudy() {
    if (!study_) return;
    try {
        if (study_->dataVersion() != seenVersion_) reload();
    } catch (const std::exception&) {  // a registry that cannot be read now: said at the next action
    }
}

int PatientsPanel::visibleRows() const {
    return proxy_->rowCount();
}

qint64 PatientsPanel::selectedPatientId() const {
    const QModelIndex cur = table_->currentIndex();
    if (!cur.isValid()) return 0;
    return proxy_->index(cur.row(), Name).data(Qt::UserRole).toLongLong();
}

void PatientsPanel::selectPatient(qint64 id) {
    for (int r = 0; r < proxy_->rowCount(); ++r)
        if (proxy_->index(r, Name).data(Qt::UserRole).toLongLong() == id) {
            table_->setCurrentIndex(proxy_->index(r, Name));
            table_->selectRow(r);
            return;
        }
}

qint64 PatientsPanel::createPatient(const Patient& p) {
    if (!study_) return 0;
    auto* cmd = new AddPatient(this, study_, p);
    undo_->push(cmd);  // runs redo(): adds the patient
    selectPatient(cmd->patientId());
    emit message(tr("Patient %1 added.").arg(p.name));
    return cmd->patientId();
}

void PatientsPanel::editPatient(qint64 id, const Patient& p) {
    if (!study_) return;
    const auto before = study_->patient(id);
    if (!before) return;
    Patient after = p;
    after.id = id;
    undo_->push(new EditPatient(this, study_, *before, after));
    emit message(tr("Patient %1 saved (Ctrl+Z undoes).").arg(after.name));
}

void PatientsPanel::deletePatient(qint64 id) {
    if (!study_ || !canDelete_) return;
    const auto p = study_->patient(id);
    if (!p) return;
    undo_->push(new DeletePatient(this, study_, id, p->name));
    emit message(tr("Patient %1 moved to the deleted list (Ctrl+Z restores).").arg(p->name));
}

void PatientsPanel::newPatientDialog() {
    if (!study_) return;
    PatientDialog d(Patient{}, this);
    if (d.exec() != QDialog::Accepted) return;
    try {
        createPatient(d.patient());
    } catch (const std::exception& e) {
        QMessageBox::warning(this, tr("New patient"), QString::fromStdString(e.what()));
    }
}

void PatientsPanel::editSelectedDialog() {
    const qint64 id = selectedPatientId();
    if (!study_ || !id) return;
    const auto p = study_->patient(id);
    if (!p) return;
    PatientDialog d(*p, this);
    if (d.exec() != QDialog::Accepted || !d.modified()) return;
    try {
        editPatient(id, d.patient());
    } catch (const std::exception& e) {
        QMessageBox::warning(this, tr("Edit patient"), QString::fromStdString(e.what()));
    }
}

bool PatientsPanel::deleteSelectedConfirmed() {
    const qint64 id = selectedPatientId();
    if (!study_ || !id || !canDelete_) return false;
    const auto p = study_->patient(id);
    if (!p) return false;
    QMessageBox box(QMessageBox::Warning, tr("Delete patient"),
                    tr("Delete %1 (MRN %2)? The patient and the trials are hidden from the lists; the files "
                       "stay in the study, and Edit ▸ Undo brings them back.")
                        .arg(p->name, p->mrn),
                    QMessageBox::Yes | QMessageBox::Cancel, this);
    box.setObjectName("confirmDelete");
    box.setDefaultButton(QMessageBox::Cancel);
    if (box.exec() != QMessageBox::Yes) return false;
    deletePatient(id);
    return true;
}

bool PatientsPanel::eventFilter(QObject* o, QEvent* e) {
    if (o == table_->viewport()) {
        if (e->type() == QEvent::DragEnter || e->type() == QEvent::DragMove) {
            auto* d = static_cast<QDropEvent*>(e);
            const QModelIndex idx = table_->indexAt(d->position().toPoint());
            if (d->mimeData()->hasUrls() && idx.isValid()) {
                table_->setCurrentIndex(idx);
                d->acceptProposedAction();
            } else {
                d->ignore();
            }
            return true;
        }
        if (e->type() == QEvent::Drop) {
            auto* d = static_cast<QDropEvent*>(e);
            const QModelIndex idx = table_->indexAt(d->position().toPoint());
            if (!idx.isValid()) return true;
            QStringList files;
            for (const QUrl& u : d->mimeData()->urls())
                if (u.isLocalFile()) files << u.toLocalFile();
            const qint64 id = proxy_->index(idx.row(), Name).data(Qt::UserRole).toLongLong();
            if (!files.isEmpty()) emit filesDropped(id, files);
            d->acceptProposedAction();
            return true;
        }
    }
    return QWidget::eventFilter(o, e);
}

}  // namespace swaylab
