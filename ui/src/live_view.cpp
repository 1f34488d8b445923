#include "swaylab/ui/live_view.h"

#include <qcustomplot.h>

#include <QHBoxLayout>
#include <QVBoxLayout>

#include "swaylab/ui/acquisition_session.h"

namespace swaylab {

LiveView::LiveView(QWidget* parent) : QWidget(parent) {
    stabilogram_ = new QCustomPlot(this);
    stabilogram_->setObjectName("stabilogram");
    stabilogram_->setAccessibleName(tr("COP stabilogram"));
    stabilogram_->xAxis->setLabel(tr("ML [mm] (right +)"));
    stabilogram_->yAxis->setLabel(tr("AP [mm] (anterior +)"));
    stabilogram_->xAxis->setRange(-40, 40);
    stabilogram_->yAxis->setRange(-40, 40);
    stabilogram_->setMinimumSize(320, 320);
    trail_ = new QCPCurve(stabilogram_->xAxis, stabilogram_->yAxis);
    // Live plots redraw 30 times a second: cosmetic 1-px pens and no antialiasing on the data keep
    // Qt's raster engine on its fast line path (wide antialiased pens cost ~40 % of a core).
    QPen trailPen(QColor(30, 90, 200), 0);
    trailPen.setCosmetic(true);
    trail_->setPen(trailPen);
    stabilogram_->setNotAntialiasedElements(QCP::aePlottables);
    trail_->setName(tr("COP"));

    series_ = new QCustomPlot(this);
    series_->setObjectName("timeseries");
    series_->setAccessibleName(tr("COP time series"));
    series_->plotLayout()->clear();
    for (int i = 0; i < 2; ++i) {
        auto* rect = new QCPAxisRect(series_);
        series_->plotLayout()->addElement(i, 0, rect);
        rect->axis(QCPAxis::atLeft)->setLabel(i == 0 ? tr("AP [mm]") : tr("ML [mm]"));
        rect->axis(QCPAxis::atBottom)->setLabel(tr("time [s]"));
        auto* g = series_->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
        QPen pen(i == 0 ? QColor(200, 60, 40) : QColor(40, 140, 60), 0);
        pen.setCosmetic(true);
        g->setPen(pen);
    }
    series_->setMinimumSize(420, 320);
    series_->setNotAntialiasedElements(QCP::aePlottables);

    status_ = new QLabel(tr("No device running"), this);
    status_->setObjectName("liveStatus");
    auto* plots = new QHBoxLayout;
    plots->addWidget(stabilogram_, 1);
    plots->addWidget(series_, 2);
    auto* lay = new QVBoxLayout(this);
    lay->addLayout(plots, 1);
    lay->addWidget(status_);
}

void LiveView::attach(AcquisitionSession* s) {
    session_ = s;
    connect(s, &AcquisitionSession::updated, this, &LiveView::refresh);
}

int LiveView::trailPoints() const {
    return trail_->data()->size();
}

void LiveView::refresh() {
    if (!session_) return;
    const LiveSeries& c = session_->cop();
    const int n = static_cast<int>(c.t.size());
    if (n == 0) return;
    // Trail: the last 10 s of COP (mm), relative to the first sample's mean position.
    QVector<double> idx, x, y, t, ap, ml;
    const double tEnd = c.t.back();
    const int trailStart = [&] {
        int i = n - 1;
        while (i > 0 && c.t[static_cast<std::size_t>(i - 1)] >= tEnd - 10.0) --i;
        return i;
    }();
    for (int i = trailStart; i < n; ++i) {
        idx.push_back(i);
        x.push_back(c.ml[static_cast<std::size_t>(i)] * 1e3);
        y.push_back(c.ap[static_cast<std::size_t>(i)] * 1e3);
    }
    trail_->setData(idx, x, y, true);
    for (int i = 0; i < n; ++i) {
        t.push_back(c.t[static_cast<std::size_t>(i)]);
        ap.push_back(c.ap[static_cast<std::size_t>(i)] * 1e3);
        ml.push_back(c.ml[static_cast<std::size_t>(i)] * 1e3);
    }
    series_->graph(0)->setData(t, ap, true);
    series_->graph(1)->setData(t, ml, true);
    const double t0 = std::max(0.0, tEnd - 60.0);
    for (int i = 0; i < 2; ++i) {
        auto* rect = series_->axisRect(i);
        rect->axis(QCPAxis::atBottom)->setRange(t0, std::max(t0 + 10.0, tEnd));
        series_->graph(i)->rescaleValueAxis(false, true);
        auto* va = rect->axis(QCPAxis::atLeft);
        if (va->range().size() < 10) va->setRange(va->range().center() - 5, va->range().center() + 5);
    }
    // Keep the stabilogram square and centred on the trail.
    bool ok = false;
    const QCPRange rx = trail_->getKeyRange(ok), ry = trail_->getValueRange(ok);
    const double half = std::max({20.0, rx.size() * 0.6, ry.size() * 0.6});
    stabilogram_->xAxis->setRange(rx.center() - half, rx.center() + half);
    stabilogram_->yAxis->setRange(ry.center() - half, ry.center() + half);
    // 1 mm is the same length on both axes, so the sway's shape is not distorted.
    stabilogram_->yAxis->setScaleRatio(stabilogram_->xAxis, 1.0);
    status_->setText(tr("t = %1 s   load %2 N   dropped %3 samples")
                         .arg(tEnd, 0, 'f', 1)
                         .arg(session_->lastLoadN(), 0, 'f', 0)
                         .arg(session_->droppedSamples()));
    stabilogram_->replot(QCustomPlot::rpQueuedReplot);
    series_->replot(QCustomPlot::rpQueuedReplot);
    ++replots_;
}

}  // namespace swaylab
