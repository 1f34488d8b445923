// The report's plots as images (also the review screen's exports): the stabilogram with its 95 %
// ellipse, the COP and COM series, the visit's summary chart against the norms, and the limits of
// stability.
#include "swaylab/ui/report.h"

#include <QAbstractTextDocumentLayout>
#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDate>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>
#include <QPdfWriter>
#include <QRegularExpression>
#include <QTextBlock>
#include <QTextCursor>
#include <QTextDocument>
#include <QUrl>
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "swaylab/core/dsp.h"
#include "swaylab/core/los.h"
#include "swaylab/core/version.h"
#include "swaylab/storage/trial_file.h"
#include "swaylab/ui/measure_text.h"

namespace swaylab {

namespace {

// Starts painting `img` (filled white) with the report's font at `fontPx` pixels; returns the font.
QFont beginPlot(QImage& img, QPainter& p, int fontPx) {
    img.fill(Qt::white);
    p.begin(&img);
    p.setRenderHint(QPainter::Antialiasing);
    QFont f("DejaVu Sans");
    f.setPixelSize(fontPx);
    p.setFont(f);
    return f;
}

// Axis ticks at 1, 2 or 5 × 10^k.
double niceStep(double range, int ticks) {
    const double raw = range / std::max(1, ticks);
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * p >= raw) return m * p;
    return 10 * p;
}

void drawAxes(QPainter& p, const QRectF& r, double x0, double x1, double y0, double y1, const QString& xl,
              const QString& yl) {
    p.setPen(QPen(QColor(200, 200, 200), 0));
    const double sx = niceStep(x1 - x0, 5), sy = niceStep(y1 - y0, 5);
    const double fh = QFontMetricsF(p.font()).height();
    auto X = [&](double x) { return r.left() + (x - x0) / (x1 - x0) * r.width(); };
    auto Y = [&](double y) { return r.bottom() - (y - y0) / (y1 - y0) * r.height(); };
    for (double x = std::ceil(x0 / sx) * sx; x <= x1 + 1e-9; x += sx) {
        p.setPen(QPen(QColor(225, 225, 225), 0));
        p.drawLine(QPointF(X(x), r.top()), QPointF(X(x), r.bottom()));
        p.setPen(Qt::black);
        p.drawText(QRectF(X(x) - 3 * fh, r.bottom() + 2, 6 * fh, fh), Qt::AlignHCenter | Qt::AlignTop,
                   localNumber(x, 'g', 4));
    }
    for (double y = std::ceil(y0 / sy) * sy; y <= y1 + 1e-9; y += sy) {
        p.setPen(QPen(QColor(225, 225, 225), 0));
        p.drawLine(QPointF(r.left(), Y(y)), QPointF(r.right(), Y(y)));
        p.setPen(Qt::black);
        p.drawText(QRectF(r.left() - 2.8 * fh, Y(y) - fh / 2, 2.6 * fh, fh),
                   Qt::AlignRight | Qt::AlignVCenter, localNumber(y, 'g', 4));
    }
    p.setPen(QPen(Qt::black, 0));
    p.setBrush(Qt::NoBrush);
    p.drawRect(r);
    p.drawText(QRectF(r.left(), r.bottom() + 1.1 * fh, r.width(), fh), Qt::AlignHCenter | Qt::AlignTop, xl);
    p.save();
    p.translate(r.left() - 2.9 * fh, r.center().y());
    p.rotate(-90);
    p.drawText(QRectF(-r.height() / 2, -fh, r.height(), fh), Qt::AlignCenter, yl);
    p.restore();
}

// A polyline through the points that exist (gaps where `at` gives none).
template <class F>
QPainterPath polyline(std::size_t n, F at) {
    QPainterPath path;
    bool started = false;
    for (std::size_t i = 0; i < n; ++i) {
        const std::optional<QPointF> q = at(i);
        if (!q) {
            started = false;
            continue;
        }
        if (!started)
            path.moveTo(*q), started = true;
        else
            path.lineTo(*q);
    }
    return path;
}

}  // namespace

QImage stabilogramImage(const TrialResult& r, const Conventions& c, QSize size, bool cm) {
    QImage img(size, QImage::Format_RGB32);
    QPainter p;
    const QFont f = beginPlot(img, p, std::max(10, size.height() / 28));
    const DisplayValue length = displayValue(1.0, "m", cm);  // [m] → mm or cm
    const double k = length.value;
    const QString& u = length.unit;
    const Series& ap = r.cop.ap;
    const Series& ml = r.cop.ml;
    const Ellipse e = ellipse95(ap, ml, c);
    double half = 0;
    const double ca = e.valid ? e.centre_ap : 0, cm_ = e.valid ? e.centre_ml : 0;
    for (std::size_t i = 0; i < ap.size(); ++i)
        if (std::isfinite(ap[i]) && std::isfinite(ml[i]))
            half = std::max({half, std::abs(ap[i] - ca), std::abs(ml[i] - cm_)});
    half = std::max(half * 1.1, 0.005) * k;
    const double fh = QFontMetricsF(f).height();
    const double side = std::min(size.width() - 4.6 * fh, size.height() - 3.0 * fh);
    const QRectF plot(4.1 * fh, 0.5 * fh, side, side);
    // About the mean (the ellipse's centre), as the series beside it: an imported plate's COP may sit
    // anywhere in its lab frame.
    const double x0 = -half, x1 = half, y0 = -half, y1 = half;
    drawAxes(p, plot, x0, x1, y0, y1, QObject::tr("ML [%1], mean removed (right +)").arg(u),
             QObject::tr("AP [%1], mean removed (anterior +)").arg(u));
    auto X = [&](double x) { return plot.left() + ((x - cm_) * k - x0) / (x1 - x0) * plot.width(); };
    auto Y = [&](double y) { return plot.bottom() - ((y - ca) * k - y0) / (y1 - y0) * plot.height(); };
    p.setClipRect(plot);
    const QPainterPath path = polyline(ap.size(), [&](std::size_t i) {
        return std::isfinite(ap[i]) && std::isfinite(ml[i])
                   ? std::optional<QPointF>(QPointF(X(ml[i]), Y(ap[i])))
                   : std::nullopt;
    });
    p.setPen(QPen(QColor(30, 90, 200), 1.2));
    p.drawPath(path);
    if (e.valid) {
        p.save();
        p.translate(X(e.centre_ml), Y(e.centre_ap));
        p.rotate(-e.angle * 180.0 / 3.14159265358979323846);
        const double sa = e.a * k / (x1 - x0) * plot.width(), sb = e.b * k / (y1 - y0) * plot.height();
        p.setPen(QPen(QColor(200, 40, 40), 2));
        p.drawEllipse(QPointF(0, 0), sa, sb);
        p.restore();
    }
    p.setClipping(false);
    p.setPen(QColor(200, 40, 40));
    p.drawText(QRectF(plot.left() + 6, plot.top() + 4, plot.width() - 12, fh), Qt::AlignLeft,
               QObject::tr("95 % ellipse (%1)").arg(termLabel(QString::fromLatin1(toString(c.ellipse)))));
    return img;
}

QImage timeSeriesImage(const TrialResult& r, QSize size, bool cm) {
    QImage img(size, QImage::Format_RGB32);
    QPainter p;
    const QFont f = beginPlot(img, p, std::max(10, size.height() / 30));
    const DisplayValue length = displayValue(1.0, "m", cm);  // [m] → mm or cm
    const double k = length.value;
    const QString& u = length.unit;
    const std::size_t n = r.cop.ap.size();
    const double fs = r.fs > 0 ? r.fs : 100.0;
    const double T = static_cast<double>(n) / fs;
    const ComEstimate* com = r.com.empty() ? nullptr : &r.com.front();
    for (int axis = 0; axis < 2; ++axis) {
        const Series& x = axis == 0 ? r.cop.ap : r.cop.ml;
        const double fh = QFontMetricsF(f).height();
        const double h = size.height() / 2.0;
        const QRectF plot(4.1 * fh, 0.3 * fh + axis * h, size.width() - 4.6 * fh, h - 2.7 * fh);
        double lo = 1e300, hi = -1e300, mean = 0;
        std::size_t cnt = 0;
        for (double v : x)
            if (std::isfinite(v)) mean += v, ++cnt;
        mean = cnt ? mean / static_cast<double>(cnt) : 0;
        for (double v : x)
            if (std::isfinite(v)) lo = std::min(lo, (v - mean) * k), hi = std::max(hi, (v - mean) * k);
        if (!(hi > lo)) lo = -1, hi = 1;
        const double pad = 0.1 * (hi - lo);
        lo -= pad, hi += pad;
        // Time in the recording: a trial analysed from its longest valid stretch (or trimmed) starts
        // at start_time, as in the review screen and the quality flags' times.
        drawAxes(p, plot, r.start_time, r.start_time + std::max(1.0, T), lo, hi, QObject::tr("time [s]"),
                 axis == 0 ? QObject::tr("AP [%1], mean removed").arg(u)
                           : QObject::tr("ML [%1], mean removed").arg(u));
        p.setClipRect(plot);
        auto draw = [&](const Series& s, const QColor& c, double w) {
            const QPainterPath path = polyline(s.size(), [&](std::size_t i) {
                if (!std::isfinite(s[i])) return std::optional<QPointF>();
                return std::optional<QPointF>(
                    QPointF(plot.left() + (static_cast<double>(i) / fs) / std::max(1.0, T) * plot.width(),
                            plot.bottom() - ((s[i] - mean) * k - lo) / (hi - lo) * plot.height()));
            });
            p.setPen(QPen(c, w));
            p.drawPath(path);
        };
        draw(x, axis == 0 ? QColor(200, 60, 40) : QColor(40, 140, 60), 1.0);
        if (com) draw(axis == 0 ? com->ap : com->ml, QColor(220, 110, 0), 2.0);
        p.setClipping(false);
        p.setPen(Qt::black);
        p.drawText(QRectF(plot.left() + 6, plot.top() + 2, plot.width() - 12, fh), Qt::AlignRight,
                   com ? QObject::tr("COP (thin), COM %1 (thick)").arg(QString::fromStdString(com->method))
                       : QObject::tr("COP"));
    }
    return img;
}

QImage summaryChartImage(const ReportData& d, QSize size) {
    QImage img(size, QImage::Format_RGB32);
    QPainter p;
    const QFont f = beginPlot(img, p, std::max(12, size.width() / 70));
    const double fh = QFontMetricsF(f).height();
    struct Row {
        QString label, value;
        double percentile;
        bool beyond;
        NormBand band;
    };
    std::vector<std::pair<QString, std::vector<Row>>> groups;
    for (const auto& rc : d.conditions) {
        std::vector<Row> rows;
        for (const auto& m : rc.measures)
            if (m.norm && !m.norm->refused && m.norm->percentile && m.value)
                rows.push_back({m.name, localNumber(*m.value, 'g', 3) + ' ' + m.unit, *m.norm->percentile,
                                m.norm->beyondTable, m.norm->band});
        if (!rows.empty()) groups.emplace_back(rc.label, std::move(rows));
    }
    const double left = size.width() * 0.42, right = size.width() - 2 * fh;
    const double rowH = 1.7 * fh;
    double y = 1.6 * fh;
    // The percentile scale and its bands, once at the top.
    auto X = [&](double pc) { return left + pc / 100.0 * (right - left); };
    p.setPen(Qt::black);
    for (int pc : {0, 25, 50, 75, 95})
        p.drawText(QRectF(X(pc) - 2 * fh, 0.2 * fh, 4 * fh, fh), Qt::AlignHCenter,
                   QStringLiteral("P%1").arg(pc));
    for (const auto& [label, rows] : groups) {
        QFont b = f;
        b.setBold(true);
        p.setFont(b);
        p.drawText(QRectF(0, y, size.width(), fh), Qt::AlignLeft | Qt::AlignVCenter, label);
        p.setFont(f);
        y += 1.2 * fh;
        for (const Row& r : rows) {
            const QRectF bar(left, y + 0.2 * fh, right - left, rowH - 0.5 * fh);
            p.setPen(Qt::NoPen);
            p.setBrush(QColor(216, 240, 216));
            p.drawRect(QRectF(X(0), bar.top(), X(75) - X(0), bar.height()));
            p.setBrush(QColor(251, 232, 176));
            p.drawRect(QRectF(X(75), bar.top(), X(95) - X(75), bar.height()));
            p.setBrush(QColor(244, 192, 192));
            p.drawRect(QRectF(X(95), bar.top(), X(100) - X(95), bar.height()));
            p.setPen(QPen(QColor(120, 120, 120), 1));
            p.setBrush(Qt::NoBrush);
            p.drawRect(bar);
            p.drawLine(QPointF(X(50), bar.top()), QPointF(X(50), bar.bottom()));
            // The patient: a marker at the percentile (an arrow head past the table's range).
            const double x = X(r.beyond ? (r.percentile >= 50 ? 99 : 1) : r.percentile);
            p.setPen(QPen(Qt::black, 2));
            p.setBrush(r.band == NormBand::Outside ? QColor(190, 30, 30) : QColor(30, 60, 140));
            p.drawEllipse(QPointF(x, bar.center().y()), 0.35 * fh, 0.35 * fh);
            p.setPen(Qt::black);
            p.drawText(QRectF(fh, y, left - 2 * fh, rowH), Qt::AlignLeft | Qt::AlignVCenter,
                       QStringLiteral("%1: %2").arg(r.label, r.value));
            y += rowH;
        }
        y += 0.4 * fh;
    }
    return img.copy(0, 0, size.width(), std::min(size.height(), static_cast<int>(y + fh)));
}

QImage losImage(const ReportLos& l, QSize size) {
    QImage img(size, QImage::Format_RGB32);
    QPainter p;
    const QFont f = beginPlot(img, p, std::max(10, size.height() / 28));
    const double fh = QFontMetricsF(f).height();
    const double side = std::min(size.width() - 4.6 * fh, size.height() - 3.0 * fh);
    const QRectF plot(4.1 * fh, 0.5 * fh, side, side);
    const double lim = 10.0;  // [°]
    drawAxes(p, plot, -lim, lim, -lim, lim, QObject::tr("ML [°] (right +)"),
             QObject::tr("AP [°] (anterior +)"));
    auto X = [&](double ml) { return plot.left() + (ml + lim) / (2 * lim) * plot.width(); };
    auto Y = [&](double ap) { return plot.bottom() - (ap + lim) / (2 * lim) * plot.height(); };
    p.setClipRect(plot);
    const TrialResult& r = l.plotted;
    if (!r.com.empty() && r.pendulum) {
        Series ap, ml;
        comAngles(r.com.front().ap, r.com.front().ml, r.pendulum->d_m, ap, ml);
        const double map = dsp::mean(ap), mml = dsp::mean(ml);
        const QPainterPath path = polyline(ap.size(), [&](std::size_t i) {
            return std::isfinite(ap[i]) && std::isfinite(ml[i])
                       ? std::optional<QPointF>(QPointF(X(ml[i] - mml), Y(ap[i] - map)))
                       : std::nullopt;
        });
        p.setPen(QPen(QColor(30, 90, 200), 1.2));
        p.drawPath(path);
    }
    p.setPen(QPen(QColor(200, 40, 40), 2));
    p.setBrush(QColor(255, 230, 230));
    for (const LosTarget& t : losTargets(LosLimits{}, 100.0))
        p.drawEllipse(QPointF(X(t.ml_deg), Y(t.ap_deg)), 0.5 * fh, 0.5 * fh);
    return img;
}

}  // namespace swaylab
