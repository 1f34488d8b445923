#include "swaylab/ui/live_view.h"

#include <qcustomplot.h>

#include <QHBoxLayout>
#include <QLocale>
#include <QVBoxLayout>

#include "swaylab/ui/acquisition_session.h"
#include "swaylab/ui/measure_text.h"
#include "swaylab/ui/plot_style.h"
#include "swaylab/ui/square_box.h"

namespace swaylab {

namespace {
// Trail segments by age [s]: newest first, each lighter.
constexpr std::array<double, 5> kTrailAges = {0.0, 2.0, 5.0, 10.0, 20.0};
constexpr std::array<int, 4> kTrailAlpha = {255, 150, 80, 35};

QPen cosmeticPen(const QColor& c, Qt::PenStyle style = Qt::SolidLine) {
    QPen p(c, 0, style);
    p.setCosmetic(true);
    return p;
}

QLabel* chip(QWidget* parent, const char* name, const QString& accessible) {
    auto* l = new QLabel(parent);
    l->setObjectName(QString::fromLatin1(name));
    l->setAccessibleName(accessible);
    l->setMargin(4);
    l->setAutoFillBackground(true);
    return l;
}

void setChip(QLabel* l, const QString& text, int level) {
    static const char* colours[3] = {"#d8f0d8", "#fbe8b0", "#f4c0c0"};  // ok, warning, problem
    l->setText(text);
    l->setStyleSheet(
        QStringLiteral("background:%1; border-radius:3px; padding:2px 6px;").arg(colours[level]));
}
}  // namespace

LiveView::LiveView(QWidget* parent) : QWidget(parent) {
    stabilogram_ = new QCustomPlot(this);
    stabilogram_->setObjectName("stabilogram");
    stabilogram_->setAccessibleName(tr("COP stabilogram"));
    stabilogram_->xAxis->setRange(-4, 4);
    stabilogram_->yAxis->setRange(-4, 4);
    stabilogram_->setMinimumSize(240, 240);
    // Live plots redraw 30 times a second: cosmetic 1-px pens and no antialiasing on the data keep
    // Qt's raster engine on its fast line path (wide antialiased pens cost ~40 % of a core).
    for (std::size_t i = 0; i < trail_.size(); ++i) {
        trail_[i] = new QCPCurve(stabilogram_->xAxis, stabilogram_->yAxis);
        QColor c(30, 90, 200);
        c.setAlpha(kTrailAlpha[i]);
        trail_[i]->setPen(cosmeticPen(c));
        trail_[i]->setName(i == 0 ? tr("COP (last 2 s)") : tr("COP, older"));
    }
    comDot_ = stabilogram_->addGraph();
    comDot_->setLineStyle(QCPGraph::lsNone);
    comDot_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, QColor(220, 110, 0), 12));
    comDot_->setName(tr("COM (live estimate)"));
    copDot_ = stabilogram_->addGraph();
    copDot_->setLineStyle(QCPGraph::lsNone);
    copDot_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, QColor(30, 90, 200), 7));
    copDot_->setName(tr("COP now"));
    QFont lf = font();
    lf.setPointSizeF(lf.pointSizeF() * 0.85);
    legendBelow(stabilogram_, lf);
    stabilogram_->legend->removeItem(stabilogram_->legend->itemCount() - 1);  // COP now
    for (int i = 3; i >= 1; --i) stabilogram_->legend->removeItem(i);         // older trail parts
    stabilogram_->setNotAntialiasedElements(QCP::aePlottables);

    series_ = new QCustomPlot(this);
    series_->setObjectName("timeseries");
    series_->setAccessibleName(tr("COP and COM time series"));
    series_->plotLayout()->clear();
    for (int i = 0; i < 2; ++i) {
        auto* rect = new QCPAxisRect(series_);
        series_->plotLayout()->addElement(i, 0, rect);
        rect->axis(QCPAxis::atLeft)->setLabel(i == 0 ? tr("AP [mm]") : tr("ML [mm]"));
        rect->axis(QCPAxis::atBottom)->setLabel(tr("time [s]"));
        auto* cop = series_->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
        cop->setPen(cosmeticPen(i == 0 ? QColor(200, 60, 40) : QColor(40, 140, 60)));
        cop->setName(i == 0 ? tr("COP (AP)") : tr("COP (ML)"));
        auto* com = series_->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
        com->setPen(cosmeticPen(QColor(220, 110, 0)));
        com->setName(tr("COM (live estimate)"));
        cop->removeFromLegend();
        com->removeFromLegend();
    }
    // Which line is which, below the plots (never over the data).
    auto* seriesLegend = new QCPLegend;
    series_->plotLayout()->addElement(2, 0, seriesLegend);
    seriesLegend->setLayer(QStringLiteral("legend"));
    seriesLegend->setFont(lf);
    seriesLegend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
    seriesLegend->setBorderPen(Qt::NoPen);
    series_->plotLayout()->setRowStretchFactor(2, 0.001);
    for (int g : {0, 2, 1}) series_->graph(g)->addToLegend(seriesLegend);
    series_->setMinimumSize(300, 240);
    series_->setNotAntialiasedElements(QCP::aePlottables);

    imu_ = new QCustomPlot(this);
    imu_->setObjectName("imuPlot");
    imu_->setAccessibleName(tr("Trunk sway angle"));
    imu_->yAxis->setLabel(tr("trunk [°]"));
    imu_->xAxis->setLabel(tr("time [s]"));
    for (int i = 0; i < 2; ++i) {
        auto* g = imu_->addGraph();
        g->setPen(cosmeticPen(i == 0 ? QColor(200, 60, 40) : QColor(40, 140, 60)));
        g->setName(i == 0 ? tr("AP") : tr("ML"));
    }
    legendBelow(imu_, lf);
    imu_->setNotAntialiasedElements(QCP::aePlottables);
    imu_->setMinimumHeight(130);
    imu_->hide();  // until an IMU delivers data

    status_ = new QLabel(tr("No device running"), this);
    status_->setObjectName("liveStatus");
    load_ = chip(this, "loadIndicator", tr("Load on the plate"));
    drops_ = chip(this, "dropIndicator", tr("Dropped samples"));
    clip_ = chip(this, "clipIndicator", tr("Clipped samples"));
    setChip(load_, tr("Load —"), 1);
    setChip(drops_, tr("Drops 0"), 0);
    setChip(clip_, tr("Clipping 0"), 0);
    auto* plots = new QHBoxLayout;
    plots->addWidget(new SquareBox(stabilogram_, this), 3);
    auto* right = new QVBoxLayout;
    right->addWidget(series_, 3);
    right->addWidget(imu_, 1);
    plots->addLayout(right, 2);
    auto* indicators = new QHBoxLayout;
    indicators->addWidget(load_);
    indicators->addWidget(drops_);
    indicators->addWidget(clip_);
    indicators->addWidget(status_, 1);
    auto* lay = new QVBoxLayout(this);
    lay->addLayout(plots, 1);
    lay->addLayout(indicators);
    setDisplayUnitsCm(true);
}

void LiveView::setDisplayUnitsCm(bool cm) {
    const DisplayValue length = displayValue(1.0, "m", cm);
    scale_ = length.value;
    stabilogram_->xAxis->setLabel(tr("ML [%1] (right +)").arg(length.unit));
    stabilogram_->yAxis->setLabel(tr("AP [%1] (anterior +)").arg(length.unit));
    series_->axisRect(0)->axis(QCPAxis::atLeft)->setLabel(tr("AP [%1]").arg(length.unit));
    series_->axisRect(1)->axis(QCPAxis::atLeft)->setLabel(tr("ML [%1]").arg(length.unit));
}

void LiveView::attach(AcquisitionSession* s) {
    session_ = s;
    connect(s, &AcquisitionSession::updated, this, &LiveView::refresh);
}

int LiveView::trailPoints() const {
    int n = 0;
    for (auto* c : trail_) n += c->data()->size();
    return n;
}

void LiveView::refresh() {
    if (!session_) return;
    const LiveSeries& c = session_->cop();
    const LiveSeries& m = session_->com();
    const int n = static_cast<int>(c.t.size());
    if (n == 0) return;
    const double tEnd = c.t.back();
    // Fading trail: segments of the last 20 s by age, sharing their end points.
    int hi = n;
    bool ok = false;
    QCPRange rx, ry;
    bool haveRange = false;
    for (std::size_t s = 0; s < trail_.size(); ++s) {
        int lo = hi;
        while (lo > 0 && c.t[static_cast<std::size_t>(lo - 1)] >= tEnd - kTrailAges[s + 1]) --lo;
        QVector<double> idx, x, y;
        const int from = std::max(0, lo - 1);
        for (int i = from; i < hi; ++i) {
            const auto k = static_cast<std::size_t>(i);
            if (!std::isfinite(c.ap[k])) continue;
            idx.push_back(i);
            x.push_back(c.ml[k] * scale_);
            y.push_back(c.ap[k] * scale_);
        }
        trail_[s]->setData(idx, x, y, true);
        if (s <= 2 && !x.isEmpty()) {  // scale to the last 10 s
            const QCPRange a = trail_[s]->getKeyRange(ok), b = trail_[s]->getValueRange(ok);
            if (!haveRange)
                rx = a, ry = b, haveRange = true;
            else
                rx.expand(a), ry.expand(b);
        }
        hi = lo;
    }
    const std::size_t last = static_cast<std::size_t>(n - 1);
    comDot_->setData(QVector<double>{m.ml.empty() ? 0 : m.ml.back() * scale_},
                     QVector<double>{m.ap.empty() ? 0 : m.ap.back() * scale_});
    if (std::isfinite(c.ap[last]))
        copDot_->setData(QVector<double>{c.ml[last] * scale_}, QVector<double>{c.ap[last] * scale_});
    // Time series: COP and COM, ap and ml.
    QVector<double> t(n), ap(n), ml(n), cap(n), cml(n);
    for (int i = 0; i < n; ++i) {
        const auto k = static_cast<std::size_t>(i);
        t[i] = c.t[k];
        ap[i] = c.ap[k] * scale_;
        ml[i] = c.ml[k] * scale_;
        cap[i] = k < m.ap.size() ? m.ap[k] * scale_ : qQNaN();
        cml[i] = k < m.ml.size() ? m.ml[k] * scale_ : qQNaN();
    }
    series_->graph(0)->setData(t, ap, true);
    series_->graph(1)->setData(t, cap, true);
    series_->graph(2)->setData(t, ml, true);
    series_->graph(3)->setData(t, cml, true);
    const double t0 = std::max(0.0, tEnd - 60.0);
    for (int i = 0; i < 2; ++i) {
        auto* rect = series_->axisRect(i);
        rect->axis(QCPAxis::atBottom)->setRange(t0, std::max(t0 + 10.0, tEnd));
        series_->graph(2 * i)->rescaleValueAxis(false, true);
        auto* va = rect->axis(QCPAxis::atLeft);
        const double least = 0.010 * scale_;  // at least 10 mm shown
        if (va->range().size() < least)
            va->setRange(va->range().center() - least / 2, va->range().center() + least / 2);
    }
    // IMU trunk angle, when there is one.
    const LiveSeries& a = session_->imuAngle();
    if (!a.t.empty()) {
        if (!imu_->isVisible()) imu_->show();
        const int k = static_cast<int>(a.t.size());
        QVector<double> it(k), iap(k), iml(k);
        for (int i = 0; i < k; ++i) {
            const auto j = static_cast<std::size_t>(i);
            it[i] = a.t[j];
            iap[i] = a.ap[j] * 180.0 / M_PI;
            iml[i] = a.ml[j] * 180.0 / M_PI;
        }
        imu_->graph(0)->setData(it, iap, true);
        imu_->graph(1)->setData(it, iml, true);
        imu_->xAxis->setRange(t0, std::max(t0 + 10.0, tEnd));
        imu_->yAxis->setRange(-2, 2);
        bool found = false;
        for (int g = 0; g < 2; ++g) {
            const QCPRange r = imu_->graph(g)->getValueRange(found);
            if (found)
                imu_->yAxis->setRange(std::min(imu_->yAxis->range().lower, r.lower - 0.2),
                                      std::max(imu_->yAxis->range().upper, r.upper + 0.2));
        }
        imu_->replot(QCustomPlot::rpQueuedReplot);
    }
    // Square stabilogram centred on the recent trail, 1 mm the same length on both axes.
    if (haveRange) {
        const double half = std::max({0.020 * scale_, rx.size() * 0.6, ry.size() * 0.6});
        stabilogram_->xAxis->setRange(rx.center() - half, rx.center() + half);
        stabilogram_->yAxis->setRange(ry.center() - half, ry.center() + half);
    }
    stabilogram_->yAxis->setScaleRatio(stabilogram_->xAxis, 1.0);
    // Quality indicators.
    const double load = session_->lastLoadN();
    if (bodyWeight_ > 0) {
        const double pct = 100.0 * load / bodyWeight_;
        setChip(
            load_,
            tr("Load %1 N (%2 % BW)").arg(QLocale().toString(load, 'f', 0), QLocale().toString(pct, 'f', 0)),
            std::abs(pct - 100) <= 15 ? 0
            : pct < 30                ? 2
                                      : 1);
    } else {
        setChip(load_, tr("Load %1 N").arg(QLocale().toString(load, 'f', 0)), load > 150 ? 0 : 1);
    }
    // Lost in the GUI's buffer or on the device's link (a serial device's sequence numbers).
    const auto dropped = session_->droppedSamples() + session_->linkLostSamples();
    const auto gaps = session_->sequenceGaps() + session_->linkGaps();
    setChip(drops_, tr("Drops %1 · gaps %2").arg(dropped).arg(gaps), dropped + gaps > 0 ? 2 : 0);
    const auto clipped = session_->clippedSamples();
    setChip(clip_, tr("Clipping %1").arg(clipped), clipped > 0 ? 2 : 0);
    status_->setText(tr("time %1 s").arg(QLocale().toString(tEnd, 'f', 1)));
    stabilogram_->replot(QCustomPlot::rpQueuedReplot);
    series_->replot(QCustomPlot::rpQueuedReplot);
    ++replots_;
}

}  // namespace swaylab
