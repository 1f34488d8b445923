#pragma once
// Limits-of-stability screen: the theoretical limits (Nashner 1993; see core/los.h), eight targets
// at the protocol's percentage, the live COM cursor as a sway angle, and the per-direction results.
#include <QWidget>
#include <array>

#include "swaylab/core/los.h"

class QCustomPlot;
class QCPItemEllipse;
class QCPGraph;
class QCPCurve;
class QTableWidget;
class QLabel;

namespace swaylab {

class AcquisitionSession;

class LosView : public QWidget {
    Q_OBJECT
  public:
    explicit LosView(QWidget* parent = nullptr);
    void attach(AcquisitionSession* s);
    /// COM height above the ankle [m] (turns the COM displacement into a sway angle).
    void setComHeight(double d_m) { d_ = d_m; }
    void setTargets(const std::array<LosTarget, 8>& t);
    /// Highlights target i (−1: back to the centre) and re-centres on the current COM at the first cue.
    void setActiveTarget(int i);
    void showResults(const std::vector<LosDirectionResult>& r);
    QTableWidget* results() const { return table_; }
    QCustomPlot* plot() const { return plot_; }
    int activeTarget() const { return active_; }

  public slots:
    void refresh();

  private:
    AcquisitionSession* session_ = nullptr;
    QCustomPlot* plot_;
    QTableWidget* table_;
    QLabel* prompt_;
    std::array<QCPItemEllipse*, 8> targetItems_{};
    std::array<LosTarget, 8> targets_{};
    QCPGraph* cursor_ = nullptr;
    QCPCurve *trail_ = nullptr, *limits_ = nullptr;
    double d_ = 0.9, centreAp_ = 0, centreMl_ = 0;
    bool centred_ = false;
    int active_ = -1;
};

}  // namespace swaylab
