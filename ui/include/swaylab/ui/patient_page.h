#pragma once
// A patient's page: demographics and the history of visits (trials grouped by day) and trials.
#include <QHash>
#include <QWidget>

class QAction;

#include "swaylab/storage/study.h"

class QLabel;
class QTreeWidget;
class QContextMenuEvent;

namespace swaylab {

class PatientPage : public QWidget {
    Q_OBJECT
  public:
    explicit PatientPage(QWidget* parent = nullptr);
    void show(Study* study, qint64 patientId);
    void refresh();
    /// Lengths in cm or mm, as the review and the report (Settings).
    void setDisplayUnitsCm(bool cm);
    qint64 patientId() const { return id_; }
    QTreeWidget* history() const { return history_; }
    QLabel* demographics() const { return header_; }
    QLabel* sessionSummary() const { return summary_; }
    /// Trials shown (children of the visit rows).
    int trialCount() const;

    /// The selected trial's uuid (empty when a visit row or nothing is selected).
    QString selectedTrial() const;
    /// The trial actions of the context menu (also on keys: Enter opens, F2 sets the condition,
    /// Delete deletes); each change is in the study's audit log. Return false when nothing changed.
    bool setCondition(const QString& uuid, const QString& condition);
    bool deleteTrial(const QString& uuid, bool ask = true);
    bool restoreTrial(const QString& uuid);
    bool exportTrial(const QString& uuid, const QString& csvPath);

  signals:
    void trialActivated(QString uuid);
    /// A trial's condition changed, or a trial was deleted or restored.
    void trialsChanged();

  protected:
    void contextMenuEvent(QContextMenuEvent* e) override;

  private:
    void fill();
    void showMenu(const QPoint& globalPos);
    void askCondition(const QString& uuid);
    void askRestore();
    Study* study_ = nullptr;
    qint64 id_ = 0;
    bool canDelete_ = true;  // the registry's role may delete and restore (a server's swaylab_admin)
    QAction* deleteAction_ = nullptr;
    bool cm_ = true;
    QLabel *header_, *summary_;
    QTreeWidget* history_;
};

}  // namespace swaylab
