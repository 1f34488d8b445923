#include "swaylab/ui/los_view.h"

#include <qcustomplot.h>

#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

#include "swaylab/ui/acquisition_session.h"
#include "swaylab/ui/measure_text.h"
#include "swaylab/ui/plot_style.h"
#include "swaylab/ui/square_box.h"

namespace swaylab {

namespace {
constexpr double kRad = 180.0 / 3.14159265358979323846;
}  // namespace

LosView::LosView(QWidget* parent) : QWidget(parent) {
    setObjectName("losView");
    plot_ = new QCustomPlot(this);
    plot_->setObjectName("losPlot");
    plot_->setAccessibleName(tr("Limits of stability targets"));
    plot_->xAxis->setLabel(tr("ML sway angle [°] (right +)"));
    plot_->yAxis->setLabel(tr("AP sway angle [°] (anterior +)"));
    plot_->xAxis->setRange(-10, 10);
    plot_->yAxis->setRange(-7, 13);
    plot_->setMinimumSize(300, 300);
    limits_ = new QCPCurve(plot_->xAxis, plot_->yAxis);
    limits_->setPen(QPen(QColor(120, 120, 120), 1.5, Qt::DashLine));
    limits_->setName(tr("theoretical limits (Nashner 1993)"));
    trail_ = new QCPCurve(plot_->xAxis, plot_->yAxis);  // a path, not a function of ml
    trail_->setPen(QPen(QColor(220, 110, 0, 160), 1.5));
    trail_->setName(tr("COM path"));
    cursor_ = plot_->addGraph();
    cursor_->setLineStyle(QCPGraph::lsNone);
    cursor_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, QColor(220, 110, 0), 16));
    cursor_->setName(tr("COM"));
    legendBelow(plot_, font(), 2);
    auto* centre = new QCPItemEllipse(plot_);
    centre->topLeft->setCoords(-0.6, 0.6);
    centre->bottomRight->setCoords(0.6, -0.6);
    centre->setPen(QPen(QColor(80, 80, 80), 1));
    for (auto*& t : targetItems_) {
        t = new QCPItemEllipse(plot_);
        t->setPen(QPen(QColor(40, 90, 160), 2));
        t->setBrush(QColor(40, 90, 160, 40));
    }
    prompt_ = new QLabel(
        tr("Targets appear one at a time. Lean towards the lit target, hold, and come back."), this);
    prompt_->setObjectName("losPrompt");
    prompt_->setWordWrap(true);
    QFont f = prompt_->font();
    f.setPointSizeF(f.pointSizeF() * 1.3);
    prompt_->setFont(f);
    table_ = new QTableWidget(0, 6, this);
    table_->setObjectName("losResults");
    table_->setAccessibleName(tr("Limits of stability results per direction"));
    // NeuroCom's abbreviations, with the full names as tooltips.
    const QStringList full = {tr("Direction"),
                              tr("Reaction time [s]"),
                              tr("Movement velocity [°/s]"),
                              tr("Endpoint excursion [% of limit]"),
                              tr("Maximum excursion [% of limit]"),
                              tr("Directional control [%]")};
    const QStringList abbrev = {tr("Direction"), tr("RT [s]"),  tr("MVL [°/s]"),
                                tr("EPE [%]"),   tr("MXE [%]"), tr("DCL [%]")};
    for (int c = 0; c < 6; ++c) {
        auto* h = new QTableWidgetItem(abbrev[c]);
        h->setToolTip(full[c]);
        table_->setHorizontalHeaderItem(c, h);
    }
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    auto* lay = new QVBoxLayout(this);
    lay->addWidget(prompt_);
    lay->addWidget(new SquareBox(plot_, this), 3);
    lay->addWidget(table_, 2);
    table_->setMinimumHeight(200);
    setTargets(losTargets(LosLimits{}, 100));
}

void LosView::attach(AcquisitionSession* s) {
    session_ = s;
    connect(s, &AcquisitionSession::updated, this, &LosView::refresh);
}

void LosView::setTargets(const std::array<LosTarget, 8>& t) {
    targets_ = t;
    const double r = 0.9;  // target radius [°]
    for (std::size_t i = 0; i < 8; ++i) {
        targetItems_[i]->topLeft->setCoords(t[i].ml_deg - r, t[i].ap_deg + r);
        targetItems_[i]->bottomRight->setCoords(t[i].ml_deg + r, t[i].ap_deg - r);
    }
    // The limit contour: the ellipse quadrants through the theoretical limits.
    const LosLimits lim;
    QVector<double> x, y;
    for (int k = 0; k <= 360; k += 3) {
        const double a = k / kRad, ca = std::cos(a), sa = std::sin(a);
        const double la = ca >= 0 ? lim.anterior_deg : lim.posterior_deg,
                     lm = sa >= 0 ? lim.right_deg : lim.left_deg;
        const double rr = 1.0 / std::sqrt(std::pow(ca / la, 2) + std::pow(sa / lm, 2));
        x << rr * sa;
        y << rr * ca;
    }
    limits_->setData(x, y);
    plot_->replot();
}

void LosView::setActiveTarget(int i) {
    if (i >= 0 && active_ < 0 && !centred_ && session_ && !session_->com().ap.empty()) {
        centreAp_ = session_->com().ap.back();
        centreMl_ = session_->com().ml.back();
        centred_ = true;
    }
    active_ = i;
    for (int k = 0; k < 8; ++k) {
        const bool on = k == i;
        targetItems_[static_cast<std::size_t>(k)]->setBrush(on ? QColor(0, 170, 60, 200)
                                                               : QColor(40, 90, 160, 40));
        targetItems_[static_cast<std::size_t>(k)]->setPen(
            QPen(on ? QColor(0, 120, 40) : QColor(40, 90, 160), on ? 3 : 2));
    }
    prompt_->setText(i >= 0 ? tr("Lean towards the green target: %1.")
                                  .arg(losDirectionLabel(targets_[static_cast<std::size_t>(i)].id))
                            : tr("Come back to the centre and stand still."));
    plot_->replot(QCustomPlot::rpQueuedReplot);
}

void LosView::refresh() {
    if (!session_ || !isVisible()) return;
    const LiveSeries& m = session_->com();
    if (m.t.empty()) return;
    if (!centred_) {
        centreAp_ = m.ap.back();
        centreMl_ = m.ml.back();
    }
    const double tEnd = m.t.back();
    QVector<double> x, y;
    for (std::size_t i = 0; i < m.t.size(); ++i) {
        if (m.t[i] < tEnd - 3.0) continue;
        x << std::atan2(m.ml[i] - centreMl_, d_) * kRad;
        y << std::atan2(m.ap[i] - centreAp_, d_) * kRad;
    }
    trail_->setData(x, y);
    if (!x.isEmpty()) cursor_->setData(QVector<double>{x.back()}, QVector<double>{y.back()});
    plot_->yAxis->setScaleRatio(plot_->xAxis, 1.0);
    plot_->replot(QCustomPlot::rpQueuedReplot);
}

void LosView::showResults(const std::vector<LosDirectionResult>& r) {
    table_->setRowCount(0);
    auto cell = [](const std::optional<double>& v, int prec) {
        auto* it = new QTableWidgetItem(v ? QString::number(*v, 'f', prec) : QStringLiteral("—"));
        it->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        return it;
    };
    std::array<double, 5> sum{};
    std::array<int, 5> cnt{};
    for (const auto& d : r) {
        const int row = table_->rowCount();
        table_->insertRow(row);
        auto* name = new QTableWidgetItem(losDirectionLabel(d.target.id));
        if (!d.reason.empty()) name->setToolTip(qualityText(d.reason));
        table_->setItem(row, 0, name);
        const std::array<std::optional<double>, 5> v = {d.reaction_time_s, d.movement_velocity_deg_s,
                                                        d.endpoint_excursion_pct, d.maximum_excursion_pct,
                                                        d.directional_control_pct};
        for (int c = 0; c < 5; ++c) {
            table_->setItem(row, c + 1, cell(v[static_cast<std::size_t>(c)], c == 0 ? 2 : 1));
            if (v[static_cast<std::size_t>(c)])
                sum[static_cast<std::size_t>(c)] += *v[static_cast<std::size_t>(c)],
                    ++cnt[static_cast<std::size_t>(c)];
        }
    }
    const int row = table_->rowCount();
    table_->insertRow(row);
    auto* comp = new QTableWidgetItem(tr("Composite (mean)"));
    QFont f = comp->font();
    f.setBold(true);
    comp->setFont(f);
    table_->setItem(row, 0, comp);
    for (int c = 0; c < 5; ++c) {
        const auto k = static_cast<std::size_t>(c);
        table_->setItem(row, c + 1,
                        cell(cnt[k] ? std::optional<double>(sum[k] / cnt[k]) : std::nullopt, c == 0 ? 2 : 1));
    }
    centred_ = false;
}

}  // namespace swaylab
