#pragma once
// Live view: COP stabilogram (ml horizontal, ap vertical, as seen from above, anterior up) with a
// fading trail and the current COM; ap/ml time series of COP and COM over the last window; the
// trunk sway angle when an IMU is connected; and signal-quality indicators (load, drops, clipping).
// One coalesced replot per drain (30 Hz), time-bounded decimated buffers, no per-sample signals.
#include <QLabel>
#include <QWidget>
#include <array>

class QCustomPlot;
class QCPCurve;
class QCPGraph;

namespace swaylab {

class AcquisitionSession;

class LiveView : public QWidget {
    Q_OBJECT
  public:
    explicit LiveView(QWidget* parent = nullptr);
    void attach(AcquisitionSession* s);
    QCustomPlot* stabilogram() const { return stabilogram_; }
    QCustomPlot* timeSeries() const { return series_; }
    QCustomPlot* imuPlot() const { return imu_; }
    /// Points currently shown in the stabilogram trail (all fading segments).
    int trailPoints() const;
    std::uint64_t replots() const { return replots_; }
    /// Body weight [N] for the load indicator (0: unknown).
    void setBodyWeight(double n) { bodyWeight_ = n; }
    /// Lengths in cm or mm, as the review and the report (Settings).
    void setDisplayUnitsCm(bool cm);
    QLabel* loadIndicator() const { return load_; }
    QLabel* dropIndicator() const { return drops_; }
    QLabel* clipIndicator() const { return clip_; }

  public slots:
    void refresh();

  private:
    AcquisitionSession* session_ = nullptr;
    QCustomPlot* stabilogram_;
    QCustomPlot* series_;
    QCustomPlot* imu_;
    std::array<QCPCurve*, 4> trail_{};  // newest → oldest, fading
    QCPGraph* comDot_ = nullptr;
    QCPGraph* copDot_ = nullptr;
    QLabel *status_, *load_, *drops_, *clip_;
    double bodyWeight_ = 0;
    double scale_ = 100.0;  // display units per metre
    std::uint64_t replots_ = 0;
};

}  // namespace swaylab
