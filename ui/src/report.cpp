#include "swaylab/ui/report.h"
#include "swaylab/storage/atomic_file.h"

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

constexpr const char* kHeading = "color:#1f4e8c";

// The blocks of `doc` whose text is one of `headings`, in document order.
std::vector<QTextBlock> headingBlocks(const QTextDocument& doc, const QStringList& headings) {
    std::vector<QTextBlock> out;
    for (QTextBlock b = doc.begin(); b.isValid(); b = b.next())
        if (headings.contains(b.text())) out.push_back(b);
    return out;
}

// Sections kept whole where they fit on a page: a section (from its heading to the next one) that
// would start on one page and end on the next starts a page of its own instead. So conditions share
// pages where they fit, and none is cut between its plots and its table.
void keepSectionsTogether(QTextDocument& doc, const QStringList& headings) {
    const double pageH = doc.pageSize().height();
    if (!(pageH > 0)) return;
    QAbstractTextDocumentLayout* layout = doc.documentLayout();
    for (std::size_t k = 0;; ++k) {
        const std::vector<QTextBlock> hs = headingBlocks(doc, headings);  // after the last change
        if (k >= hs.size()) break;
        const QTextBlock end = k + 1 < hs.size() ? hs[k + 1].previous() : doc.lastBlock();
        const double top = layout->blockBoundingRect(hs[k]).top();
        const double bottom = layout->blockBoundingRect(end).bottom();
        if (bottom - top >= pageH || std::floor(top / pageH) == std::floor((bottom - 1) / pageH)) continue;
        QTextCursor c(hs[k]);
        QTextBlockFormat f = c.blockFormat();
        f.setPageBreakPolicy(QTextFormat::PageBreak_AlwaysBefore);
        c.setBlockFormat(f);
    }
}

QString heading(const QString& text, int level = 3) {
    return QStringLiteral("<h%1 style='%2'>%3</h%1>").arg(level).arg(kHeading, text.toHtmlEscaped());
}

QString number(const std::optional<double>& v, int decimals) {
    return v ? localNumber(*v, 'f', decimals) : QStringLiteral("—");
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
    const double cssW = page.width() * 96.0 / dpi;
    const double imgW = cssW * 0.44;
    QStringList sections;  // headings of the sections kept whole where they fit
    QString h;
    h += QStringLiteral(
             "<table width='100%' cellspacing='0' cellpadding='0'><tr><td><span style='font-size:15pt; "
             "font-weight:bold; color:#1f4e8c'>%1</span></td><td align='right'>%2</td></tr></table>")
             .arg(opt.clinic.toHtmlEscaped().replace("\n", "<br>"), QObject::tr("Posturography report"));
    h += QStringLiteral("<hr>");
    // ---- Page 1: the patient, the test, the visit at a glance, interpretation and signature.
    h += QStringLiteral("<table width='100%' cellpadding='2'>");
    h += QObject::tr("<tr><td><b>Patient</b></td><td>%1</td><td><b>Test date</b></td><td>%2</td></tr>")
             .arg(d.displayName.toHtmlEscaped(), d.visitDate);
    const QString age = d.age >= 0 ? QObject::tr("%1 years").arg(d.age) : QStringLiteral("—");
    if (opt.anonymised)
        h += QObject::tr("<tr><td><b>Age</b></td><td>%1</td><td><b>Examiner</b></td><td>%2</td></tr>")
                 .arg(age, d.examiner.toHtmlEscaped());
    else
        h += QObject::tr(
                 "<tr><td><b>MRN</b></td><td>%1</td><td><b>Examiner</b></td><td>%2</td></tr>"
                 "<tr><td><b>Born</b></td><td>%3</td><td><b>Sex</b></td><td>%4</td></tr>")
                 .arg(d.patient.mrn.toHtmlEscaped(), d.examiner.toHtmlEscaped(),
                      d.patient.birth_date.isEmpty()
                          ? QStringLiteral("—")
                          : QStringLiteral("%1 (%2)").arg(d.patient.birth_date, age),
                      d.patient.sex == "F"   ? QObject::tr("female")
                      : d.patient.sex == "M" ? QObject::tr("male")
                                             : QStringLiteral("—"));
    h += QObject::tr("<tr><td><b>Height</b></td><td>%1 cm</td><td><b>Mass</b></td><td>%2 kg</td></tr>")
             .arg(d.patient.height_cm)
             .arg(d.patient.mass_kg);
    h +=
        QObject::tr("<tr><td><b>Tests</b></td><td colspan='3'>%1</td></tr>").arg(d.protocols.toHtmlEscaped());
    h += QStringLiteral("</table>");
    h += heading(QObject::tr("The visit at a glance"));
    bool normed = false;
    for (const auto& rc : d.conditions)
        for (const auto& m : rc.measures) normed |= m.norm && !m.norm->refused && m.norm->percentile;
    if (normed) {
        const QImage chart = summaryChartImage(d, QSize(1800, 2400));
        doc.addResource(QTextDocument::ImageResource, QUrl("img://summary"), chart);
        h += QStringLiteral("<p><img src='img://summary' width='%1' height='%2'></p>")
                 .arg(cssW * 0.98)
                 .arg(cssW * 0.98 * chart.height() / chart.width());
        h += QObject::tr(
                 "<p style='font-size:7pt'>Each measure on its norm's percentile scale (%1, the patient's "
                 "age group): green within norms (to the 75th percentile), amber borderline (75th–95th), "
                 "red above norms (beyond the 95th); larger values mean more sway.</p>")
                 .arg(d.normsName.toHtmlEscaped());
    } else if (!d.conditions.empty()) {
        h += QObject::tr("<p>No measure of this visit could be compared with the norms.</p>");
    }
    if (!d.ratios.isEmpty()) {
        h += QStringLiteral("<ul>");
        for (const auto& r : d.ratios) h += QStringLiteral("<li>%1</li>").arg(r.toHtmlEscaped());
        h += QStringLiteral("</ul>");
    }
    for (const auto& l : d.los)
        h += QObject::tr(
                 "<p>Limits of stability (trial %1): reaction time %2 s, movement velocity %3 °/s, "
                 "endpoint excursion %4 %, maximum excursion %5 %, directional control %6 % "
                 "(means over the eight directions).</p>")
                 .arg(l.repetition)
                 .arg(number(l.reaction_s, 2), number(l.velocity_deg_s, 1), number(l.endpoint_pct, 0),
                      number(l.maximum_pct, 0), number(l.control_pct, 0));
    h += QObject::tr("<p><b>Interpretation</b></p>");
    if (!opt.interpretation.isEmpty())
        h += QStringLiteral("<p>%1</p>").arg(opt.interpretation.toHtmlEscaped().replace("\n", "<br>"));
    else
        for (int i = 0; i < 4; ++i)
            h += QStringLiteral(
                "<p style='font-size:6pt'>&nbsp;</p><hr style='border-top: 0.5px dotted #888'>");
    h += QObject::tr(
             "<p>&nbsp;</p><table width='100%'><tr><td>Examiner: %1</td><td>Signature: "
             "______________________</td><td align='right'>Date: ____________</td></tr></table>")
             .arg(d.examiner.toHtmlEscaped());
    h += QStringLiteral("<p style='page-break-before: always'></p>");
    // ---- The conditions, sharing pages where they fit.
    int img = 0;
    for (const auto& rc : d.conditions) {
        sections << rc.label;
        h += heading(rc.label);
        h += QObject::tr("<p>%n trial(s); values are the median of the trials, as in the norms.</p>", nullptr,
                         static_cast<int>(rc.uuids.size()));
        const Conventions c = recordedConventions(rc.conventions);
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
                 .arg(imgW * 0.47)
                 .arg(imgW * 0.45)
                 .arg(imgW * 0.63);
        h += QStringLiteral(
            "<table width='100%' cellspacing='0' cellpadding='2' border='0.5' "
            "style='border-collapse:collapse; "
            "font-size:8pt'>");
        h += QObject::tr(
            "<tr style='background:#e8eef7'><th align='left'>Measure</th><th align='right'>Value</th>"
            "<th align='left'>Unit</th><th align='left'>Norm (mean ± SD)</th><th align='right'>z</th>"
            "<th align='left'>Percentile band</th></tr>");
        QString group;  // the norm group of the condition's table, said once below it
        for (const auto& m : rc.measures) {
            QString norm, z, band, colour = QStringLiteral("#ffffff");
            if (m.norm) {
                if (m.norm->refused) {
                    band = m.norm->reason.toHtmlEscaped();
                } else {
                    // The norm in the report's units, as the value beside it.
                    const DisplayValue mean =
                        displayValue(m.norm->norm->mean * m.norm->norm->to_si, m.unitSi, opt.cm);
                    const DisplayValue sd =
                        displayValue(m.norm->norm->sd * m.norm->norm->to_si, m.unitSi, opt.cm);
                    norm =
                        QStringLiteral("%1 ± %2 %3")
                            .arg(localNumber(mean.value, 'g', 3), localNumber(sd.value, 'g', 3), mean.unit);
                    group = normGroupName(m.norm->group);
                    z = localNumber(*m.norm->z, 'f', 2);
                    band = (bandText(m.norm->band) + QStringLiteral(" · ") + percentileText(*m.norm))
                               .toHtmlEscaped();
                    colour = m.norm->band == NormBand::Outside      ? QStringLiteral("#f4c0c0")
                             : m.norm->band == NormBand::Borderline ? QStringLiteral("#fbe8b0")
                                                                    : QStringLiteral("#d8f0d8");
                }
            }
            h += QStringLiteral(
                     "<tr><td style='white-space:nowrap'>%1</td><td "
                     "align='right'>%2</td><td>%3</td><td>%4</td>"
                     "<td align='right' style='background:%7'>%5</td><td style='background:%7'>%6</td></tr>")
                     .arg(m.name.toHtmlEscaped(),
                          m.value ? localNumber(*m.value, 'f', std::abs(*m.value) < 10 ? 3 : 1)
                                  : QObject::tr("n/a: %1").arg(qualityText(m.reason).toHtmlEscaped()),
                          m.unit.toHtmlEscaped(), norm, z, band, colour);
        }
        h += QStringLiteral("</table>");
        if (!group.isEmpty())
            h += QObject::tr(
                     "<p style='font-size:7pt'>Norms: %1, %2. Bands: within norms to the 75th percentile, "
                     "borderline to the 95th, above norms beyond it.</p>")
                     .arg(group.toHtmlEscaped(), d.normsName.toHtmlEscaped());
    }
    // ---- Limits of stability.
    for (std::size_t li = 0; li < d.los.size(); ++li) {
        const ReportLos& l = d.los[li];
        const QString title = QObject::tr("Limits of stability, trial %1").arg(l.repetition);
        sections << title;
        h += heading(title);
        const QString url = QStringLiteral("img://los%1").arg(li);
        doc.addResource(QTextDocument::ImageResource, QUrl(url), losImage(l, QSize(900, 900)));
        h += QStringLiteral("<p><img src='%1' width='%2' height='%2'></p>").arg(url).arg(imgW * 0.75);
        h += QStringLiteral(
            "<table width='100%' cellspacing='0' cellpadding='2' border='0.5' "
            "style='border-collapse:collapse; font-size:8pt'>");
        h += QObject::tr(
            "<tr style='background:#e8eef7'><th align='left'>Direction</th><th>Reaction time [s]</th>"
            "<th>Movement velocity [°/s]</th><th>Endpoint excursion [%]</th><th>Maximum excursion [%]</th>"
            "<th>Directional control [%]</th></tr>");
        for (const auto& dir : l.directions)
            h +=
                QStringLiteral(
                    "<tr><td>%1</td><td align='right'>%2</td><td align='right'>%3</td><td "
                    "align='right'>%4</td>"
                    "<td align='right'>%5</td><td align='right'>%6</td></tr>")
                    .arg(dir.label.toHtmlEscaped(), number(dir.reaction_s, 2), number(dir.velocity_deg_s, 1),
                         number(dir.endpoint_pct, 0), number(dir.maximum_pct, 0), number(dir.control_pct, 0));
        h += QObject::tr(
                 "<tr style='font-weight:bold'><td>Composite (mean)</td><td align='right'>%1</td><td "
                 "align='right'>%2</td><td align='right'>%3</td><td align='right'>%4</td><td "
                 "align='right'>%5</td></tr>")
                 .arg(number(l.reaction_s, 2), number(l.velocity_deg_s, 1), number(l.endpoint_pct, 0),
                      number(l.maximum_pct, 0), number(l.control_pct, 0));
        h += QStringLiteral("</table>");
        h += QObject::tr(
            "<p style='font-size:7pt'>Targets at the theoretical limits of stability (8° anterior, "
            "4.5° posterior, 8° to each side; Nashner 1993); NeuroCom definitions of the "
            "measures.</p>");
    }
    if (!d.unconditioned.isEmpty()) {
        const QString title = QObject::tr("Trials without a condition");
        sections << title;
        h += heading(title) + QStringLiteral("<ul>");
        for (const auto& u : d.unconditioned) h += QStringLiteral("<li>%1</li>").arg(u.toHtmlEscaped());
        h += QStringLiteral("</ul>");
    }
    const QString quality = QObject::tr("Quality");
    sections << quality;
    h += heading(quality);
    if (d.quality.isEmpty()) {
        h += QObject::tr("<p>No quality flags.</p>");
    } else {
        h += QStringLiteral("<ul>");
        for (const auto& q : d.quality) h += QStringLiteral("<li>%1</li>").arg(q.toHtmlEscaped());
        h += QStringLiteral("</ul>");
    }
    const QString methodTitle = QObject::tr("Method");
    sections << methodTitle;
    h += heading(methodTitle);
    h +=
        QObject::tr(
            "<p>COP from the force plate; COM by the inverted-pendulum filter; measures after Prieto et al. "
            "(1996) and Santos &amp; Duarte (2016). Norms: %1. Percentiles from the norm subjects' own "
            "percentiles where the table has them (linear between them), else from a log-normal distribution "
            "with the table's mean and SD.</p><p style='font-size:7pt'>Conventions: %2</p>")
            .arg(d.normsCitation.toHtmlEscaped(), d.conventionsText.toHtmlEscaped());
    doc.setHtml(h);
    keepSectionsTogether(doc, sections);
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
        const Conventions first =
            d.conditions.empty() ? Conventions{} : recordedConventions(d.conditions.front().conventions);
        // The page number on the right, the rest wrapped to its left (a long preset's name ran
        // into it).
        const QString pageText = QObject::tr("Page %1 of %2").arg(i + 1).arg(pages);
        const double pageW = QFontMetricsF(ff, dev).horizontalAdvance(pageText) + 4 * mm;
        p.drawText(foot.adjusted(0, 1 * mm, -pageW, 0), Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap,
                   QObject::tr("SwayLab %1 · %2 · %3 · preset %4 · COM %5 · %6")
                       .arg(d.version, d.displayName, d.visitDate, QString::fromStdString(first.preset),
                            comMethodLabel(toString(first.com_method)), d.normsName));
        p.drawText(foot.adjusted(0, 1 * mm, 0, 0), Qt::AlignRight | Qt::AlignTop, pageText);
    }
    return pages;
}

void setUpReportPage(QPagedPaintDevice* dev) {
    dev->setPageSize(QPageSize(QPageSize::A4));
    dev->setPageMargins(QMarginsF(15, 12, 15, 10), QPageLayout::Millimeter);
}

int writeReportPdf(const ReportData& d, const ReportOptions& opt, const QString& path) {
    if (!QFileInfo(path).dir().exists())
        throw std::runtime_error(path.toStdString() + ": the folder does not exist");
    // A report holds a name, an MRN and a birth date: written owner-only (0600), synced, then
    // renamed into place; a full disk leaves no half-written file.
    int pages = 0;
    writeAtomically(path.toStdString(), [&](const std::string& tmpPath) {
        QFile f(QString::fromStdString(tmpPath));
        if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate))
            throw StorageError(tmpPath + ": cannot write: " + f.errorString().toStdString());
        f.setPermissions(QFileDevice::ReadOwner | QFileDevice::WriteOwner);
        {
            QPdfWriter pdf(&f);
            setUpReportPage(&pdf);
            pdf.setResolution(kReportDpi);
            pdf.setTitle(QObject::tr("Posturography report — %1").arg(d.displayName));
            pdf.setCreator(QStringLiteral("SwayLab %1").arg(d.version));
            pages = renderReport(d, opt, &pdf);
        }
        if (!f.flush() || f.error() != QFileDevice::NoError || f.size() == 0)
            throw StorageError(path.toStdString() +
                               ": the PDF could not be written: " + f.errorString().toStdString());
    });
    return pages;
}

}  // namespace swaylab
