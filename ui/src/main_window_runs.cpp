// The main window's acquisition: free-running devices, guided protocol runs and batteries of
// them (one protocol after another in this window), the toolbar's Start action that follows the
// run, and the questions asked before a recording is ended (Esc, a new run, closing the window).
#include <QCloseEvent>
#include <QDockWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStackedWidget>
#include <QTabWidget>
#include <QTimer>

#include "swaylab/core/anthropometry.h"
#include "swaylab/devices/reader.h"
#include "swaylab/devices/simulator_device.h"
#include "swaylab/storage/study.h"
#include "swaylab/ui/acquisition_session.h"
#include "swaylab/ui/device_chooser.h"
#include "swaylab/ui/live_view.h"
#include "swaylab/ui/los_view.h"
#include "swaylab/ui/main_window.h"
#include "swaylab/ui/patient_page.h"
#include "swaylab/ui/patients_panel.h"
#include "swaylab/ui/protocol_panel.h"
#include "swaylab/ui/settings_dialog.h"

namespace swaylab {

void MainWindow::toggleRecording() {
    if (run_ && run_->active()) {
        switch (run_->phase()) {
            case GuidedSession::Phase::Ready:
                run_->startTrial();
                return;
            case GuidedSession::Phase::Tare:
                run_->tareNow();
                return;
            case GuidedSession::Phase::Recording:
            case GuidedSession::Phase::Countdown:
                run_->stopTrial();
                return;
            case GuidedSession::Phase::Flagged:
                run_->redo();
                return;
            case GuidedSession::Phase::Stored:
                run_->keepAndContinue();
                return;
            default:
                return;
        }
    }
    if (session_->running())
        stopAcquisition();
    else
        startSelectedDevice();
}

void MainWindow::updateStartAction() {
    using P = GuidedSession::Phase;
    if (run_ && run_->active()) {
        const P p = run_->phase();
        startAction_->setText(p == P::Tare                             ? tr("Tare")
                              : p == P::Ready                          ? tr("Start trial")
                              : p == P::Countdown || p == P::Recording ? tr("Stop trial")
                              : p == P::Flagged                        ? tr("Redo trial")
                              : p == P::Stored                         ? tr("Keep and continue")
                                                                       : tr("Start"));
        startAction_->setEnabled(p != P::WeightCheck && p != P::Analysing);
        return;
    }
    startAction_->setEnabled(true);
    startAction_->setText(session_->running() ? tr("Stop") : tr("Start"));
}

void MainWindow::startSimulator(const SimulationParams& p) {
    session_->start(
        std::make_unique<SimulatorDevice>(p, SimulatorDevice::Pacing::RealTime, 0.02, demoSpeed_));
    updateStartAction();
}

void MainWindow::startSelectedDevice() {
    bool ok = false;
    Patient none;
    auto factory = deviceFactory(none, &ok);
    if (!ok) return;
    ProtocolStep step;
    step.condition.simModel = QStringLiteral("eo-firm");
    Protocol free;
    free.duration_s = 600;
    auto dev = factory(step, free);
    if (!dev) return;
    session_->start(std::move(dev));
    updateStartAction();
}

GuidedSession::DeviceFactory MainWindow::deviceFactory(const Patient& pt, bool* ok) {
    const std::optional<std::string> spec = deviceChooser_->askSpec();
    *ok = spec.has_value();
    if (!spec) return {};
    if (deviceChooser_->kindId() == "replay") {  // a file that cannot be read is said now, not per trial
        try {
            (void)readRecording(spec->substr(spec->find(':') + 1));
        } catch (const std::exception& e) {
            QMessageBox::warning(this, tr("Replay"), QString::fromStdString(e.what()));
            return *ok = false, GuidedSession::DeviceFactory{};
        }
    }
    return deviceFactoryFor(*spec, pt, demoSpeed_);
}

bool MainWindow::confirmEndRun(const QString& action) {
    if (!run_ || !run_->active()) return true;
    const bool recording =
        run_->phase() == GuidedSession::Phase::Recording || run_->phase() == GuidedSession::Phase::Analysing;
    QMessageBox box(
        QMessageBox::Question, tr("End the protocol?"),
        recording
            ? tr("%1 is being recorded. End the protocol now? The part recorded so far "
                 "is kept, stored as aborted.")
                  .arg(run_->currentStep() ? run_->currentStep()->condition.label : QString())
            : tr("End the protocol %1 now? The trials stored so far are kept.").arg(run_->protocol().name),
        QMessageBox::NoButton, this);
    box.setObjectName("confirmEndRun");
    QPushButton* end = box.addButton(action, QMessageBox::DestructiveRole);
    end->setObjectName("endRun");
    QPushButton* keep =
        box.addButton(recording ? tr("Continue recording") : tr("Continue"), QMessageBox::RejectRole);
    keep->setObjectName("continueRun");
    box.setDefaultButton(keep);
    box.setEscapeButton(keep);
    box.exec();
    return box.clickedButton() == end;
}

void MainWindow::abortRunAsked() {
    if (run_ && run_->active() && confirmEndRun(tr("End protocol"))) run_->abort();
}

GuidedSession* MainWindow::startProtocol(const QString& spec, GuidedOptions opt,
                                         GuidedSession::DeviceFactory factory) {
    const qint64 pid = patients_->selectedPatientId();
    const auto pt = study_ && pid ? study_->patient(pid) : std::nullopt;
    if (!pt) {
        QMessageBox::information(this, tr("Protocol"),
                                 tr("Select a patient first (or create one with Ctrl+N)."));
        return nullptr;
    }
    QString error;
    const QStringList ids =
        expandProtocolList(spec, protocolPanel_->protocols(), protocolPanel_->batteries(), &error);
    if (ids.isEmpty()) {
        showMessage(tr("Cannot start %1: %2").arg(spec, error), 15000);
        return nullptr;
    }
    if (!factory) {  // one device for the whole battery: asked once
        bool ok = false;
        factory = deviceFactory(*pt, &ok);
        if (!ok) return nullptr;
        if (deviceChooser_->kindId() == "sim") opt.auto_tare = true;  // its plate starts empty
    }
    QString batteryName;
    for (const Battery& b : protocolPanel_->batteries())
        if (b.id == spec) batteryName = b.name;
    battery_ = BatteryRun{ids, 0, std::move(opt), std::move(factory), 0, batteryName};
    ++runGeneration_;  // a step queued by an earlier battery never starts now
    return runNextProtocol();
}

GuidedSession* MainWindow::runNextProtocol() {
    const qint64 pid = patients_->selectedPatientId();
    const auto pt = study_ && pid ? study_->patient(pid) : std::nullopt;
    const QString protocolId = battery_.ids.value(battery_.next);
    const auto& all = protocolPanel_->protocols();
    const auto it =
        std::find_if(all.begin(), all.end(), [&](const Protocol& p) { return p.id == protocolId; });
    if (!pt || it == all.end()) return nullptr;
    ++battery_.next;
    GuidedOptions opt = battery_.opt;
    if (opt.examiner.isEmpty())
        opt.examiner = QSettings().value("examiner", qEnvironmentVariable("USER")).toString();
    if (!opt.plate) {
        const AppSettings st = AppSettings::load();
        if (QSettings().contains("plate/length_m")) opt.plate = st.plate;
        opt.flip_ap = st.flip_ap;
        opt.flip_ml = st.flip_ml;
    }
    if (!opt.conventions) {
        try {
            opt.conventions = AppSettings::load().conventions();
        } catch (const std::exception& e) {
            showMessage(tr("Analysis settings ignored: %1").arg(QString::fromStdString(e.what())));
        }
    }
    if (QSettings().value("speakInstructions", false).toBool()) opt.speak = true;
    // A run replaced while it records: its trial is stored (as aborted) before it goes.
    if (run_ && run_->active()) run_->abortAndStore();
    protocolPanel_->setRunPosition(battery_.next, static_cast<int>(battery_.ids.size()), battery_.name);
    protocolPanel_->attach(nullptr);
    delete run_;
    session_->stop();
    auto* g = new GuidedSession(session_, study_.get(), *pt, *it, battery_.factory, opt, this);
    run_ = g;
    protocolPanel_->selectProtocol(protocolId);
    protocolPanel_->attach(g);
    live_->setBodyWeight(pt->mass_kg * kGravity);
    liveStack_->setCurrentWidget(it->los ? static_cast<QWidget*>(los_) : live_);
    tabs_->setCurrentIndex(1);
    if (it->los) {
        los_->setTargets(g->losTargetsDeg());
        los_->setComHeight(pendulumParams(Anthropometry::Breniere, pt->height_cm / 100.0, pt->mass_kg).d_m);
        connect(g, &GuidedSession::losTargetChanged, los_, &LosView::setActiveTarget);
        connect(g, &GuidedSession::trialStored, this, [this, g] { los_->showResults(g->losResults()); });
    }
    connect(g, &GuidedSession::problem, this, [this](const QString& m) {
        showMessage(m, 20000);
        QMessageBox* box = new QMessageBox(QMessageBox::Warning, tr("Acquisition"), m, QMessageBox::Ok, this);
        box->setObjectName("acquisitionProblem");
        box->setAttribute(Qt::WA_DeleteOnClose);
        box->open();  // not modal-blocking: the run goes on
    });
    connect(g, &GuidedSession::trialStored, this, [this] {
        page_->refresh();
        patients_->reload();
    });
    connect(g, &GuidedSession::trialWaitingForRegistry, this, [this](const QString&, const QString& why) {
        ++waitingTrials_;
        showRegistryStatus(why);
        registryRetry_->start();
    });
    connect(g, &GuidedSession::phaseChanged, this, &MainWindow::updateStartAction);
    // Acquisition uses the whole width; the patient list comes back when the battery ends.
    auto* dock = findChild<QDockWidget*>("patientsDock");
    if (battery_.next == 1) battery_.dockWasVisible = dock && dock->isVisible();
    if (dock) dock->hide();
    const quint64 generation = runGeneration_;
    connect(g, &GuidedSession::runFinished, this, [this, dock, generation](int stored, bool aborted) {
        page_->refresh();
        if (generation != runGeneration_) return;  // a run replaced by a newer battery
        battery_.stored += stored;
        if (!aborted && battery_.next < static_cast<int>(battery_.ids.size())) {
            // The next protocol once this run's signal has returned (the run is deleted then).
            QTimer::singleShot(0, this, [this, generation] {
                if (generation == runGeneration_) runNextProtocol();
            });
            return;
        }
        if (dock && battery_.dockWasVisible) dock->show();
        showMessage(aborted ? tr("Protocol ended early: %n trial(s) stored.", nullptr, battery_.stored)
                            : tr("All protocols done: %n trial(s) stored.", nullptr, battery_.stored),
                    20000);
        emit batteryFinished(battery_.stored, !aborted);
    });
    protocolPanel_->setPatient(
        tr("%1 · MRN %2 · %3 cm · %4 kg").arg(pt->name, pt->mrn).arg(pt->height_cm).arg(pt->mass_kg));
    g->begin();
    updateStartAction();
    return g;
}

void MainWindow::stopAcquisition() {
    if (run_) run_->abort();
    session_->stop();
    updateStartAction();
}

void MainWindow::closeEvent(QCloseEvent* e) {
    if (run_ && run_->active()) {
        if (!confirmEndRun(tr("End and close"))) {
            e->ignore();
            return;
        }
        run_->abortAndStore();  // the trial being recorded is stored before the window goes
    }
    session_->stop();
    QSettings settings;
    settings.setValue("mainWindow/geometry", saveGeometry());
    settings.setValue("mainWindow/state", saveState());
    e->accept();
}

}  // namespace swaylab
