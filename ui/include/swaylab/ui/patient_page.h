#pragma once
// A patient's page: demographics and the history of visits (trials grouped by day) and trials.
#include <QHash>
#include <QWidget>

#include "swaylab/storage/study.h"

class QLabel;
class QTreeWidget;

namespace swaylab {

class PatientPage : public QWidget {
    Q_OBJECT
  public:
    explicit PatientPage(QWidget* parent = nullptr);
    void show(Study* study, qint64 patientId);
    void refresh();
    /// Display names of protocol ids (from the protocol file).
    void setProtocolName(const QString& id, const QString& name) { protocolNames_[id] = name; }
    qint64 patientId() const { return id_; }
    QTreeWidget* history() const { return history_; }
    QLabel* demographics() const { return header_; }
    QLabel* sessionSummary() const { return summary_; }
    /// Trials shown (children of the visit rows).
    int trialCount() const;

  signals:
    void trialActivated(QString uuid);

  private:
    Study* study_ = nullptr;
    qint64 id_ = 0;
    QLabel *header_, *summary_;
    QTreeWidget* history_;
    QHash<QString, QString> protocolNames_;
};

}  // namespace swaylab
