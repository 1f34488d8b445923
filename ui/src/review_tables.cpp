// The review's two measure tables: the clinical view (the measures with norms as a clinician reads
// them, the visit's quotients, a limits-of-stability trial's per-direction results and plot) and
// the research set (every measure with its id, z-score and the convention footnote).
#include <QApplication>
#include <QCheckBox>
#include <QClipboard>
#include <QComboBox>
#include <QEvent>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QStackedWidget>
#include <QTabWidget>
#include <QTableWidget>

#include "swaylab/ui/clinical_measures.h"
#include "swaylab/ui/measure_text.h"
#include "swaylab/ui/report.h"
#include "swaylab/ui/review_view.h"

namespace swaylab {

namespace {
QTableWidgetItem* cell(const QString& text, bool right = false) {
    auto* it = new QTableWidgetItem(text);
    it->setToolTip(text);
    if (right) it->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    return it;
}
QColor bandColour(NormBand b) {
    return b == NormBand::Outside      ? QColor(244, 192, 192)
           : b == NormBand::Borderline ? QColor(251, 232, 176)
                                       : QColor(216, 240, 216);
}
}  // namespace

void ReviewView::fillTable() {
    table_->setRowCount(0);
    const NormTable* t = nullptr;
    for (const auto& x : tables_)
        if (x.id == norms_->currentData().toString()) t = &x;
    QStringList refused;
    for (const auto& m : file_.measures) {
        if (los_ != (m.id.rfind("los.", 0) == 0)) continue;  // an LOS trial: its own measures only
        const int row = table_->rowCount();
        table_->insertRow(row);
        table_->setItem(row, 6, new QTableWidgetItem(QString::fromStdString(m.id)));
        auto* name = new QTableWidgetItem(measureName(m.id));
        name->setToolTip(name->text());
        table_->setItem(row, 0, name);
        if (m.value) {
            const DisplayValue dv = displayValue(*m.value, m.unit, cm_);
            auto* v = new QTableWidgetItem(localNumber(dv.value, 'g', 5));
            v->setData(Qt::UserRole, dv.value);
            v->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            table_->setItem(row, 1, v);
            table_->setItem(row, 2, new QTableWidgetItem(dv.unit));
        } else {
            const QString why = qualityText(m.reason);
            auto* v = new QTableWidgetItem(tr("not computed"));
            v->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            v->setToolTip(why);
            v->setForeground(QColor(120, 120, 120));
            table_->setItem(row, 1, v);
            table_->setItem(row, 2, new QTableWidgetItem(displayValue(0.0, m.unit, cm_).unit));
            auto* note = new QTableWidgetItem(why);
            note->setToolTip(why);
            table_->setItem(row, kNoteColumn, note);
        }
        const bool normed = t && t->hasNorms(QString::fromStdString(m.id));
        if (t && normed && m.value && age_ >= 0) {
            const auto c = compareWithNorms(*t, QString::fromStdString(m.id), *m.value, age_,
                                            QString::fromStdString(file_.info.condition), file_.conventions);
            if (c.refused) {
                refused << c.reason;
                table_->setItem(row, 5, new QTableWidgetItem(tr("not compared")));
            } else {
                table_->setItem(
                    row, 3,
                    // In the user's locale, as the report gives them (one arg() call:
                    // a value is never read as a placeholder).
                    new QTableWidgetItem(QStringLiteral("%1 ± %2 %3 (%4)")
                                             .arg(localNumber(c.norm->mean), localNumber(c.norm->sd),
                                                  QString(c.norm->unit).replace("^2", "²"),
                                                  normGroupName(c.group))));
                auto* z = new QTableWidgetItem(localNumber(*c.z, 'f', 2));
                z->setData(Qt::UserRole, *c.z);
                table_->setItem(row, 4, z);
                auto* b =
                    new QTableWidgetItem(bandText(c.band) + QStringLiteral(" · ") + percentileText(c, true));
                const QColor col = c.band == NormBand::Outside      ? QColor(244, 192, 192)
                                   : c.band == NormBand::Borderline ? QColor(251, 232, 176)
                                                                    : QColor(216, 240, 216);
                z->setBackground(col);
                b->setBackground(col);
                table_->setItem(row, 5, b);
            }
        }
    }
    fitNameColumn(false);
    refused.removeDuplicates();
    normStatus_->setText(refused.isEmpty() ? (t ? tr("Norms: %1.").arg(t->citation) : QString())
                                           : refused.join("\n"));
    normStatus_->setStyleSheet(refused.isEmpty() ? QString() : QStringLiteral("color:#a00000;"));
    QStringList conv;
    for (const auto& [k, v] : file_.conventions)
        conv << QStringLiteral("%1 = %2").arg(QString::fromStdString(k), QString::fromStdString(v));
    footnote_->setText(tr("Conventions of these results: %1").arg(conv.join("; ")));
    fillClinical();
}

void ReviewView::fitNameColumn(bool onResize) {
    if (onResize && table_->columnWidth(0) != autoNameWidth_) return;  // the user's width
    const int cap = std::max(160, table_->viewport()->width() / 2);
    table_->resizeColumnToContents(0);
    autoNameWidth_ = std::min(table_->columnWidth(0), cap);
    table_->setColumnWidth(0, autoNameWidth_);
}

bool ReviewView::eventFilter(QObject* watched, QEvent* event) {
    if (watched == table_->viewport() && event->type() == QEvent::Resize && table_->rowCount() > 0)
        fitNameColumn(true);
    return QWidget::eventFilter(watched, event);
}

QString ReviewView::tableText() const {
    QStringList lines;
    QStringList head;
    for (int c = 0; c < table_->columnCount(); ++c) head << table_->horizontalHeaderItem(c)->text();
    lines << head.join('\t');
    for (int r = 0; r < table_->rowCount(); ++r) {
        QStringList cells;
        for (int c = 0; c < table_->columnCount(); ++c)
            cells << (table_->item(r, c) ? table_->item(r, c)->text() : QString());
        lines << cells.join('\t');
    }
    return lines.join('\n') + '\n';
}

void ReviewView::copyTable() {
    QApplication::clipboard()->setText(tableText());
}

void ReviewView::fillClinical() {
    clinical_->clear();
    clinical_->clearSpans();
    clinical_->setRowCount(0);
    if (los_) {
        showLos();
        return;
    }
    clinical_->setColumnCount(4);
    clinical_->setHorizontalHeaderLabels(
        {tr("Measure"), tr("Value"), tr("Norm: median (P5–P95)"), tr("Compared with the norm")});
    const NormTable* t = nullptr;
    for (const auto& x : tables_)
        if (x.id == norms_->currentData().toString()) t = &x;
    if (t) {
        const QString condition = QString::fromStdString(file_.info.condition);
        for (const ClinicalRow& r :
             clinicalRows(file_.measures, *t, age_, condition, file_.conventions, cm_)) {
            const int row = clinical_->rowCount();
            clinical_->insertRow(row);
            clinical_->setItem(row, 0, cell(r.name));
            clinical_->item(row, 0)->setData(Qt::UserRole, QString::fromStdString(r.id));
            // The unit once, with the value; the norm is in the same unit.
            clinical_->setItem(row, 1,
                               cell(r.unit.isEmpty() || r.unit == QLatin1String("1")
                                        ? r.value
                                        : QStringLiteral("%1 %2").arg(r.value, r.unit),
                                    true));
            clinical_->setItem(row, 2, cell(r.norm, true));
            // The band and, in words, what it means.
            clinical_->setItem(
                row, 3, cell(r.note.isEmpty() ? r.band : QStringLiteral("%1\n%2").arg(r.band, r.note)));
            if (r.bandKind) clinical_->item(row, 3)->setBackground(bandColour(*r.bandKind));
        }
    }
    // The visit's quotients (Romberg, the mCTSIB ratios) below, one line each, from the same trials
    // as the report's.
    if (study_)
        if (const auto row = study_->trial(uuid_)) {
            const SessionSummary sum =
                sessionSummary(study_->listTrials(row->patient_id), row->recorded_utc.left(10));
            if (!sum.quotients.empty()) {
                const int head = clinical_->rowCount();
                clinical_->insertRow(head);
                auto* title = cell(tr("This visit"));
                QFont bold = title->font();
                bold.setBold(true);
                title->setFont(bold);
                clinical_->setItem(head, 0, title);
                clinical_->setSpan(head, 0, 1, 4);
            }
            for (const SessionQuotient& q : sum.quotients) {
                const int r = clinical_->rowCount();
                clinical_->insertRow(r);
                clinical_->setItem(r, 0, cell(QStringLiteral("%1, %2").arg(q.name, measureName(q.measure))));
                clinical_->item(r, 0)->setData(Qt::UserRole, QStringLiteral("quotient"));
                clinical_->setItem(r, 1, cell(QLocale().toString(q.value, 'f', 2), true));
                clinical_->setItem(r, 3, cell(q.ratio));
            }
        }
    session_->clear();
    session_->hide();
    // The names and the notes share what the value and the norm leave, wrapped; the rows grow to it.
    clinical_->setWordWrap(true);
    for (int c : {1, 2})
        clinical_->horizontalHeader()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
    for (int c : {0, 3}) clinical_->horizontalHeader()->setSectionResizeMode(c, QHeaderView::Stretch);
    clinical_->resizeRowsToContents();
}

void ReviewView::showLos() {
    const ReportLos l = reportLos(uuid_, file_.info.repetition, file_);
    clinical_->setWordWrap(false);
    clinical_->setColumnCount(6);
    // NeuroCom's abbreviations, as on the live screen; the names in the tooltips.
    clinical_->setHorizontalHeaderLabels(
        {tr("Direction"), tr("RT [s]"), tr("MVL [°/s]"), tr("EPE [%]"), tr("MXE [%]"), tr("DCL [%]")});
    const QStringList full = {tr("Direction"),
                              tr("Reaction time [s]"),
                              tr("Movement velocity [°/s]"),
                              tr("Endpoint excursion [%]"),
                              tr("Maximum excursion [%]"),
                              tr("Directional control [%]")};
    for (int c = 0; c < 6; ++c) clinical_->horizontalHeaderItem(c)->setToolTip(full[c]);
    auto num = [](const std::optional<double>& v, int decimals) {
        return v ? QLocale().toString(*v, 'f', decimals) : QStringLiteral("—");
    };
    auto addRow = [&](const QString& label, const std::optional<double>& rt, const std::optional<double>& mvl,
                      const std::optional<double>& epe, const std::optional<double>& mxe,
                      const std::optional<double>& dcl, const QString& why) {
        const int row = clinical_->rowCount();
        clinical_->insertRow(row);
        clinical_->setItem(row, 0, cell(label));
        clinical_->setItem(row, 1, cell(num(rt, 2), true));
        clinical_->setItem(row, 2, cell(num(mvl, 1), true));
        clinical_->setItem(row, 3, cell(num(epe, 0), true));
        clinical_->setItem(row, 4, cell(num(mxe, 0), true));
        clinical_->setItem(row, 5, cell(num(dcl, 0), true));
        if (!why.isEmpty())
            for (int c = 0; c < 6; ++c) clinical_->item(row, c)->setToolTip(why);
    };
    for (const ReportLosDirection& d : l.directions)
        addRow(d.label, d.reaction_s, d.velocity_deg_s, d.endpoint_pct, d.maximum_pct, d.control_pct,
               qualityText(d.reason));
    addRow(tr("Composite (mean)"), l.reaction_s, l.velocity_deg_s, l.endpoint_pct, l.maximum_pct,
           l.control_pct, {});
    QFont bold = clinical_->font();
    bold.setBold(true);
    for (int c = 0; c < 6; ++c) clinical_->item(clinical_->rowCount() - 1, c)->setFont(bold);
    for (int c = 0; c < 6; ++c)
        clinical_->horizontalHeader()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
    clinical_->resizeRowsToContents();
    const int side = std::max(240, std::min(losPlot_->width(), losPlot_->height()));
    losPlot_->setPixmap(QPixmap::fromImage(losImage(l, QSize(side, side))));
    session_->setText(
        tr("Limits of stability: targets at the theoretical limits (8° anterior, 4.5° posterior, "
           "8° to each side; Nashner 1993); NeuroCom's definitions of the measures. "
           "Quiet-stance measures, norms and the equilibrium score do not apply."));
    session_->setVisible(true);
}

}  // namespace swaylab
