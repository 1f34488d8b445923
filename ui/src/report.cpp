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

#include "swaylab/core/version.h"
#include "swaylab/storage/trial_file.h"
#include "swaylab/ui/measure_text.h"

namespace swaylab {

namespace {

// The measures of the report, in order. The first three have published norms (BDS/PDS).
const std::vector<std::string> kReportMeasures = {
    "cop.ellipse_area_95",  "cop.mean_velocity",    "cop.mean_power_frequency",
    "cop.mean_velocity.ap", "cop.mean_velocity.ml", "cop.rms.ap",
    "cop.rms.ml",           "cop.range.ap",         "cop.range.ml",
    "cop.path_length",      "cop.f95.ap",           "cop.f95.ml",
    "com.equilibrium_score"};

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

Conventions conventionsFrom(const std::vector<std::pair<std::string, std::string>>& d) {
    try {
        return Conventions::fromDescription(d);
    } catch (const std::exception&) {
        return Conventions{};
    }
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
    img.fill(Qt::white);
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);
    QFont f("DejaVu Sans");
    f.setPixelSize(std::max(10, size.height() / 28));
    p.setFont(f);
    const double k = cm ? 100.0 : 1000.0;
    const QString u = cm ? QStringLiteral("cm") : QStringLiteral("mm");
    const Series& ap = r.cop.ap;
    const Series& ml = r.cop.ml;
    const Ellipse e = ellipse95(ap, ml, c);
    double half = 0;
    const double ca = e.valid ? e.centre_ap : 0, cm_ = e.valid ? e.centre_ml : 0;
    for (std::size_t i = 0; i < ap.size(); ++i)
        if (std::isfinite(ap[i]) && std::isfinite(ml[i]))
            half = std::max({half, std::abs(ap[i] - ca), std::abs(ml[i] - cm_)});
    half = std::max(half * 1.1, cm ? 0.005 : 0.005) * k;
    const double fh = QFontMetricsF(f).height();
    const double side = std::min(size.width() - 4.6 * fh, size.height() - 3.0 * fh);
    const QRectF plot(4.1 * fh, 0.5 * fh, side, side);
    const double x0 = cm_ * k - half, x1 = cm_ * k + half, y0 = ca * k - half, y1 = ca * k + half;
    drawAxes(p, plot, x0, x1, y0, y1, QObject::tr("ML [%1] (right +)").arg(u),
             QObject::tr("AP [%1] (anterior +)").arg(u));
    auto X = [&](double x) { return plot.left() + (x * k - x0) / (x1 - x0) * plot.width(); };
    auto Y = [&](double y) { return plot.bottom() - (y * k - y0) / (y1 - y0) * plot.height(); };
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
    img.fill(Qt::white);
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);
    QFont f("DejaVu Sans");
    f.setPixelSize(std::max(10, size.height() / 30));
    p.setFont(f);
    const double k = cm ? 100.0 : 1000.0;
    const QString u = cm ? QStringLiteral("cm") : QStringLiteral("mm");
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

ReportData buildReport(const Study& study, qint64 patientId, const QString& dayIn, const ReportOptions& opt) {
    const auto pt = study.patient(patientId);
    if (!pt) throw std::runtime_error("report: no patient with id " + std::to_string(patientId));
    const auto all = study.listTrials(patientId);
    if (all.empty()) throw std::runtime_error("report: patient " + pt->name.toStdString() + " has no trials");
    QString day = dayIn;
    if (day.isEmpty())
        for (const auto& t : all) day = std::max(day, t.recorded_utc.left(10));
    ReportData d;
    d.patient = *pt;
    d.visitDate = day;
    d.version = QString::fromLatin1(kVersion);
    d.age = ageYears(pt->birth_date, QDate::fromString(day, Qt::ISODate));
    if (opt.anonymised) {
        const QByteArray h =
            QCryptographicHash::hash((pt->mrn + pt->name).toUtf8(), QCryptographicHash::Sha256);
        d.displayName = QObject::tr("Patient %1").arg(QString::fromLatin1(h.toHex().left(8)).toUpper());
    } else {
        d.displayName = pt->name;
    }
    std::vector<NormTable> tables;
    try {
        tables = builtinNormTables();
    } catch (const std::exception&) {
    }
    const NormTable* norms = nullptr;
    for (const auto& t : tables)
        if (t.id == opt.normsId) norms = &t;
    if (norms) d.normsCitation = norms->citation, d.normsName = norms->name;
    QStringList examiners, protocols;
    std::map<QString, std::size_t> index;
    std::vector<std::map<std::string, std::vector<double>>> values;  // per condition: measure → trials
    for (const auto& t : all) {
        if (t.recorded_utc.left(10) != day) continue;
        if (!protocols.contains(t.protocol)) protocols << t.protocol;
        if (t.review_status == QLatin1String("rejected")) {
            d.quality << QObject::tr("%1, trial %2: rejected in review (%3); not used.")
                             .arg(conditionLabel(t.condition))
                             .arg(t.repetition)
                             .arg(t.review_reason);
            continue;
        }
        TrialFileContents c;
        try {
            c = readTrialFile(study.trialPath(t.uuid).toStdString());
        } catch (const std::exception& e) {
            d.quality << QObject::tr("%1: the trial file cannot be read (%2); not used.")
                             .arg(t.uuid, QString::fromStdString(e.what()));
            continue;
        }
        if (!c.info.examiner.empty() && !examiners.contains(QString::fromStdString(c.info.examiner)))
            examiners << QString::fromStdString(c.info.examiner);
        for (const QualityFlag& f : c.quality) {
            if (f.severity == Severity::Info) continue;
            const QString message = qualityText(f.text);
            const QString where = flagWhere(f.id, f.spans);
            d.quality << (where.isEmpty() ? QObject::tr("%1, trial %2: %3")
                                                .arg(conditionLabel(t.condition))
                                                .arg(t.repetition)
                                                .arg(message)
                                          : QObject::tr("%1, trial %2: %3 (%4)")
                                                .arg(conditionLabel(t.condition),
                                                     QString::number(t.repetition), message, where));
        }
        if (t.status != QLatin1String("complete")) {
            d.quality << QObject::tr("%1, trial %2: %3 (%4 s recorded); not used in the medians.")
                             .arg(conditionLabel(t.condition))
                             .arg(t.repetition)
                             .arg(t.status)
                             .arg(t.duration_s, 0, 'f', 1);
            continue;
        }
        if (!index.count(t.condition)) {
            index[t.condition] = d.conditions.size();
            ReportCondition rc;
            rc.condition = t.condition;
            rc.label = conditionLabel(t.condition);
            rc.conventions = c.conventions;
            AnalysisOptions ao;
            ao.conventions = conventionsFrom(c.conventions);
            ao.all_com_methods = false;
            rc.plotted = analyze(c.recording, ao);
            d.conditions.push_back(std::move(rc));
            values.emplace_back();
        }
        ReportCondition& rc = d.conditions[index[t.condition]];
        rc.uuids.push_back(t.uuid);
        for (const auto& sm : c.measures)
            if (sm.value) values[index[t.condition]][sm.id].push_back(*sm.value);
        // The measures present in the condition's trials, in report order.
        for (const auto& id : kReportMeasures) {
            auto it = std::find_if(rc.measures.begin(), rc.measures.end(),
                                   [&](const ReportMeasure& m) { return m.id == id; });
            const auto sm = std::find_if(c.measures.begin(), c.measures.end(),
                                         [&](const StoredMeasure& m) { return m.id == id; });
            if (sm == c.measures.end()) continue;
            if (it == rc.measures.end()) {
                ReportMeasure m;
                m.id = id;
                m.unitSi = sm->unit;
                m.name = measureName(id);
                rc.measures.push_back(m);
                it = rc.measures.end() - 1;
            }
            if (!sm->value && it->reason.english().empty()) it->reason = sm->reason;  // values: medians below
        }
    }
    if (d.conditions.empty() && d.quality.isEmpty())
        throw std::runtime_error("report: no trials of " + pt->name.toStdString() + " on " +
                                 day.toStdString());
    // Medians over the trials of each condition.
    for (std::size_t ci = 0; ci < d.conditions.size(); ++ci) {
        ReportCondition& rc = d.conditions[ci];
        for (auto& m : rc.measures) {
            const auto& v = values[ci][m.id];
            if (v.empty()) continue;
            m.valueSi = median(v);
            const DisplayValue dv = displayValue(m.valueSi, m.unitSi, opt.cm);
            m.value = dv.value;
            m.unit = dv.unit;
            if (norms && d.age >= 0 && norms->hasNorms(QString::fromStdString(m.id)))
                m.norm = compareWithNorms(*norms, QString::fromStdString(m.id), m.valueSi, d.age,
                                          rc.condition, rc.conventions);
        }
        for (auto& m : rc.measures)
            if (!m.value) {
                const DisplayValue dv = displayValue(1.0, m.unitSi, opt.cm);
                m.unit = dv.unit;
            }
    }
    // Session summary: Romberg quotients and sensory ratios of the medians.
    auto med = [&](const char* cond, const char* id) -> std::optional<double> {
        const auto it = index.find(QString::fromLatin1(cond));
        if (it == index.end()) return std::nullopt;
        for (const auto& m : d.conditions[it->second].measures)
            if (m.id == id && m.value) return m.valueSi;
        return std::nullopt;
    };
    auto ratio = [&](const QString& label, const char* num, const char* den, const char* id) {
        const auto a = med(num, id), b = med(den, id);
        if (a && b && *b > 0)
            d.ratios << QObject::tr("%1, %2: %3").arg(label, measureName(id), localNumber(*a / *b, 'f', 2));
    };
    for (const char* id : {"cop.ellipse_area_95", "cop.mean_velocity"})
        ratio(QObject::tr("Romberg quotient (eyes closed / eyes open, firm)"), "ec-firm", "eo-firm", id);
    for (const char* id : {"cop.ellipse_area_95", "cop.mean_velocity"})
        ratio(QObject::tr("Romberg quotient on foam (eyes closed / eyes open, foam)"), "ec-foam", "eo-foam",
              id);
    ratio(QObject::tr("Somatosensory ratio (mCTSIB: eyes closed firm / eyes open firm)"), "ec-firm",
          "eo-firm", "cop.mean_velocity");
    ratio(QObject::tr("Visual ratio (mCTSIB: eyes open foam / eyes open firm)"), "eo-foam", "eo-firm",
          "cop.mean_velocity");
    ratio(QObject::tr("Vestibular ratio (mCTSIB: eyes closed foam / eyes open firm)"), "ec-foam", "eo-firm",
          "cop.mean_velocity");
    for (const auto& rc : d.conditions)
        for (const auto& m : rc.measures)
            if (m.id == "com.equilibrium_score" && m.value)
                d.ratios
                    << QObject::tr("Equilibrium score, %1: %2").arg(rc.label, localNumber(*m.value, 'f', 1));
    d.examiner = !opt.examiner.isEmpty() ? opt.examiner : examiners.join(", ");
    d.protocols = protocols.join(", ");
    if (!d.conditions.empty()) {
        QStringList cs;
        for (const auto& [k, v] : d.conditions.front().conventions)
            cs << QStringLiteral("%1 = %2").arg(QString::fromStdString(k), QString::fromStdString(v));
        d.conventionsText = cs.join("; ");
    }
    return d;
}

namespace {
// The method and conventions block closes the report: when it would start on one page and end on the
// next (a sentence cut in two, a few lines alone on the last page), it starts a page of its own.
void keepMethodOnOnePage(QTextDocument& doc, const QString& headingText) {
    const double pageH = doc.pageSize().height();
    if (!(pageH > 0) || headingText.isEmpty()) return;
    QTextBlock heading;
    for (QTextBlock b = doc.lastBlock(); b.isValid() && !heading.isValid(); b = b.previous())
        if (b.text() == headingText) heading = b;
    if (!heading.isValid()) return;
    QAbstractTextDocumentLayout* layout = doc.documentLayout();
    const double top = layout->blockBoundingRect(heading).top();
    const double bottom = layout->blockBoundingRect(doc.lastBlock()).bottom();
    if (std::floor(top / pageH) == std::floor((bottom - 1) / pageH)) return;
    QTextCursor c(heading);
    QTextBlockFormat f = c.blockFormat();
    f.setPageBreakPolicy(QTextFormat::PageBreak_AlwaysBefore);
    c.setBlockFormat(f);
}
}  // namespace

int renderReport(const ReportData& d, const ReportOptions& opt, QPagedPaintDevice* dev) {
    const int dpi = dev->logicalDpiX();
    const QRectF page = dev->pageLayout().paintRectPixels(dpi);
    const double mm = dpi / 25.4;
    const double footerH = 14 * mm;
    QTextDocument doc;
    doc.documentLayout()->setPaintDevice(dev);
    doc.setDocumentMargin(0);
    QFont base("DejaVu Sans");
    base.setPointSizeF(9);
    // No ligatures: "fi" stays two letters, so that copied or extracted text reads "firm", not "ﬁrm".
    base.setStyleStrategy(QFont::PreferNoShaping);
    doc.setDefaultFont(base);
    doc.setPageSize(QSizeF(page.width(), page.height() - footerH));
    // HTML sizes are CSS pixels (1/96 in), whatever the device's resolution.
    const double imgW = page.width() * 96.0 / dpi * 0.44;
    QString h;
    h += QStringLiteral(
             "<table width='100%' cellspacing='0' cellpadding='0'><tr><td><span style='font-size:15pt; "
             "font-weight:bold; color:#1f4e8c'>%1</span></td><td align='right'>%2</td></tr></table>")
             .arg(opt.clinic.toHtmlEscaped().replace("\n", "<br>"), QObject::tr("Posturography report"));
    h += QStringLiteral("<hr>");
    h += QStringLiteral("<table width='100%' cellpadding='2'>");
    h += QObject::tr("<tr><td><b>Patient</b></td><td>%1</td><td><b>Test date</b></td><td>%2</td></tr>")
             .arg(d.displayName.toHtmlEscaped(), d.visitDate);
    if (opt.anonymised)
        h += QObject::tr("<tr><td><b>Age</b></td><td>%1 years</td><td><b>Examiner</b></td><td>%2</td></tr>")
                 .arg(d.age)
                 .arg(d.examiner.toHtmlEscaped());
    else
        h += QObject::tr(
                 "<tr><td><b>MRN</b></td><td>%1</td><td><b>Examiner</b></td><td>%2</td></tr>"
                 "<tr><td><b>Born</b></td><td>%3 (%4 years)</td><td><b>Sex</b></td><td>%5</td></tr>")
                 .arg(d.patient.mrn.toHtmlEscaped(), d.examiner.toHtmlEscaped(), d.patient.birth_date)
                 .arg(d.age)
                 .arg(d.patient.sex);
    h += QObject::tr("<tr><td><b>Height</b></td><td>%1 cm</td><td><b>Mass</b></td><td>%2 kg</td></tr>")
             .arg(d.patient.height_cm)
             .arg(d.patient.mass_kg);
    h += QObject::tr("<tr><td><b>Protocol</b></td><td colspan='3'>%1</td></tr>")
             .arg(d.protocols.toHtmlEscaped());
    h += QStringLiteral("</table>");
    int img = 0;
    for (const auto& rc : d.conditions) {
        // One condition per page: its plots and table stay together.
        if (img > 0) h += QStringLiteral("<p style='page-break-before: always'></p>");
        h += QObject::tr(
                 "<h3 style='color:#1f4e8c'>%1</h3><p>%n trial(s); values are the median of the trials, "
                 "as in the norms.</p>",
                 nullptr, static_cast<int>(rc.uuids.size()))
                 .arg(rc.label.toHtmlEscaped());
        const Conventions c = conventionsFrom(rc.conventions);
        const QString s = QStringLiteral("img://stab%1").arg(img), t = QStringLiteral("img://ts%1").arg(img);
        ++img;
        doc.addResource(QTextDocument::ImageResource, QUrl(s),
                        stabilogramImage(rc.plotted, c, QSize(900, 860), opt.cm));
        doc.addResource(QTextDocument::ImageResource, QUrl(t),
                        timeSeriesImage(rc.plotted, QSize(1100, 860), opt.cm));
        h += QStringLiteral(
                 "<table><tr><td><img src='%1' width='%3' height='%4'></td><td><img src='%2' width='%5' "
                 "height='%4'></td></tr></table>")
                 .arg(s, t)
                 .arg(imgW * 0.82)
                 .arg(imgW * 0.78)
                 .arg(imgW * 1.1);
        h += QStringLiteral(
            "<table width='100%' cellspacing='0' cellpadding='3' border='0.5' "
            "style='border-collapse:collapse'>");
        h += QObject::tr(
            "<tr style='background:#e8eef7'><th align='left'>Measure</th><th align='right'>Value</th>"
            "<th align='left'>Unit</th><th align='left'>Norm (mean ± SD)</th><th align='right'>z</th>"
            "<th align='left'>Percentile band</th></tr>");
        for (const auto& m : rc.measures) {
            QString norm, z, band, colour = QStringLiteral("#ffffff");
            if (m.norm) {
                if (m.norm->refused) {
                    band = m.norm->reason.toHtmlEscaped();
                } else {
                    norm = QStringLiteral("%1 ± %2 %3 (%4)")
                               .arg(localNumber(m.norm->norm->mean), localNumber(m.norm->norm->sd))
                               .arg(QString(m.norm->norm->unit)
                                        .replace(QStringLiteral("^2"), QStringLiteral("²")))
                               .arg(normGroupName(m.norm->group));
                    z = localNumber(*m.norm->z, 'f', 2);
                    band = bandText(m.norm->band) + QStringLiteral(" · ") + percentileText(*m.norm);
                    colour = m.norm->band == NormBand::Outside      ? QStringLiteral("#f4c0c0")
                             : m.norm->band == NormBand::Borderline ? QStringLiteral("#fbe8b0")
                                                                    : QStringLiteral("#d8f0d8");
                }
            }
            h += QStringLiteral(
                     "<tr><td style='white-space:nowrap'>%1</td><td "
                     "align='right'>%2</td><td>%3</td><td>%4</td><td align='right' "
                     "style='background:%7'>%5</td><td style='background:%7'>%6</td></tr>")
                     .arg(m.name.toHtmlEscaped(),
                          m.value ? localNumber(*m.value, 'f', std::abs(*m.value) < 10 ? 3 : 1)
                                  : QObject::tr("n/a: %1").arg(qualityText(m.reason).toHtmlEscaped()),
                          m.unit.toHtmlEscaped(), norm, z, band, colour);
        }
        h += QStringLiteral("</table>");
    }
    // Some space between the last condition's table and the headings after it (they stood right
    // under its last row).
    if (!d.conditions.empty()) h += QStringLiteral("<p style='font-size:6pt'>&nbsp;</p>");
    if (!d.ratios.isEmpty()) {
        h += QObject::tr("<h3 style='color:#1f4e8c'>Session summary</h3><ul>");
        for (const auto& r : d.ratios) h += QStringLiteral("<li>%1</li>").arg(r.toHtmlEscaped());
        h += QStringLiteral("</ul>");
    }
    h += QObject::tr("<h3 style='color:#1f4e8c'>Quality</h3>");
    if (d.quality.isEmpty()) {
        h += QObject::tr("<p>No quality flags.</p>");
    } else {
        h += QStringLiteral("<ul>");
        for (const auto& q : d.quality) h += QStringLiteral("<li>%1</li>").arg(q.toHtmlEscaped());
        h += QStringLiteral("</ul>");
    }
    const QString method =
        QObject::tr(
            "<h3 style='color:#1f4e8c'>Method</h3><p>COP from the force plate; COM by the inverted-pendulum "
            "filter; measures after Prieto et al. (1996) and Santos &amp; Duarte (2016). Norms: %1.</p>"
            "<p style='font-size:7pt'>Conventions: %2</p>")
            .arg(d.normsCitation.toHtmlEscaped(), d.conventionsText.toHtmlEscaped());
    h += method;
    doc.setHtml(h);
    // The method block kept on one page: found by its heading (as translated), the document's last
    // block with that text.
    static const QRegularExpression headingRe(QStringLiteral("<h3[^>]*>(.*?)</h3>"));
    keepMethodOnOnePage(doc, headingRe.match(method).captured(1));
    const int pages = std::max(1, doc.pageCount());
    QPainter p(dev);
    QFont ff = base;
    ff.setPointSizeF(7);
    for (int i = 0; i < pages; ++i) {
        if (i > 0) dev->newPage();
        p.save();
        p.translate(0, -i * doc.pageSize().height());
        QAbstractTextDocumentLayout::PaintContext ctx;
        ctx.clip = QRectF(0, i * doc.pageSize().height(), doc.pageSize().width(), doc.pageSize().height());
        p.setClipRect(ctx.clip);
        doc.documentLayout()->draw(&p, ctx);
        p.restore();
        p.setFont(ff);
        p.setPen(QColor(90, 90, 90));
        const QRectF foot(0, page.height() - footerH + 3 * mm, page.width(), footerH - 3 * mm);
        p.drawLine(QPointF(0, foot.top()), QPointF(page.width(), foot.top()));
        p.drawText(
            foot.adjusted(0, 1 * mm, 0, 0), Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap,
            QObject::tr("SwayLab %1 · preset %2 · COM %3 · %4")
                .arg(d.version,
                     d.conditions.empty()
                         ? QStringLiteral("-")
                         : QString::fromStdString(conventionsFrom(d.conditions.front().conventions).preset),
                     d.conditions.empty()
                         ? QStringLiteral("-")
                         : QString::fromLatin1(
                               toString(conventionsFrom(d.conditions.front().conventions).com_method)),
                     d.normsName));
        p.drawText(foot.adjusted(0, 1 * mm, 0, 0), Qt::AlignRight | Qt::AlignTop,
                   QObject::tr("Page %1 of %2").arg(i + 1).arg(pages));
    }
    return pages;
}

int writeReportPdf(const ReportData& d, const ReportOptions& opt, const QString& path) {
    const QString tmp = path + QStringLiteral(".part");
    int pages = 0;
    {
        QPdfWriter pdf(tmp);
        if (!QFileInfo(tmp).dir().exists())
            throw std::runtime_error(path.toStdString() + ": the folder does not exist");
        pdf.setPageSize(QPageSize(QPageSize::A4));
        pdf.setPageMargins(QMarginsF(15, 12, 15, 10), QPageLayout::Millimeter);
        pdf.setResolution(300);
        pdf.setTitle(QObject::tr("Posturography report — %1").arg(d.displayName));
        pdf.setCreator(QStringLiteral("SwayLab %1").arg(d.version));
        pages = renderReport(d, opt, &pdf);
    }
    QFile t(tmp);
    if (!t.exists() || t.size() == 0)
        throw std::runtime_error(path.toStdString() + ": the PDF could not be written");
    QFile::remove(path);
    if (!QFile::rename(tmp, path)) throw std::runtime_error(path.toStdString() + ": cannot replace the file");
    return pages;
}

}  // namespace swaylab
