#pragma once
// A patient's key measures across visits (median of the repetitions of each visit), with the
// minimal detectable change: MDC95 = 1.96·√2·SEM (Weir 2005, J Strength Cond Res 19:231–240), the
// SEM taken from the patient's own repeated trials within visits (pooled within-visit SD). No
// published MDC for these measures and conventions ships with SwayLab yet; when one is added to
// the norms it is shown with its citation instead.
#include <QWidget>
#include <optional>

#include "swaylab/storage/study.h"

class QCustomPlot;
class QComboBox;
class QLabel;

namespace swaylab {

struct TrendPoint {
    QString day;
    double median = 0;  // SI
    int trials = 0;
    bool beyondMdc = false;  // differs from the first visit by more than the MDC
};

struct Trend {
    std::vector<TrendPoint> points;
    std::optional<double> sem, mdc;  // SI
    QString source;                  // how the MDC was obtained
};

/// The trend of one measure (summary id, e.g. cop.mean_velocity) in one condition.
Trend computeTrend(const std::vector<TrialRow>& trials, const QString& condition, const QString& measure);

class TrendsView : public QWidget {
    Q_OBJECT
  public:
    explicit TrendsView(QWidget* parent = nullptr);
    void show(Study* study, qint64 patientId);
    /// Lengths in cm (cm², cm/s) or mm, as the review and the report.
    void setDisplayUnitsCm(bool cm);
    const Trend& trend() const { return trend_; }
    QCustomPlot* plot() const { return plot_; }
    QComboBox* conditionChooser() const { return condition_; }
    QComboBox* measureChooser() const { return measure_; }

  private:
    void redraw();
    Study* study_ = nullptr;
    qint64 id_ = 0;
    bool cm_ = true;
    std::vector<TrialRow> trials_;
    Trend trend_;
    QComboBox *condition_, *measure_;
    QCustomPlot* plot_;
    QLabel* note_;
};

}  // namespace swaylab
