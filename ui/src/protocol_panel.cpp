#include "swaylab/ui/protocol_panel.h"

#include <QComboBox>
#include <QGridLayout>
#include <QLabel>
#include <QListWidget>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

#include "swaylab/ui/measure_text.h"

namespace swaylab {

ProtocolPanel::ProtocolPanel(QWidget* parent) : QWidget(parent) {
    setObjectName("protocolPanel");
    chooser_ = new QComboBox(this);
    chooser_->setObjectName("protocolChooser");
    chooser_->setAccessibleName(tr("Protocol"));
    // A long battery name must not widen the panel (the window fits 1280 × 800).
    chooser_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    chooser_->setMinimumContentsLength(24);
    patient_ = new QLabel(this);
    patient_->setObjectName("runPatient");
    patient_->setWordWrap(true);
    QFont ptf = patient_->font();
    ptf.setBold(true);
    patient_->setFont(ptf);
    description_ = new QLabel(this);
    description_->setWordWrap(true);
    start_ = new QPushButton(tr("Start &protocol"), this);
    start_->setObjectName("startProtocol");
    start_->setToolTip(tr("Run the chosen protocol for the selected patient"));
    battery_ = new QLabel(this);
    battery_->setObjectName("runPosition");
    battery_->setWordWrap(true);
    phase_ = new QLabel(tr("No protocol running"), this);
    phase_->setObjectName("phaseLabel");
    QFont pf = phase_->font();
    pf.setBold(true);
    pf.setPointSizeF(pf.pointSizeF() * 1.2);
    phase_->setFont(pf);
    phase_->setWordWrap(true);
    instructions_ = new QLabel(this);
    instructions_->setObjectName("instructions");
    instructions_->setAccessibleName(tr("Instructions for the patient"));
    instructions_->setWordWrap(true);
    QFont inf = instructions_->font();
    inf.setPointSizeF(inf.pointSizeF() * 1.5);
    instructions_->setFont(inf);
    instructions_->setMinimumHeight(90);
    instructions_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    countdown_ = new QLabel(this);
    countdown_->setObjectName("countdown");
    QFont cf = countdown_->font();
    cf.setPointSizeF(cf.pointSizeF() * 4);
    cf.setBold(true);
    countdown_->setFont(cf);
    countdown_->setAlignment(Qt::AlignCenter);
    countdown_->setFixedHeight(countdown_->fontMetrics().height());  // the buttons never move
    progress_ = new QProgressBar(this);
    progress_->setObjectName("trialProgress");
    progress_->setAccessibleName(tr("Trial progress"));
    progress_->setRange(0, 1000);
    progress_->setValue(0);
    progress_->setTextVisible(false);
    time_ = new QLabel(this);
    time_->setObjectName("trialTime");
    auto mk = [this](const char* name, const QString& text, const QString& tip) {
        auto* b = new QPushButton(text, this);
        b->setObjectName(QString::fromLatin1(name));
        b->setToolTip(tip);
        b->setEnabled(false);
        return b;
    };
    tare_ = mk("tare", tr("&Tare"), tr("Zero the plate: nobody on it"));
    skip_ = mk("skipWeightCheck", tr("S&kip weight check"),
               tr("Go on although the load differs from the recorded mass"));
    go_ = mk("startTrial", tr("Start trial (Space)"), tr("Instructions and countdown, then recording"));
    redo_ = mk("redoTrial", tr("&Redo trial"),
               tr("Record this condition again (a stored trial is kept, marked as redone)"));
    keep_ = mk("keepTrial", tr("Keep and &continue"), tr("Keep the trial and go to the next one (Space)"));
    abort_ = mk("abortRun", tr("&Abort"), tr("End the run; what was recorded is kept"));
    trials_ = new QListWidget(this);
    trials_->setObjectName("runTrials");
    trials_->setAccessibleName(tr("Trials of this run"));
    trials_->setMaximumHeight(6 * trials_->fontMetrics().height() + 8);
    auto* grid = new QGridLayout;
    grid->addWidget(tare_, 0, 0);
    grid->addWidget(skip_, 0, 1);
    grid->addWidget(go_, 1, 0, 1, 2);
    grid->addWidget(redo_, 2, 0);
    grid->addWidget(keep_, 2, 1);
    grid->addWidget(abort_, 3, 0, 1, 2);
    auto* lay = new QVBoxLayout(this);
    lay->addWidget(patient_);
    lay->addWidget(chooser_);
    lay->addWidget(description_);
    lay->addWidget(start_);
    lay->addSpacing(8);
    lay->addWidget(battery_);
    lay->addWidget(phase_);
    // The examiner's buttons stay where they are whatever the length of the instructions below.
    lay->addLayout(grid);
    lay->addWidget(progress_);
    lay->addWidget(time_);
    lay->addWidget(countdown_);
    lay->addWidget(instructions_, 1);  // the patient's instructions before the list of trials
    lay->addWidget(trials_);
    connect(chooser_, &QComboBox::currentIndexChanged, this, [this] {
        const QString id = currentId();
        for (const Protocol& p : protocols_)
            if (p.id == id)
                description_->setText(tr("%1\n%2 condition(s) × %3, %4 s each.")
                                          .arg(p.description)
                                          .arg(p.conditions.size())
                                          .arg(p.repetitions)
                                          .arg(p.trialSeconds(), 0, 'f', 0));
        for (const Battery& b : batteries_)
            if (b.id == id) {
                QStringList names;
                for (const QString& pid : b.protocols)
                    for (const Protocol& p : protocols_)
                        if (p.id == pid) names << p.name;
                description_->setText(
                    tr("%1\nIn this order: %2.").arg(b.description, names.join(tr(", then "))));
            }
    });
    connect(start_, &QPushButton::clicked, this, [this] { emit startRequested(currentId()); });
}

void ProtocolPanel::setProtocols(std::vector<Protocol> p, std::vector<Battery> batteries) {
    protocols_ = std::move(p);
    batteries_ = std::move(batteries);
    chooser_->clear();
    for (const auto& x : protocols_) chooser_->addItem(x.name, x.id);
    if (!batteries_.empty()) chooser_->insertSeparator(chooser_->count());
    for (const auto& b : batteries_) chooser_->addItem(tr("Battery: %1").arg(b.name), b.id);
}

QString ProtocolPanel::currentId() const {
    return chooser_->currentData().toString();
}

void ProtocolPanel::setRunPosition(int k, int n, const QString& batteryName) {
    runK_ = k;
    runN_ = n;
    batteryName_ = batteryName;
    battery_->setText(n > 1 ? (batteryName.isEmpty()
                                   ? tr("Protocol %1 of %2").arg(k).arg(n)
                                   : tr("%1: protocol %2 of %3").arg(batteryName).arg(k).arg(n))
                            : QString());
    battery_->setVisible(n > 1);
}

void ProtocolPanel::selectProtocol(const QString& id) {
    chooser_->setCurrentIndex(chooser_->findData(id));
}

void ProtocolPanel::setPatient(const QString& text) {
    patient_->setText(text);
}

QPushButton* ProtocolPanel::button(const QString& objectName) const {
    return findChild<QPushButton*>(objectName);
}

void ProtocolPanel::attach(GuidedSession* g) {
    if (run_) disconnect(run_, nullptr, this, nullptr);
    run_ = g;
    if (runK_ <= 1) trials_->clear();  // a battery's trials stay listed from protocol to protocol
    if (!g) {
        update(GuidedSession::Phase::Idle, tr("No protocol running"));
        return;
    }
    connect(tare_, &QPushButton::clicked, g, &GuidedSession::tareNow, Qt::UniqueConnection);
    connect(skip_, &QPushButton::clicked, g, &GuidedSession::continueWithoutWeightCheck,
            Qt::UniqueConnection);
    connect(go_, &QPushButton::clicked, g, &GuidedSession::startTrial, Qt::UniqueConnection);
    connect(redo_, &QPushButton::clicked, g, &GuidedSession::redo, Qt::UniqueConnection);
    connect(keep_, &QPushButton::clicked, g, &GuidedSession::keepAndContinue, Qt::UniqueConnection);
    connect(abort_, &QPushButton::clicked, g, &GuidedSession::abort, Qt::UniqueConnection);
    connect(g, &GuidedSession::phaseChanged, this, &ProtocolPanel::update);
    connect(g, &GuidedSession::countdownTick, this,
            [this](int s) { countdown_->setText(QString::number(s)); });
    connect(g, &GuidedSession::recordingProgress, this, [this](double e, double total) {
        progress_->setValue(static_cast<int>(1000.0 * std::min(1.0, e / total)));
        time_->setText(
            tr("Elapsed %1 s · remaining %2 s")
                .arg(QLocale().toString(e, 'f', 1), QLocale().toString(std::max(0.0, total - e), 'f', 1)));
    });
    connect(g, &GuidedSession::trialStored, this,
            [this](const QString& uuid, const QString& label, const QString& status) {
                auto* it = new QListWidgetItem(tr("%1 — %2").arg(label, termLabel(status)), trials_);
                it->setData(Qt::UserRole, uuid);
                if (status != QLatin1String("complete")) it->setForeground(QColor(170, 90, 0));
                trials_->scrollToItem(it);
            });
    connect(g, &GuidedSession::trialRedone, this, [this](const QString& uuid) {
        for (int i = 0; i < trials_->count(); ++i)
            if (QListWidgetItem* it = trials_->item(i); it->data(Qt::UserRole).toString() == uuid) {
                it->setText(tr("%1 (redone)").arg(it->text()));
                it->setForeground(QColor(120, 120, 120));
            }
    });
    update(g->phase(), g->message());
}

void ProtocolPanel::update(GuidedSession::Phase p, const QString& msg) {
    using P = GuidedSession::Phase;
    const bool running = run_ && p != P::Idle && p != P::Finished && p != P::Aborted;
    const ProtocolStep* s = run_ ? run_->currentStep() : nullptr;
    phase_->setText(run_ && s && running ? tr("%1 — %2 (trial %3 of %4)")
                                               .arg(GuidedSession::phaseName(p), s->condition.label)
                                               .arg(run_->stepIndex() + 1)
                                               .arg(run_->steps().size())
                                         : (run_ ? GuidedSession::phaseName(p) : tr("No protocol running")));
    instructions_->setText(msg);
    if (p != P::Countdown) countdown_->clear();
    if (p != P::Recording) {
        progress_->setValue(p == P::Analysing || p == P::Finished ? 1000 : 0);
        if (p != P::Analysing) time_->clear();
    }
    tare_->setEnabled(p == P::Tare);
    skip_->setEnabled(p == P::WeightCheck);
    go_->setEnabled(p == P::Ready);
    redo_->setEnabled(p == P::Flagged || p == P::Stored);
    keep_->setEnabled(p == P::Flagged || p == P::Stored);
    abort_->setEnabled(running);
    start_->setEnabled(!running);
    chooser_->setEnabled(!running);
}

}  // namespace swaylab
