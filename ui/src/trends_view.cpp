#include "swaylab/ui/trends_view.h"

#include <qcustomplot.h>

#include <QComboBox>
#include <QHBoxLayout>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLocale>
#include <QVBoxLayout>
#include <cmath>
#include <map>

#include "swaylab/core/measure_catalog.h"
#include "swaylab/ui/clinical_measures.h"
#include "swaylab/ui/measure_text.h"

namespace swaylab {

Trend computeTrend(const std::vector<TrialRow>& trials, const QString& condition, const QString& measure) {
    std::map<QString, std::vector<double>> byDay;
    for (const auto& t : trials) {
        if (t.condition.isEmpty() || t.condition != condition || t.status != QLatin1String("complete") ||
            t.review_status == QLatin1String("rejected"))
            continue;
        const QJsonObject s = QJsonDocument::fromJson(t.summary_json.toUtf8()).object();
        if (s.contains(measure)) byDay[t.recorded_utc.left(10)].push_back(s.value(measure).toDouble());
    }
    Trend tr;
    double ss = 0;
    int dof = 0;
    for (auto& [day, v] : byDay) {
        const std::size_t n = v.size();
        TrendPoint p;
        p.day = day;
        p.trials = static_cast<int>(n);
        p.median = median(v);
        tr.points.push_back(p);
        if (n >= 2) {
            double m = 0;
            for (double x : v) m += x;
            m /= static_cast<double>(n);
            for (double x : v) ss += (x - m) * (x - m);
            dof += static_cast<int>(n) - 1;
        }
    }
    if (dof > 0) {
        tr.sem = std::sqrt(ss / dof);
        tr.mdc = 1.96 * std::sqrt(2.0) * *tr.sem;
        tr.source = QObject::tr(
            "MDC95 = 1.96·√2·SEM (Weir 2005), SEM from this patient's repeated trials within "
            "visits (%n degree(s) of freedom)",
            nullptr, dof);
        for (auto& p : tr.points) p.beyondMdc = std::abs(p.median - tr.points.front().median) > *tr.mdc;
    } else {
        tr.source = QObject::tr(
            "No MDC: it needs repeated trials within a visit (no published MDC for these "
            "conventions is shipped).");
    }
    return tr;
}

TrendsView::TrendsView(QWidget* parent) : QWidget(parent) {
    setObjectName("trendsView");
    condition_ = new QComboBox(this);
    condition_->setObjectName("trendCondition");
    condition_->setAccessibleName(tr("Condition"));
    condition_->setSizeAdjustPolicy(QComboBox::AdjustToContents);  // filled later: "Eyes closed, foam"
    measure_ = new QComboBox(this);
    measure_->setObjectName("trendMeasure");
    measure_->setAccessibleName(tr("Measure"));
    for (const char* id : {"cop.ellipse_area_95", "cop.mean_velocity", "cop.mean_power_frequency",
                           "cop.path_length", "com.equilibrium_score"})
        measure_->addItem(measureName(id), QString::fromLatin1(id));
    plot_ = new QCustomPlot(this);
    plot_->setObjectName("trendPlot");
    plot_->setAccessibleName(tr("Trend across visits"));
    plot_->setMinimumSize(400, 260);
    note_ = new QLabel(this);
    note_->setObjectName("trendNote");
    note_->setWordWrap(true);
    connect(condition_, &QComboBox::currentIndexChanged, this, &TrendsView::redraw);
    connect(measure_, &QComboBox::currentIndexChanged, this, &TrendsView::redraw);
    auto* row = new QHBoxLayout;
    row->addWidget(new QLabel(tr("Condition:"), this));
    row->addWidget(condition_);
    row->addWidget(new QLabel(tr("Measure:"), this));
    row->addWidget(measure_);
    row->addStretch(1);
    auto* lay = new QVBoxLayout(this);
    lay->addLayout(row);
    lay->addWidget(plot_, 1);
    lay->addWidget(note_);
}

void TrendsView::setDisplayUnitsCm(bool cm) {
    cm_ = cm;
    redraw();
}

void TrendsView::show(Study* study, qint64 patientId) {
    study_ = study;
    id_ = patientId;
    trials_ = study && patientId ? study->listTrials(patientId) : std::vector<TrialRow>{};
    const QString keep = condition_->currentData().toString();
    const QSignalBlocker b(condition_);
    condition_->clear();
    QStringList seen;
    // Conditions in words; trials without one, and the limits of stability, have no trend.
    for (const auto& t : trials_)
        if (!t.condition.isEmpty() && !seen.contains(t.condition) && !isLosTrial(t.protocol, t.condition)) {
            seen << t.condition;
            condition_->addItem(conditionLabel(t.condition), t.condition);
        }
    condition_->setCurrentIndex(std::max(0, condition_->findData(keep)));
    redraw();
}

void TrendsView::redraw() {
    plot_->clearPlottables();
    plot_->clearItems();
    const QString measure = measure_->currentData().toString();
    trend_ = computeTrend(trials_, condition_->currentData().toString(), measure);
    // The display unit of the review and the report (Settings: cm or mm).
    const DisplayValue unit = displayValue(1.0, measureUnit(measure.toStdString()), cm_);
    const double scale = unit.value;
    const QString& u = unit.unit;
    QVector<double> x, y, xo, yo;
    QVector<double> ticks;
    QVector<QString> labels;
    for (const auto& p : trend_.points) {
        const QDate day = QDate::fromString(p.day, Qt::ISODate);
        const double t = static_cast<double>(QDateTime(day, QTime(12, 0), Qt::UTC).toSecsSinceEpoch());
        x << t, y << p.median * scale;
        if (p.beyondMdc) xo << t, yo << p.median * scale;
        ticks << t;
        labels << QLocale().toString(day, QLocale::ShortFormat);  // one tick per visit
    }
    auto* g = plot_->addGraph();
    g->setData(x, y, true);
    g->setPen(QPen(QColor(30, 90, 200), 2));
    g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, QColor(30, 90, 200), 8));
    g->setName(tr("median of the visit"));
    if (!xo.isEmpty()) {
        auto* o = plot_->addGraph();
        o->setData(xo, yo, true);
        o->setLineStyle(QCPGraph::lsNone);
        o->setScatterStyle(
            QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(QColor(200, 30, 30), 2), QBrush(), 16));
        o->setName(tr("change beyond the MDC"));
    }
    if (trend_.mdc && !trend_.points.empty()) {
        const double base = trend_.points.front().median * scale, m = *trend_.mdc * scale;
        auto* band = new QCPItemRect(plot_);
        band->topLeft->setTypeY(QCPItemPosition::ptPlotCoords);
        band->topLeft->setTypeX(QCPItemPosition::ptAxisRectRatio);
        band->bottomRight->setTypeY(QCPItemPosition::ptPlotCoords);
        band->bottomRight->setTypeX(QCPItemPosition::ptAxisRectRatio);
        band->topLeft->setCoords(0, base + m);
        band->bottomRight->setCoords(1, std::max(0.0, base - m));
        band->setBrush(QColor(120, 180, 120, 50));
        band->setPen(Qt::NoPen);
    }
    auto ticker = QSharedPointer<QCPAxisTickerText>(new QCPAxisTickerText);
    ticker->setTicks(ticks, labels);
    plot_->xAxis->setTicker(ticker);
    plot_->xAxis->setLabel(tr("visit"));
    plot_->yAxis->setLabel(QStringLiteral("%1 [%2]").arg(measure_->currentText(), u));
    // The axes fitted to the visits and the MDC band, a day's margin either side; a sway measure
    // is positive: the axis never goes below zero.
    const double day = 86400.0;
    if (!x.isEmpty()) {
        const double span = std::max(x.back() - x.front(), 2 * day);
        plot_->xAxis->setRange(x.front() - 0.1 * span - day / 2, x.back() + 0.1 * span + day / 2);
        double lo = *std::min_element(y.begin(), y.end()), hi = *std::max_element(y.begin(), y.end());
        if (trend_.mdc) {
            const double base = trend_.points.front().median * scale, m = *trend_.mdc * scale;
            lo = std::min(lo, base - m), hi = std::max(hi, base + m);
        }
        const double pad = std::max(0.1 * (hi - lo), 0.05 * std::abs(hi));
        plot_->yAxis->setRange(std::max(0.0, lo - pad), hi + pad);
    }
    plot_->legend->setVisible(true);
    plot_->replot();
    note_->setText(trend_.mdc ? tr("Shaded: first visit ± MDC (%1 %2). %3")
                                    .arg(significant(*trend_.mdc * scale), u, trend_.source)
                              : trend_.source);
}

}  // namespace swaylab
