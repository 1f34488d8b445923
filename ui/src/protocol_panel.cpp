#include "swaylab/ui/protocol_panel.h"

#include <QComboBox>
#include <QGridLayout>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

namespace swaylab {

ProtocolPanel::ProtocolPanel(QWidget* parent) : QWidget(parent) {
    setObjectName("protocolPanel");
    chooser_ = new QComboBox(this);
    chooser_->setObjectName("protocolChooser");
    chooser_->setAccessibleName(tr("Protocol"));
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
    redo_ = mk("redoTrial", tr("&Redo trial"), tr("Record this condition again"));
    keep_ =
        mk("keepTrial", tr("Keep and &continue"), tr("Keep the stopped trial and go to the next condition"));
    abort_ = mk("abortRun", tr("&Abort"), tr("End the run; what was recorded is kept"));
    trials_ = new QListWidget(this);
    trials_->setObjectName("runTrials");
    trials_->setAccessibleName(tr("Trials of this run"));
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
    lay->addWidget(phase_);
    lay->addWidget(instructions_);
    lay->addWidget(countdown_);
    lay->addWidget(progress_);
    lay->addWidget(time_);
    lay->addLayout(grid);
    lay->addWidget(trials_, 1);
    connect(chooser_, &QComboBox::currentIndexChanged, this, [this](int i) {
        if (i >= 0 && i < static_cast<int>(protocols_.size())) {
            const Protocol& p = protocols_[static_cast<std::size_t>(i)];
            description_->setText(tr("%1\n%2 condition(s) × %3, %4 s each.")
                                      .arg(p.description)
                                      .arg(p.conditions.size())
                                      .arg(p.repetitions)
                                      .arg(p.trialSeconds(), 0, 'f', 0));
        }
    });
    connect(start_, &QPushButton::clicked, this, [this] { emit startRequested(currentProtocol()); });
}

void ProtocolPanel::setProtocols(std::vector<Protocol> p) {
    protocols_ = std::move(p);
    chooser_->clear();
    for (const auto& x : protocols_) chooser_->addItem(x.name, x.id);
}

int ProtocolPanel::currentProtocol() const {
    return chooser_->currentIndex();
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
    trials_->clear();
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
            tr("Elapsed %1 s · remaining %2 s").arg(e, 0, 'f', 1).arg(std::max(0.0, total - e), 0, 'f', 1));
    });
    connect(g, &GuidedSession::trialStored, this,
            [this](const QString&, const QString& label, const QString& status) {
                auto* it = new QListWidgetItem(tr("%1 — %2").arg(label, status), trials_);
                if (status != QLatin1String("complete")) it->setForeground(QColor(170, 90, 0));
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
    redo_->setEnabled(p == P::Flagged);
    keep_->setEnabled(p == P::Flagged);
    abort_->setEnabled(running);
    start_->setEnabled(!running);
    chooser_->setEnabled(!running);
}

}  // namespace swaylab
