#pragma once
// Live view: COP stabilogram (ml horizontal, ap vertical, as seen from above, anterior up) with a
// trail, and ap/ml time series scrolling over the last window. One coalesced replot per drain.
#include <QLabel>
#include <QWidget>

class QCustomPlot;
class QCPCurve;

namespace swaylab {

class AcquisitionSession;

class LiveView : public QWidget {
    Q_OBJECT
  public:
    explicit LiveView(QWidget* parent = nullptr);
    void attach(AcquisitionSession* s);
    QCustomPlot* stabilogram() const { return stabilogram_; }
    QCustomPlot* timeSeries() const { return series_; }
    /// Points currently shown in the stabilogram trail.
    int trailPoints() const;
    std::uint64_t replots() const { return replots_; }

  public slots:
    void refresh();

  private:
    AcquisitionSession* session_ = nullptr;
    QCustomPlot* stabilogram_;
    QCustomPlot* series_;
    QCPCurve* trail_;
    QLabel* status_;
    std::uint64_t replots_ = 0;
};

}  // namespace swaylab
