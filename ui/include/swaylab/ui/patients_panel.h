#pragma once
// Patients: a searchable, sortable list with the last visit; create and edit with validation;
// undo of every change; soft delete with confirmation; files dropped on a patient are imported.
#include <QDialog>
#include <QSortFilterProxyModel>
#include <QStandardItemModel>
#include <QWidget>

#include "swaylab/storage/study.h"

class QLabel;
class QLineEdit;
class QComboBox;
class QTableView;
class QUndoStack;
class QPushButton;
class QPlainTextEdit;
class QDialogButtonBox;

namespace swaylab {

/// A birth date as a clinician types it: ISO (1956-03-12), the locale's own short form with a
/// four-digit year (12/03/1956 is 12 March in Italian, 3 December in US English), or day first
/// with '/', '.' or '-' (12.03.1956). An invalid QDate when it is none of these (2024-02-30).
QDate parseBirthDate(const QString& text, const QLocale& locale = QLocale());

/// What is wrong with a patient record, one clinician-readable line per problem (empty: valid).
/// `birthText` is the birth date as typed (see parseBirthDate); `today` bounds it.
QStringList patientProblems(const Patient& p, const QString& birthText, const QDate& today);

class PatientDialog : public QDialog {
    Q_OBJECT
  public:
    explicit PatientDialog(const Patient& initial, QWidget* parent = nullptr);
    Patient patient() const;
    QStringList problems() const;
    bool modified() const;
    QLineEdit* field(const QString& objectName) const;
    QLabel* errorLabel() const { return errors_; }
    /// The birth date as understood, in words ("12 March 1956"), beside the field.
    QLabel* birthDateInWords() const { return birthWords_; }
    /// The calendar popup for the birth date (for tests: it is made when first opened).
    void openCalendar();

  public slots:
    void accept() override;
    void reject() override;

  private:
    Patient initial_;
    QLineEdit *mrn_, *name_, *birth_, *height_, *mass_;
    QComboBox *sex_, *side_;
    QPlainTextEdit* notes_;
    QLabel *errors_, *birthWords_;
};

/// Filters on the name and MRN columns only, case-insensitively, as the user types.
class PatientFilter : public QSortFilterProxyModel {
    Q_OBJECT
  public:
    using QSortFilterProxyModel::QSortFilterProxyModel;
    void setQuery(const QString& q) {
        query_ = q.trimmed().toCaseFolded();
        invalidateFilter();
    }
    /// For each source row, its search text (name and MRN) and its sort key per column, case-folded,
    /// given with the rows: searching and sorting a clinic's 100,000 patients compare these instead
    /// of asking the model (used while their count is the model's).
    void setKeys(std::vector<QString> searchText, std::vector<std::vector<QString>> sortKeys) {
        search_ = std::move(searchText);
        sortKeys_ = std::move(sortKeys);
    }

  protected:
    bool filterAcceptsRow(int row, const QModelIndex& parent) const override;
    bool lessThan(const QModelIndex& left, const QModelIndex& right) const override;

  private:
    bool keysValid() const;
    QString query_;  // case-folded
    std::vector<QString> search_;
    std::vector<std::vector<QString>> sortKeys_;  // [column][row]
};

class PatientsPanel : public QWidget {
    Q_OBJECT
  public:
    enum Column { Name, Mrn, BirthDate, Sex, LastVisit, ColumnCount };
    explicit PatientsPanel(QWidget* parent = nullptr);
    void setStudy(Study* study);
    void reload();
    qint64 selectedPatientId() const;
    void selectPatient(qint64 id);
    QUndoStack* undoStack() const { return undo_; }
    QLineEdit* searchField() const { return search_; }
    QTableView* table() const { return table_; }
    int visibleRows() const;

    /// The actions, also used by the main window's menus and by tests (no dialog when `p` is given).
    qint64 createPatient(const Patient& p);
    void editPatient(qint64 id, const Patient& p);
    void deletePatient(qint64 id);

  public slots:
    void newPatientDialog();
    void editSelectedDialog();
    /// Asks for confirmation; returns whether the patient was deleted.
    bool deleteSelectedConfirmed();

  signals:
    void patientSelected(qint64 id);
    void patientsChanged();
    void filesDropped(qint64 patientId, QStringList files);
    void message(QString text);

  protected:
    bool eventFilter(QObject* o, QEvent* e) override;

  private:
    void fill();
    /// Reloads when another connection (a second workstation, the CLI) has committed.
    void followStudy();
    qint64 seenVersion_ = -1;
    Study* study_ = nullptr;
    class PatientTableModel* model_;
    PatientFilter* proxy_;
    QLineEdit* search_;
    QTableView* table_;
    QUndoStack* undo_;
    QLabel* empty_;
    QPushButton* delete_;
    bool canDelete_ = true;  // the registry's role may delete (a server's swaylab_admin)
};

}  // namespace swaylab
