#include "swaylab/ui/review_view.h"

#include <qcustomplot.h>

#include <QApplication>
#include <QCheckBox>
#include <QClipboard>
#include <QComboBox>
#include <QDate>
#include <QEvent>
#include <QFileDialog>
#include <QFormLayout>
#include <QGridLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QMenu>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QStackedWidget>
#include <QSvgGenerator>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "swaylab/core/diffusion.h"
#include "swaylab/storage/trial_file.h"
#include "swaylab/ui/clinical_measures.h"
#include "swaylab/ui/measure_text.h"
#include "swaylab/ui/patient_page.h"
#include "swaylab/ui/plot_style.h"
#include "swaylab/ui/protocol.h"
#include "swaylab/ui/square_box.h"

namespace swaylab {

namespace {

QCustomPlot* makePlot(QWidget* parent, const char* name, const QString& accessible) {
    auto* p = new QCustomPlot(parent);
    p->setObjectName(QString::fromLatin1(name));
    p->setAccessibleName(accessible);
    p->setMinimumSize(260, 200);
    p->setContextMenuPolicy(Qt::CustomContextMenu);
    return p;
}
// Powers of ten as 10⁻³ in every language: QCustomPlot typesets an "e" label as a power, and the
// Italian locale writes "E" (the PSD axis read "1E-03").
class PowerOfTenTicker : public QCPAxisTickerLog {
  protected:
    QString getTickLabel(double tick, const QLocale&, QChar formatChar, int precision) override {
        return QCPAxisTickerLog::getTickLabel(tick, QLocale::c(), formatChar, precision);
    }
};
void powersOfTen(QCPAxis* axis) {
    axis->setScaleType(QCPAxis::stLogarithmic);
    axis->setTicker(QSharedPointer<QCPAxisTickerLog>(new PowerOfTenTicker));
    axis->setNumberFormat("eb");  // 10⁻⁴ … 10⁰ alike, not 0.001 beside 10⁻⁵
    axis->setNumberPrecision(0);
}

QPen pen(const QColor& c, double w = 1.0, Qt::PenStyle s = Qt::SolidLine) {
    QPen p(c, w, s);
    return p;
}
}  // namespace

ReviewView::ReviewView(QWidget* parent) : QWidget(parent) {
    setObjectName("reviewView");
    try {
        tables_ = builtinNormTables();
    } catch (const std::exception&) {
    }
    header_ = new QLabel(tr("<i>Open a trial from the patient page (double-click).</i>"), this);
    header_->setObjectName("reviewHeader");
    header_->setTextFormat(Qt::RichText);
    header_->setWordWrap(true);
    ellipse_ = new QComboBox(this);
    ellipse_->setObjectName("ellipseChooser");
    ellipse_->setAccessibleName(tr("Ellipse convention"));
    ellipse_->addItem(tr("95 % prediction ellipse (BDS norms)"), "prediction");
    ellipse_->addItem(tr("95 % confidence ellipse (Prieto 1996)"), "confidence");
    ellipse_->addItem(tr("χ² ellipse (5.991)"), "chi2");
    com_ = new QComboBox(this);
    com_->setObjectName("comChooser");
    com_->setAccessibleName(tr("COM method"));
    norms_ = new QComboBox(this);
    norms_->setObjectName("normsChooser");
    norms_->setAccessibleName(tr("Normative data"));
    for (const auto& t : tables_) norms_->addItem(t.name, t.id);
    connect(ellipse_, &QComboBox::currentIndexChanged, this, &ReviewView::redraw);
    connect(com_, &QComboBox::currentIndexChanged, this, &ReviewView::redraw);
    connect(norms_, &QComboBox::currentIndexChanged, this, &ReviewView::fillTable);

    stab_ = makePlot(this, "stabilogram", tr("Stabilogram with the 95 % ellipse"));
    series_ = makePlot(this, "timeseries", tr("COP and COM time series"));
    spectrum_ = makePlot(this, "spectrum", tr("Power spectrum"));
    diffusion_ = makePlot(this, "diffusion", tr("Stabilogram-diffusion plot"));
    imu_ = makePlot(this, "imu", tr("Trunk sway angle"));
    for (QCustomPlot* p : {stab_, series_, spectrum_, diffusion_, imu_})
        connect(p, &QWidget::customContextMenuRequested, this, [this, p](const QPoint& at) {
            QMenu m(this);
            for (const char* ext : {"png", "svg", "pdf"})
                m.addAction(
                    tr("Export as %1…").arg(QString::fromLatin1(ext).toUpper()), this, [this, p, ext] {
                        const QString f = QFileDialog::getSaveFileName(
                            this, tr("Export plot"), p->objectName() + "." + QString::fromLatin1(ext));
                        if (!f.isEmpty() && !exportPlot(p->objectName(), f))
                            QMessageBox::warning(this, tr("Export"), tr("Cannot write %1.").arg(f));
                    });
            m.exec(p->mapToGlobal(at));
        });
    auto* plots = new QTabWidget(this);
    plots_ = plots;
    plots->setObjectName("reviewPlots");
    auto* first = new QWidget(this);
    auto* fl = new QHBoxLayout(first);
    fl->addWidget(new SquareBox(stab_, this), 1);  // equal spans on a square: 1 cm = 1 cm
    fl->addWidget(series_, 2);
    plots->addTab(first, tr("Stabilogram and time series"));
    auto* second = new QWidget(this);
    auto* sl = new QHBoxLayout(second);
    sl->addWidget(spectrum_);
    sl->addWidget(diffusion_);
    plots->addTab(second, tr("Spectrum and diffusion"));
    plots->addTab(imu_, tr("Trunk (IMU)"));
    losPlot_ = new QLabel(this);
    losPlot_->setObjectName("losPlot");
    losPlot_->setAccessibleName(tr("Limits of stability: the COM path and the targets"));
    losPlot_->setAlignment(Qt::AlignCenter);
    losPlot_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Ignored);  // never sets the window's size
    plots->addTab(losPlot_, tr("Limits of stability"));
    plots->setTabVisible(3, false);

    clinical_ = new QTableWidget(0, 6, this);
    clinical_->setObjectName("clinicalTable");
    clinical_->setAccessibleName(tr("Clinical measures"));
    clinical_->verticalHeader()->hide();
    clinical_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    clinical_->verticalHeader()->setDefaultSectionSize(clinical_->fontMetrics().height() + 8);
    // The wrapped notes: rows as tall as their text at the columns' current widths.
    connect(clinical_->horizontalHeader(), &QHeaderView::sectionResized, clinical_,
            &QTableWidget::resizeRowsToContents);
    session_ = new QLabel(this);
    session_->setObjectName("sessionQuotients");
    session_->setWordWrap(true);
    session_->setTextFormat(Qt::RichText);
    research_ = new QCheckBox(tr("All measures (research)"), this);
    research_->setObjectName("researchSwitch");
    research_->setToolTip(tr("Every measure of every signal and COM method, with z-scores and ids"));

    table_ = new QTableWidget(0, 8, this);
    table_->setObjectName("measureTable");
    table_->setAccessibleName(tr("Measures"));
    table_->setHorizontalHeaderLabels(
        {tr("Measure"), tr("Value"), tr("Unit"), tr("Norm"), tr("z"), tr("Band"), tr("Id"), tr("Note")});
    table_->verticalHeader()->hide();
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    // Why a measure was not computed is the last column, filling what is left and elided there (full
    // text in its tooltip and the value's): in the Unit column, sized to its contents, one reason
    // pushed the Norm, z and Band columns out of view.
    table_->horizontalHeader()->setSectionResizeMode(kNoteColumn, QHeaderView::Stretch);
    // Measure names are long ("COM (instantaneous) critical mean square displacement (ML)"): the
    // name column takes at most half of the table, elided in the middle so that the axis stays,
    // with the full name in the tooltip; the value, unit and norm then stay in view (it was 70 % of
    // the table at 1400 × 900 in Italian, the norm column just off its edge). It can be widened.
    table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Interactive);
    table_->setWordWrap(false);
    table_->setTextElideMode(Qt::ElideMiddle);
    table_->viewport()->installEventFilter(this);
    table_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    auto* copy = new QAction(tr("Copy as tab-separated text"), table_);
    copy->setShortcut(QKeySequence::Copy);
    copy->setShortcutContext(Qt::WidgetShortcut);
    connect(copy, &QAction::triggered, this, &ReviewView::copyTable);
    table_->addAction(copy);
    table_->setContextMenuPolicy(Qt::ActionsContextMenu);
    footnote_ = new QLabel(this);
    footnote_->setObjectName("conventionFootnote");
    footnote_->setWordWrap(true);
    QFont small = footnote_->font();
    small.setPointSizeF(small.pointSizeF() * 0.85);
    footnote_->setFont(small);
    normStatus_ = new QLabel(this);
    normStatus_->setObjectName("normStatus");
    normStatus_->setWordWrap(true);
    flags_ = new QLabel(this);
    flags_->setObjectName("qualityFlags");
    flags_->setWordWrap(true);

    notes_ = new QPlainTextEdit(this);
    notes_->setObjectName("reviewNotes");
    notes_->setAccessibleName(tr("Notes on the trial"));
    notes_->setMaximumHeight(70);
    reason_ = new QLineEdit(this);
    reason_->setObjectName("reviewReason");
    reason_->setAccessibleName(tr("Reason for rejecting"));
    reason_->setPlaceholderText(tr("Reason (required to reject), e.g. patient talked, arm movement"));
    auto* accept = new QPushButton(tr("Acc&ept trial"), this);
    accept->setObjectName("acceptTrial");
    auto* reject = new QPushButton(tr("Re&ject trial"), this);
    reject->setObjectName("rejectTrial");
    connect(accept, &QPushButton::clicked, this, [this] { setReview("accepted", reason_->text()); });
    connect(reject, &QPushButton::clicked, this, [this] {
        if (reason_->text().trimmed().isEmpty()) {
            QMessageBox::information(this, tr("Reject trial"),
                                     tr("Give the reason for rejecting the trial."));
            reason_->setFocus();
            return;
        }
        setReview("rejected", reason_->text());
    });
    auto* copyBtn = new QPushButton(tr("&Copy table"), this);
    copyBtn->setObjectName("copyTable");
    connect(copyBtn, &QPushButton::clicked, this, &ReviewView::copyTable);

    auto* choosers = new QHBoxLayout;
    choosers->addWidget(new QLabel(tr("Ellipse:"), this));
    choosers->addWidget(ellipse_);
    choosers->addWidget(new QLabel(tr("COM:"), this));
    choosers->addWidget(com_);
    choosers->addWidget(new QLabel(tr("Norms:"), this));
    choosers->addWidget(norms_);
    choosers->addStretch(1);
    // The quality warnings first, then the norms and the conventions, scrolled when they do not fit
    // (they were cut off mid-sentence at the panel's foot).
    auto* info = new QWidget(this);
    auto* il = new QVBoxLayout(info);
    il->setContentsMargins(0, 0, 0, 0);
    il->addWidget(flags_);
    il->addWidget(normStatus_);
    il->addWidget(footnote_);
    il->addStretch(1);
    auto* infoScroll = new QScrollArea(this);
    infoScroll->setObjectName("reviewInfo");
    infoScroll->setWidgetResizable(true);
    infoScroll->setFrameShape(QFrame::NoFrame);
    infoScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    infoScroll->setWidget(info);
    auto* right = new QVBoxLayout;
    right->addWidget(infoScroll, 1);
    right->addWidget(new QLabel(tr("Notes:"), this));
    right->addWidget(notes_);
    right->addWidget(reason_);
    auto* rb = new QHBoxLayout;
    rb->addWidget(accept);
    rb->addWidget(reject);
    rb->addWidget(copyBtn);
    right->addLayout(rb);
    auto* rw = new QWidget(this);
    rw->setLayout(right);
    // The clinical view first; the research set behind the switch.
    auto* clinicalPage = new QWidget(this);
    auto* cl = new QVBoxLayout(clinicalPage);
    cl->setContentsMargins(0, 0, 0, 0);
    cl->addWidget(clinical_, 1);
    cl->addWidget(session_);
    measureStack_ = new QStackedWidget(this);
    measureStack_->addWidget(clinicalPage);
    measureStack_->addWidget(table_);
    connect(research_, &QCheckBox::toggled, this, [this](bool on) {
        measureStack_->setCurrentIndex(on ? 1 : 0);
        if (on) fitNameColumn(false);
    });
    auto* measures = new QWidget(this);
    auto* ml = new QVBoxLayout(measures);
    ml->setContentsMargins(0, 0, 0, 0);
    ml->addWidget(measureStack_, 1);
    ml->addWidget(research_);
    auto* bottom = new QSplitter(this);
    bottom->addWidget(measures);
    bottom->addWidget(rw);
    bottom->setStretchFactor(0, 5);
    bottom->setStretchFactor(1, 2);
    auto* split = new QSplitter(Qt::Vertical, this);
    split->setObjectName("reviewSplitter");
    split->addWidget(plots);
    split->addWidget(bottom);
    split->setStretchFactor(0, 1);
    split->setStretchFactor(1, 1);
    split->setSizes({360, 400});  // the measures as much room as the plots
    auto* lay = new QVBoxLayout(this);
    lay->addWidget(header_);
    lay->addLayout(choosers);
    lay->addWidget(split, 1);
}

QCustomPlot* ReviewView::plot(const QString& name) const {
    for (QCustomPlot* p : {stab_, series_, spectrum_, diffusion_, imu_})
        if (p->objectName() == name) return p;
    return nullptr;
}

void ReviewView::setDisplayUnitsCm(bool cm) {
    cm_ = cm;
    redraw();
    fillTable();
}

bool ReviewView::showTrial(Study* study, const QString& uuid) {
    study_ = study;
    try {
        file_ = readTrialFile(study->trialPath(uuid).toStdString(), true, TrialSource::OwnStudy);
    } catch (const std::exception& e) {
        header_->setText(
            tr("<b>Cannot open the trial:</b> %1").arg(QString::fromStdString(e.what()).toHtmlEscaped()));
        return false;
    }
    uuid_ = uuid;
    los_ =
        isLosTrial(QString::fromStdString(file_.info.protocol), QString::fromStdString(file_.info.condition));
    // An LOS trial: its targets and COM path; the quiet-stance plots and conventions do not apply.
    for (int i = 0; i < 3; ++i) plots_->setTabVisible(i, !los_);
    plots_->setTabVisible(3, los_);
    plots_->setCurrentIndex(los_ ? 3 : std::min(plots_->currentIndex(), 2));
    ellipse_->setEnabled(!los_);
    com_->setEnabled(!los_);
    try {
        conventions_ = Conventions::fromDescription(file_.conventions);
    } catch (const std::exception&) {
        conventions_ = Conventions{};
    }
    AnalysisOptions opt;
    opt.conventions = conventions_;
    opt.all_com_methods = true;
    result_ = analyze(file_.recording, opt);
    const auto pt = study->patient(QString::fromStdString(file_.info.patient_id).toLongLong());
    const QString day = QString::fromStdString(file_.info.recorded_utc).left(10);
    age_ = pt ? ageYears(pt->birth_date, QDate::fromString(day, Qt::ISODate)) : -1;
    const auto row = study->trial(uuid);
    const QString protocol = QString::fromStdString(file_.info.protocol);
    header_->setText(tr("<b>%1</b> · %2 · %3, repetition %4 · %5 · status <b>%6</b> · review <b>%7</b>")
                         .arg(pt ? pt->name.toHtmlEscaped() : tr("unknown patient"),
                              QLocale().toString(QDate::fromString(day, Qt::ISODate), QLocale::ShortFormat),
                              conditionLabel(QString::fromStdString(file_.info.condition)).toHtmlEscaped())
                         .arg(file_.info.repetition)
                         .arg(protocolLabel(protocol).toHtmlEscaped(),
                              termLabel(QString::fromStdString(file_.info.status)).toHtmlEscaped(),
                              row ? termLabel(row->review_status).toHtmlEscaped() : QStringLiteral("?")));
    notes_->setPlainText(row ? row->notes : QString());
    reason_->setText(row ? row->review_reason : QString());
    {
        const QSignalBlocker b(ellipse_);
        ellipse_->setCurrentIndex(
            std::max(0, ellipse_->findData(QString::fromLatin1(toString(conventions_.ellipse)))));
    }
    {
        const QSignalBlocker b(com_);
        com_->clear();
        for (const auto& c : result_.com)
            com_->addItem(comMethodLabel(c.method), QString::fromStdString(c.method));
    }
    // Each warning with where its samples are, as shaded (the first three stretches; for the longest
    // valid stretch the part left out); else how many samples, from when.
    QStringList flags;
    for (const auto& f : result_.quality.flags) {
        if (f.severity == Severity::Info) continue;
        const QString text = qualityText(f.text);
        const QString count = QLocale().toString(static_cast<qlonglong>(f.count));
        if (!f.spans.empty() || f.count == 0)
            flags << flagWithPlaces(f.id, text, f.spans);
        else if (f.first_time > 0)
            flags << tr("⚠ %1 (%2 sample(s) from %3 s)")
                         .arg(text, count, QLocale().toString(f.first_time, 'f', 1));
        else
            flags << tr("⚠ %1 (%2 sample(s))").arg(text, count);
    }
    flags_->setText(flags.isEmpty() ? tr("No quality flags.") : flags.join("\n"));
    flags_->setStyleSheet(flags.isEmpty() ? QString() : QStringLiteral("color:#a05000;"));
    redraw();
    // A trunk IMU recorded alone (a phone export) opens on its sway; the next plate trial on its
    // stabilogram again, unless the user chose the trunk tab.
    if (result_.cop.ap.empty() && result_.imu) {
        plots_->setCurrentWidget(imu_);
        trunkShownForImuAlone_ = true;
    } else if (plots_->currentWidget() == imu_ && (trunkShownForImuAlone_ || !result_.imu)) {
        plots_->setCurrentIndex(0);
        trunkShownForImuAlone_ = false;
    }
    fillTable();
    return true;
}

void ReviewView::redraw() {
    for (QCustomPlot* p : {stab_, series_, spectrum_, diffusion_, imu_}) {
        p->clearPlottables();
        p->clearItems();
    }
    const DisplayValue length = displayValue(1.0, "m", cm_);  // [m] → mm or cm
    const double k = length.value;
    const QString& u = length.unit;
    const Series& ap = result_.cop.ap;
    const Series& ml = result_.cop.ml;
    drawImu();  // also for a trunk IMU recorded alone (a phone export): no plate, no COP
    if (ap.empty()) {
        for (QCustomPlot* p : {stab_, series_, spectrum_, diffusion_, imu_}) p->replot();
        return;
    }
    // Stabilogram and the ellipse under the chosen convention.
    Conventions c = conventions_;
    c.set("ellipse", ellipse_->currentData().toString().toStdString());
    auto* path = new QCPCurve(stab_->xAxis, stab_->yAxis);
    QVector<double> x, y;
    for (std::size_t i = 0; i < ap.size(); ++i) x << ml[i] * k, y << ap[i] * k;
    path->setData(x, y);
    path->setPen(pen(QColor(30, 90, 200)));
    path->setName(tr("COP"));
    const Ellipse e = ellipse95(ap, ml, c);
    shownArea_ = e.valid ? 3.14159265358979323846 * e.a * e.b : 0;
    if (e.valid) {
        auto* el = new QCPCurve(stab_->xAxis, stab_->yAxis);
        QVector<double> ex, ey;
        for (int i = 0; i <= 180; ++i) {
            const double t = i * 2 * 3.14159265358979323846 / 180;
            const double px = e.a * std::cos(t), py = e.b * std::sin(t);
            ex << (e.centre_ml + px * std::cos(e.angle) - py * std::sin(e.angle)) * k;
            ey << (e.centre_ap + px * std::sin(e.angle) + py * std::cos(e.angle)) * k;
        }
        el->setData(ex, ey);
        el->setPen(pen(QColor(200, 40, 40), 2));
        // (The unit's ² goes in with the unit: QString::arg reads "%2²" as placeholder 22.)
        el->setName(tr("95 % ellipse: %1 %2").arg(QLocale().toString(shownArea_ * k * k, 'f', 2), u + u'²'));
    }
    stab_->xAxis->setLabel(tr("ML [%1] (right +)").arg(u));
    stab_->yAxis->setLabel(tr("AP [%1] (anterior +)").arg(u));
    stab_->rescaleAxes();
    const double half = std::max(stab_->xAxis->range().size(), stab_->yAxis->range().size()) * 0.55;
    stab_->xAxis->setRange(stab_->xAxis->range().center() - half, stab_->xAxis->range().center() + half);
    stab_->yAxis->setRange(stab_->yAxis->range().center() - half, stab_->yAxis->range().center() + half);
    if (stab_->plotLayout()->rowCount() < 2) legendBelow(stab_, font());  // not over the ellipse

    // Time series: COP and the chosen COM, with quality flags shaded.
    series_->plotLayout()->clear();
    const double fs = result_.fs;
    const ComEstimate* com = result_.comMethod(com_->currentData().toString().toStdString());
    if (!com && !result_.com.empty()) com = &result_.com.front();
    for (int a = 0; a < 2; ++a) {
        auto* rect = new QCPAxisRect(series_);
        series_->plotLayout()->addElement(a, 0, rect);
        rect->axis(QCPAxis::atLeft)->setLabel(a == 0 ? tr("AP [%1]").arg(u) : tr("ML [%1]").arg(u));
        rect->axis(QCPAxis::atBottom)->setLabel(tr("time [s]"));
        const Series& s = a == 0 ? ap : ml;
        QVector<double> t(static_cast<int>(s.size())), v(static_cast<int>(s.size()));
        for (std::size_t i = 0; i < s.size(); ++i)
            t[static_cast<int>(i)] = result_.start_time + static_cast<double>(i) / fs,
            v[static_cast<int>(i)] = s[i] * k;
        auto* g = series_->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
        g->setData(t, v, true);
        g->setPen(pen(a == 0 ? QColor(200, 60, 40) : QColor(40, 140, 60)));
        g->setName(tr("COP"));
        if (com) {
            const Series& cs = a == 0 ? com->ap : com->ml;
            QVector<double> cv(static_cast<int>(cs.size()));
            for (std::size_t i = 0; i < cs.size(); ++i) cv[static_cast<int>(i)] = cs[i] * k;
            auto* cg = series_->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
            cg->setData(t.mid(0, cv.size()), cv, true);
            cg->setPen(pen(QColor(220, 110, 0), 2));
            cg->setName(tr("COM (%1)").arg(comMethodLabel(com->method)));
        }
        rect->axis(QCPAxis::atBottom)->setRange(t.front(), t.back());
        g->rescaleValueAxis(false, true);
        // Quality warnings shaded where their samples are (each stretch at least 0.4 % of the axis
        // wide, to be seen: one masked sample of a 60-s trial is 0.01 s). This shaded the flag's sample count
        // from its first sample on: a trial analysed from 11 s had 11–22 s shaded although the 11 s left out
        // came before it.
        const double minWidth = 0.004 * (t.back() - t.front());
        for (const auto& f : result_.quality.flags) {
            if (f.severity == Severity::Info) continue;
            for (const TimeSpan& sp : f.spans) {
                if (sp.end_s <= t.front() || sp.start_s >= t.back() + 1.0 / fs) continue;  // not shown
                auto* r = new QCPItemRect(series_);
                r->setClipAxisRect(rect);
                r->topLeft->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
                r->bottomRight->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
                r->topLeft->setCoords(sp.start_s, 1e6);
                r->bottomRight->setCoords(std::max(sp.end_s, sp.start_s + minWidth), -1e6);
                r->setBrush(QColor(255, 160, 0, 60));
                r->setPen(Qt::NoPen);
            }
        }
    }
    // Spectrum (Welch, the trial's conventions), ap and ml.
    spectrum_->xAxis->setLabel(tr("frequency [Hz]"));
    spectrum_->yAxis->setLabel(tr("PSD [%1/Hz]").arg(u + u'²'));
    powersOfTen(spectrum_->yAxis);
    for (int a = 0; a < 2; ++a) {
        const auto sp = swaySpectrum(a == 0 ? ap : ml, fs, conventions_);
        QVector<double> f, p;
        for (std::size_t i = 1; i < sp.f.size() && sp.f[i] <= 5.0; ++i)
            f << sp.f[i], p << std::max(1e-12, sp.p[i] * k * k);
        auto* g = spectrum_->addGraph();
        g->setData(f, p, true);
        g->setPen(pen(a == 0 ? QColor(200, 60, 40) : QColor(40, 140, 60)));
        g->setName(a == 0 ? tr("AP") : tr("ML"));
    }
    spectrum_->rescaleAxes();
    spectrum_->legend->setVisible(true);
    // Stabilogram diffusion (Collins & De Luca 1993): MSD against the lag, log–log, with the fits
    // the scaling exponents come from (straight lines here, dashed, each over its region) and the
    // critical point where the two linear fits meet: what a reader checks, as the critical point
    // is easily misplaced. (The linear fits themselves bend into the origin on these axes.)
    diffusion_->xAxis->setLabel(tr("Δt [s]"));
    diffusion_->yAxis->setLabel(tr("⟨Δr²⟩ [%1]").arg(u + u'²'));
    diffusion_->xAxis->setScaleType(QCPAxis::stLogarithmic);  // Δt: 0.01, 0.1, 1, 10 s
    diffusion_->xAxis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
    powersOfTen(diffusion_->yAxis);
    const DiffusionOptions dopt = AnalysisOptions{}.diffusion;  // as showTrial() analysed it
    QVector<double> criticalT, criticalM;
    for (int a = 0; a < 2; ++a) {
        const Series& x = a == 0 ? ap : ml;
        const QColor colour = a == 0 ? QColor(200, 60, 40) : QColor(40, 140, 60);
        const DiffusionFit d = diffusionFit(x, fs, dopt, result_.conventions);
        // Too short for the fits: the MSD alone, up to half the trial.
        const Series msd =
            !d.msd.empty() ? d.msd
                           : meanSquareDisplacement(
                                 x, std::min<std::size_t>(x.size() / 2, static_cast<std::size_t>(10.0 * fs)));
        if (msd.size() < 3) continue;
        QVector<double> lag, m;
        for (std::size_t i = 1; i < msd.size(); ++i)
            lag << static_cast<double>(i) / fs, m << std::max(1e-12, msd[i] * k * k);
        auto* g = diffusion_->addGraph();
        g->setData(lag, m, true);
        g->setPen(pen(colour));
        g->setName(a == 0 ? tr("AP") : tr("ML"));
        if (!d.ok) continue;
        auto line = [&](const LineFit& f, double from, double to, bool inLegend) {
            QVector<double> lt, lm;
            for (double t : {from, to}) lt << t, lm << std::exp(f.intercept) * std::pow(t, f.slope) * k * k;
            auto* fg = diffusion_->addGraph();
            fg->setData(lt, lm, true);
            fg->setPen(pen(colour.darker(140), 1.5, Qt::DashLine));
            fg->setName(tr("log–log fits (scaling exponents)"));
            if (!inLegend) fg->removeFromLegend();
        };
        line(d.short_log, d.short_from_s, d.short_to_s, a == 0);  // the regions as fitted
        line(d.long_log, d.long_from_s, d.long_to_s, false);
        if (d.critical_time_s && *d.critical_msd > 0)
            criticalT << *d.critical_time_s, criticalM << *d.critical_msd * k * k;
    }
    if (!criticalT.isEmpty()) {
        auto* cp = diffusion_->addGraph();
        cp->setData(criticalT, criticalM);
        cp->setLineStyle(QCPGraph::lsNone);
        cp->setScatterStyle(
            QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(Qt::black, 1.5), QBrush(Qt::white), 8));
        cp->setName(result_.conventions.sda_critical == SdaCritical::LogLog
                        ? tr("critical point (log–log fits)")
                        : tr("critical point (linear fits)"));
    }
    if (diffusion_->graphCount() > 0) {
        diffusion_->rescaleAxes();
        diffusion_->legend->setVisible(true);
        // The curves rise to the right: the legend where they are not.
        diffusion_->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignBottom | Qt::AlignRight);
    }
    for (QCustomPlot* p : {stab_, series_, spectrum_, diffusion_, imu_}) p->replot();
}

void ReviewView::drawImu() {
    // IMU sway angle, on the recording's time axis (the IMU is analysed over the same seconds as
    // the plate, placed by its stamps: from imu->start_s).
    imu_->xAxis->setLabel(tr("time [s]"));
    imu_->yAxis->setLabel(tr("trunk sway angle [°]"));
    if (result_.imu && !result_.imu->theta_ap.empty()) {
        for (int a = 0; a < 2; ++a) {
            const Series& th = a == 0 ? result_.imu->theta_ap : result_.imu->theta_ml;
            QVector<double> t, v;
            for (std::size_t i = 0; i < th.size(); ++i)
                t << result_.imu->start_s + static_cast<double>(i) / result_.imu->fs,
                    v << th[i] * 180 / 3.14159265358979323846;
            auto* g = imu_->addGraph();
            g->setData(t, v, true);
            g->setPen(pen(a == 0 ? QColor(200, 60, 40) : QColor(40, 140, 60)));
            g->setName(a == 0 ? tr("AP") : tr("ML"));
        }
        imu_->rescaleAxes();
        // On the plate's analysed seconds, as the COP series: an IMU started later shows its gap.
        if (!result_.cop.ap.empty() && result_.fs > 0)
            imu_->xAxis->setRange(
                result_.start_time,
                result_.start_time + static_cast<double>(result_.cop.ap.size()) / result_.fs);
        imu_->legend->setVisible(true);
    } else {
        auto* t = new QCPItemText(imu_);
        t->position->setType(QCPItemPosition::ptAxisRectRatio);
        t->position->setCoords(0.5, 0.5);
        t->setText(tr("No IMU was used in this trial."));
    }
}

bool ReviewView::exportPlot(const QString& name, const QString& path) {
    QCustomPlot* p = plot(name);
    if (!p) return false;
    const QString ext = QFileInfo(path).suffix().toLower();
    const int w = std::max(640, p->width()), h = std::max(480, p->height());
    if (ext == "png") return p->savePng(path, w, h, 2.0);
    if (ext == "pdf") return p->savePdf(path, w, h);
    if (ext == "svg") {
        QSvgGenerator svg;
        svg.setFileName(path);
        svg.setSize(QSize(w, h));
        svg.setViewBox(QRect(0, 0, w, h));
        svg.setTitle(name);
        svg.setDescription(tr("SwayLab plot"));
        QCPPainter painter;
        if (!painter.begin(&svg)) return false;
        p->toPainter(&painter, w, h);
        painter.end();
        return QFileInfo(path).size() > 0;
    }
    return false;
}

bool ReviewView::setReview(const QString& status, const QString& reason) {
    if (!study_ || uuid_.isEmpty()) return false;
    try {
        study_->setReview(uuid_, status, reason, notes_->toPlainText());
    } catch (const std::exception& e) {
        QMessageBox::warning(this, tr("Review"), QString::fromStdString(e.what()));
        return false;
    }
    showTrial(study_, uuid_);
    emit reviewChanged(uuid_);
    return true;
}

}  // namespace swaylab
