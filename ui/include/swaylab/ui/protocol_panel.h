#pragma once
// The guided-acquisition panel: the protocol chooser and, during a run, the phase, the patient's
// instructions in large type, the countdown, the elapsed and remaining time, and the examiner's
// buttons (Tare, Skip weight check, Start, Redo, Keep and continue, Abort).
#include <QPointer>
#include <QWidget>
#include <vector>

#include "swaylab/ui/guided_session.h"
#include "swaylab/ui/protocol.h"

class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QListWidget;

namespace swaylab {

class ProtocolPanel : public QWidget {
    Q_OBJECT
  public:
    explicit ProtocolPanel(QWidget* parent = nullptr);
    void setProtocols(std::vector<Protocol> p, std::vector<Battery> batteries = {});
    const std::vector<Protocol>& protocols() const { return protocols_; }
    const std::vector<Battery>& batteries() const { return batteries_; }
    /// The chosen protocol's or battery's id.
    QString currentId() const;
    void selectProtocol(const QString& id);
    /// Where a battery's run is: protocol `k` of `n` (n ≤ 1: a single protocol).
    void setRunPosition(int k, int n, const QString& batteryName = {});
    /// Follows a run (nullptr: no run).
    void attach(GuidedSession* g);
    QPushButton* button(const QString& objectName) const;
    void setPatient(const QString& text);
    QLabel* phaseLabel() const { return phase_; }
    QLabel* instructions() const { return instructions_; }
    QListWidget* trialList() const { return trials_; }

  signals:
    void startRequested(const QString& protocolOrBatteryId);

  private:
    void update(GuidedSession::Phase p, const QString& msg);
    std::vector<Protocol> protocols_;
    std::vector<Battery> batteries_;
    int runK_ = 0, runN_ = 0;
    QString batteryName_;
    QPointer<GuidedSession> run_;  // cleared when the run is deleted (a new protocol starts)
    QComboBox* chooser_;
    QLabel *patient_, *description_, *battery_, *phase_, *instructions_, *countdown_, *time_;
    QProgressBar* progress_;
    QPushButton *start_, *tare_, *skip_, *go_, *redo_, *keep_, *abort_;
    QListWidget* trials_;
};

}  // namespace swaylab
