#include "swaylab/ui/guided_session.h"

#include <QDateTime>
#include <QLocale>
#include <QProcess>
#include <QStandardPaths>
#include <QtConcurrent/QtConcurrentRun>
#include <cmath>

#include "swaylab/core/anthropometry.h"
#include "swaylab/devices/device_registry.h"
#include "swaylab/devices/replay_device.h"
#include "swaylab/devices/simulator_device.h"
#include "swaylab/storage/work_pool.h"
#include "swaylab/ui/acquisition_session.h"

namespace swaylab {

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
}

GuidedSession::GuidedSession(AcquisitionSession* acq, Study* study, const Patient& patient, Protocol protocol,
                             DeviceFactory factory, GuidedOptions opt, QObject* parent)
    : QObject(parent),
      acq_(acq),
      study_(study),
      patient_(patient),
      protocol_(std::move(protocol)),
      factory_(std::move(factory)),
      opt_(std::move(opt)) {
    seed_ = opt_.seed ? opt_.seed : static_cast<unsigned>(QDateTime::currentMSecsSinceEpoch() & 0x7fffffff);
    steps_ = protocolSteps(protocol_, seed_);
    targets_ = losTargets(LosLimits{}, protocol_.losSettings.target_percent);
    connect(acq_, &AcquisitionSession::updated, this, &GuidedSession::onData);
    connect(acq_, &AcquisitionSession::finished, this, &GuidedSession::onDeviceEnded);
    connect(acq_, &AcquisitionSession::deviceState, this, [this](DeviceState s, const QString& m) {
        if (s == DeviceState::Error) deviceMessage_ = m;
    });
    connect(acq_, &AcquisitionSession::tared, this, [this](const QString& summary) {
        if (phase_ == Phase::Tare) {
            cursor_ = acq_->samples();
            weightCheck_.reset();
            setPhase(Phase::WeightCheck, tr("%1 Ask the patient to step onto the plate.").arg(summary));
            onData();
        }
    });
    countdownTimer_.setInterval(1000);
    connect(&countdownTimer_, &QTimer::timeout, this, [this] {
        if (--countdownLeft_ > 0) {
            emit countdownTick(countdownLeft_);
            return;
        }
        countdownTimer_.stop();
        beginRecording();
    });
    connect(&watcher_, &QFutureWatcher<std::shared_ptr<Pending>>::finished, this, &GuidedSession::onAnalysed);
}

GuidedSession::~GuidedSession() {
    watcher_.waitForFinished();
}

QString GuidedSession::phaseName(Phase p) {
    switch (p) {
        case Phase::Idle:
            return tr("Idle");
        case Phase::Tare:
            return tr("Tare");
        case Phase::WeightCheck:
            return tr("Weight check");
        case Phase::Ready:
            return tr("Ready");
        case Phase::Countdown:
            return tr("Countdown");
        case Phase::Recording:
            return tr("Recording");
        case Phase::Analysing:
            return tr("Analysing");
        case Phase::Flagged:
            return tr("Trial stopped");
        case Phase::Stored:
            return tr("Trial stored");
        case Phase::Finished:
            return tr("Finished");
        case Phase::Aborted:
            return tr("Aborted");
    }
    return {};
}

const ProtocolStep* GuidedSession::currentStep() const {
    return step_ >= 0 && step_ < static_cast<int>(steps_.size()) ? &steps_[static_cast<std::size_t>(step_)]
                                                                 : nullptr;
}

double GuidedSession::bodyWeightN() const {
    return patient_.mass_kg > 0 ? patient_.mass_kg * kGravity : 0.0;
}

double GuidedSession::elapsedSeconds() const {
    if (phase_ != Phase::Recording) return 0.0;
    const double fs = acq_->recording().fs;
    return fs > 0 ? static_cast<double>(acq_->samples() - std::min(acq_->samples(), recordStart_)) / fs : 0.0;
}

void GuidedSession::setPhase(Phase p, const QString& msg) {
    phase_ = p;
    message_ = msg;
    emit phaseChanged(p, msg);
}

void GuidedSession::speak(const QString& text) {
    if (!opt_.speak) return;
    for (const char* prog : {"espeak-ng", "spd-say"}) {
        const QString exe = QStandardPaths::findExecutable(QString::fromLatin1(prog));
        if (!exe.isEmpty()) {
            QProcess::startDetached(exe, {text});
            return;
        }
    }
}

void GuidedSession::begin() {
    if (steps_.empty()) {
        setPhase(Phase::Finished, tr("The protocol has no trials."));
        emit runFinished(0, false);
        return;
    }
    acq_->setSubject(
        patient_.height_cm > 0 ? std::optional<double>(patient_.height_cm / 100.0) : std::nullopt,
        patient_.mass_kg > 0 ? std::optional<double>(patient_.mass_kg) : std::nullopt);
    step_ = 0;
    startStepDevice();
}

void GuidedSession::startStepDevice() {
    const ProtocolStep& s = *currentStep();
    deviceEnded_ = false;
    deviceMessage_.clear();
    losTarget_ = -1;
    cues_.clear();
    stepOff_.reset();
    footLift_.reset();
    weightCheck_.reset();
    std::unique_ptr<Device> dev;
    QString why = tr("No device to record with.");
    try {
        dev = factory_(s, protocol_);
    } catch (const std::exception& e) {  // a device that cannot be made (a bad port, an unreadable file)
        why = tr("The device cannot be started: %1").arg(QString::fromStdString(e.what()));
    }
    if (!dev) {
        setPhase(Phase::Aborted, why);
        emit runFinished(static_cast<int>(stored_.size()), true);
        return;
    }
    deviceId_ = dev->descriptor().id;
    acq_->start(std::move(dev), 60.0);
    cursor_ = 0;
    if (!acq_->tare()) {
        setPhase(Phase::Tare, tr("Make sure nobody is on the plate, then press Tare."));
        if (opt_.auto_tare) tareNow();
    } else {
        setPhase(Phase::WeightCheck, tr("%1 (%2 of %3): ask the patient to stand on the plate.")
                                         .arg(s.condition.label)
                                         .arg(step_ + 1)
                                         .arg(steps_.size()));
    }
}

void GuidedSession::tareNow() {
    if (phase_ != Phase::Tare) return;
    acq_->tareNext(opt_.tare_s);
    message_ = tr("Taring… keep the plate empty.");
    emit phaseChanged(phase_, message_);
}

void GuidedSession::continueWithoutWeightCheck() {
    if (phase_ != Phase::WeightCheck) return;
    cursor_ = acq_->samples();
    weightCheckSkipped_ = true;
    setPhase(Phase::Ready,
             tr("Weight check skipped by the examiner. %1").arg(currentStep()->condition.instructions));
}

void GuidedSession::startTrial() {
    if (phase_ != Phase::Ready) return;
    speak(currentStep()->condition.instructions);
    if (opt_.countdown_s < 1.0) {
        beginRecording();
        return;
    }
    countdownLeft_ = static_cast<int>(std::lround(opt_.countdown_s));
    setPhase(Phase::Countdown, currentStep()->condition.instructions);
    emit countdownTick(countdownLeft_);
    countdownTimer_.start();
}

void GuidedSession::beginRecording() {
    recordStart_ = opt_.fast ? cursor_ : acq_->samples();
    scanPos_ = recordStart_;
    stepOff_.reset();
    footLift_.reset();
    losTarget_ = -1;
    cues_.clear();
    // The journal: from the first recorded sample, in its own thread.
    trialUuid_ = newUuid().toStdString();
    journaled_ = recordStart_;
    // One time axis from the trial's start, for the plate and the IMU alike: the IMU from its first
    // sample at or after the trial's first plate sample, every time stamp moved so that the trial
    // starts at 0 (the device's time of that start is kept in the metadata).
    {
        const Recording& all = acq_->recording();
        imuStart_ = imuIndexAt(all, recordStart_);
        trialT0_ = recordStart_ < all.time.size() ? all.time[recordStart_]
                                                  : static_cast<double>(recordStart_) / all.fs;
    }
    journalImu_ = imuStart_;
    acq_->setTimeOrigin(trialT0_);  // the live plots show the trial's elapsed time
    journalSeq_ = 0;
    journalErrorShown_ = false;
    {
        std::size_t imu = imuStart_;
        Recording layout = sliceRecording(acq_->recording(), recordStart_, recordStart_, imu);
        if (patient_.height_cm > 0) layout.subject.height_m = patient_.height_cm / 100.0;
        if (patient_.mass_kg > 0) layout.subject.mass_kg = patient_.mass_kg;
        TrialInfo info;
        info.uuid = trialUuid_;
        info.patient_id = std::to_string(patient_.id);
        info.protocol = protocol_.id.toStdString();
        info.condition = currentStep()->condition.id.toStdString();
        info.repetition = currentStep()->repetition;
        info.device = deviceId_;
        info.examiner = opt_.examiner.toStdString();
        info.recorded_utc = QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString();
        journal_ = std::make_unique<AsyncJournal>(
            study_->journalPath(QString::fromStdString(trialUuid_)).toStdString(), layout, info);
    }
    // The patient's instructions stay on screen while recording (e.g. "keep your eyes closed").
    setPhase(Phase::Recording, currentStep()->condition.instructions);
    onData();
}

void GuidedSession::journalUpTo(std::size_t end) {
    if (!journal_) return;
    end = std::min(end, acq_->samples());
    if (end > journaled_) {
        SampleBlock b;
        b.sequence = journalSeq_++;
        b.data = sliceRecording(acq_->recording(), journaled_, end, journalImu_);
        shiftTime(b.data, trialT0_);
        journal_->push(std::move(b));
        journaled_ = end;
    }
    if (!journalErrorShown_) {
        if (const std::string e = journal_->error(); !e.empty()) {
            journalErrorShown_ = true;
            emit problem(tr("The acquisition journal cannot be written (%1). The trial goes on and is "
                            "stored at its end, but a crash before then would lose it.")
                             .arg(QString::fromStdString(e)));
        }
    }
}

void GuidedSession::onData() {
    const std::size_t n = acq_->samples();
    const double fs = acq_->recording().fs;
    if (fs <= 0) {
        // A device without a plate (an IMU alone, a serial device declaring only ICH): a guided
        // protocol needs the plate's load for its tare, weight check and checks. Said once it is
        // clear (a second of IMU samples), instead of waiting for a load that never comes.
        const Recording& r = acq_->recording();
        if (r.imu && r.imu->fs > 0 && static_cast<double>(r.imu->size()) >= r.imu->fs &&
            (phase_ == Phase::Tare || phase_ == Phase::WeightCheck || phase_ == Phase::Ready)) {
            const QString why =
                tr("This device sends no force-plate data (an IMU alone): a guided protocol "
                   "needs a plate. Record the IMU alone with swaylab-cli record, or import "
                   "its file.");
            emit problem(why);
            setPhase(Phase::Flagged, why);
        }
        return;
    }
    const double bw = bodyWeightN();
    if (phase_ == Phase::WeightCheck) {
        // The first steady window near the body weight (core/stance_checks), fed from the cursor.
        if (!weightCheck_)
            weightCheck_.emplace(
                bw, opt_.weight_tolerance, opt_.min_load_n,
                std::max<std::size_t>(2, static_cast<std::size_t>(std::lround(opt_.weight_window_s * fs))));
        for (std::size_t i = cursor_; i < n; ++i)
            if (const auto mean = weightCheck_->feed(acq_->loadAt(i))) {
                cursor_ = i + 1;
                weightCheck_.reset();
                setPhase(Phase::Ready, tr("Load %1 N (%2 kg). %3")
                                           .arg(*mean, 0, 'f', 0)
                                           .arg(*mean / kGravity, 0, 'f', 1)
                                           .arg(currentStep()->condition.instructions));
                if (opt_.auto_start) startTrial();
                return;
            }
        cursor_ = n;
        return;
    }
    if (phase_ != Phase::Recording) return;
    // The trial's length is the device's time (its stamps: a gap of the link is no shorter trial).
    const Series& stamps = acq_->recording().time;
    auto timeAt = [&](std::size_t i) { return i < stamps.size() ? stamps[i] : static_cast<double>(i) / fs; };
    const double t0 = timeAt(recordStart_);
    const std::size_t minRun =
        std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(opt_.check_min_s * fs)));
    const auto& L = protocol_.losSettings;
    for (std::size_t i = scanPos_; i < n; ++i) {
        const double rel = timeAt(i) - t0;
        if (rel >= trialSeconds() - 0.25 / fs) {
            scanPos_ = i;
            finishTrial(QStringLiteral("complete"), {}, i);
            return;
        }
        const double f = acq_->loadAt(i);
        if (protocol_.checkStepOff && bw > 0) {
            if (!stepOff_) stepOff_.emplace(bw, opt_.step_off_fraction, minRun);
            if (const auto run = stepOff_->feed(f)) {
                const std::size_t at = i + 1 - *run;
                finishTrial(QStringLiteral("flagged"),
                            tr("the patient stepped off the plate at %1 s")
                                .arg(static_cast<double>(at - recordStart_) / fs, 0, 'f', 1),
                            at);
                return;
            }
        }
        if (protocol_.checkFootLift) {
            if (!footLift_) footLift_.emplace(opt_.foot_lift_fraction, minRun);
            if (const auto lr = acq_->leftRightAt(i))
                if (const auto lift = footLift_->feed(f, lr->first, lr->second)) {
                    const std::size_t at = i + 1 - lift->run;
                    finishTrial(
                        QStringLiteral("flagged"),
                        tr("the %1 foot lifted at %2 s")
                            .arg(lift->side == FootLiftDetector::Side::Left ? tr("left") : tr("right"))
                            .arg(static_cast<double>(at - recordStart_) / fs, 0, 'f', 1),
                        at);
                    return;
                }
        }
        if (protocol_.los) {
            const double cycle = L.window_s + L.return_s;
            int target = -1;
            if (rel >= L.lead_s) {
                const int k = static_cast<int>(std::floor((rel - L.lead_s) / cycle));
                const double in = rel - L.lead_s - k * cycle;
                if (k < 8 && in < L.window_s) target = k;
            }
            if (target != losTarget_) {
                // The cue's time is when the patient sees it: the newest sample at this drain (the
                // target lights up now), not the sample where the schedule changed it; behind the
                // device (a busy GUI, a simulator faster than real time) the difference went into
                // the reaction time.
                if (target >= 0) cues_.push_back(static_cast<double>(n - 1 - recordStart_) / fs);
                losTarget_ = target;
                emit losTargetChanged(target);
                // The simulated subject sees the screen too.
                if (auto* sim = qobject_cast<SimulatorDevice*>(acq_->device())) {
                    const double ap =
                        target >= 0 ? 0.85 * targets_[static_cast<std::size_t>(target)].ap_deg * kDeg : 0;
                    const double ml =
                        target >= 0 ? 0.85 * targets_[static_cast<std::size_t>(target)].ml_deg * kDeg : 0;
                    const double rt = target >= 0 ? 0.45 : 0.2;
                    QMetaObject::invokeMethod(sim, [sim, ap, ml, rt] { sim->lean(ap, ml, rt, 1.0); });
                }
            }
        }
    }
    scanPos_ = n;
    journalUpTo(n);
    emit recordingProgress(n > recordStart_ ? timeAt(n - 1) - t0 + 1.0 / fs : 0.0, trialSeconds());
}

void GuidedSession::onDeviceEnded() {
    deviceEnded_ = true;
    const QString why = deviceMessage_.isEmpty() ? tr("the device stopped sending data") : deviceMessage_;
    if (phase_ == Phase::Recording) {
        onData();  // whatever arrived last
        if (phase_ != Phase::Recording) return;
        emit problem(tr("Recording interrupted: %1. The part recorded so far is kept.").arg(why));
        finishTrial(QStringLiteral("incomplete"), tr("device: %1").arg(why), acq_->samples());
    } else if (phase_ == Phase::Tare || phase_ == Phase::WeightCheck || phase_ == Phase::Ready ||
               phase_ == Phase::Countdown) {
        countdownTimer_.stop();
        emit problem(tr("The device stopped before the trial: %1.").arg(why));
        setPhase(Phase::Flagged,
                 tr("The device stopped before the trial started (%1). Check it, then redo.").arg(why));
    }
}

void GuidedSession::finishTrial(const QString& status, const QString& reason, std::size_t end) {
    const ProtocolStep& s = *currentStep();
    setPhase(Phase::Analysing, tr("Analysing %1…").arg(s.condition.label));
    acq_->stop();  // its last drain re-enters onData, which ignores the Analysing phase
    auto p = std::make_shared<Pending>();
    const Recording& all = acq_->recording();
    end = std::min(end, all.samples());
    journalUpTo(acq_->samples());
    storingJournal_ = std::move(journal_);  // closed (flushed) when the trial is stored
    std::size_t imuFrom = imuStart_;
    p->rec = sliceRecording(all, std::min(recordStart_, end), end, imuFrom);
    Recording& rec = p->rec;
    shiftTime(rec, trialT0_);
    rec.metadata["trial.device_time_start_s"] = std::to_string(trialT0_);
    rec.condition = s.condition.id.toStdString();
    if (patient_.height_cm > 0) rec.subject.height_m = patient_.height_cm / 100.0;
    if (patient_.mass_kg > 0) rec.subject.mass_kg = patient_.mass_kg;
    rec.metadata["protocol.id"] = protocol_.id.toStdString();
    rec.metadata["protocol.condition_label"] = s.condition.label.toStdString();
    rec.metadata["protocol.surface"] = s.condition.surface.toStdString();
    rec.metadata["protocol.vision"] = s.condition.vision.toStdString();
    rec.metadata["protocol.stance"] = s.condition.stance.toStdString();
    rec.metadata["protocol.order_seed"] = std::to_string(seed_);
    rec.metadata["protocol.randomized"] = protocol_.randomize ? "true" : "false";
    rec.metadata["trial.status"] = status.toStdString();
    // The settings' geometry for a device that does not declare its own (a version-2 serial device
    // does, in its header).
    const auto declared = rec.metadata.find("plate.geometry");
    const bool ownGeometry =
        deviceId_.rfind("sim", 0) == 0 || deviceId_.rfind("replay", 0) == 0 ||
        (declared != rec.metadata.end() && declared->second == "from the device's header");
    if (opt_.plate && !ownGeometry && !rec.plates.empty()) {
        const PlateGeometry keep = rec.geometry.empty() ? PlateGeometry{} : rec.geometry.front();
        PlateGeometry g = *opt_.plate;
        g.centre_ap = keep.centre_ap;
        g.centre_ml = keep.centre_ml;
        if (rec.geometry.empty()) rec.geometry.resize(1);
        rec.geometry.front() = g;
        rec.metadata["plate.geometry"] = "from the settings";
    }
    // What the device does not declare itself, from the study's device settings.
    try {
        const auto all = study_->deviceSettings();
        if (const DeviceKind* k = deviceKindOf(deviceId_); k && all.count(k->id))
            applyDeviceSettings(rec, all.at(k->id));
    } catch (const std::exception& e) {
        emit problem(tr("Device settings ignored: %1").arg(QString::fromStdString(e.what())));
    }
    if (rec.load_cells && (opt_.flip_ap || opt_.flip_ml)) {
        // A board turned round: swap the cells so that tl is the subject's front-left again.
        LoadCells& c = *rec.load_cells;
        if (opt_.flip_ml) std::swap(c.tl, c.tr), std::swap(c.bl, c.br);
        if (opt_.flip_ap) std::swap(c.tl, c.bl), std::swap(c.tr, c.br);
        rec.metadata["load_cells.flipped"] =
            std::string(opt_.flip_ap ? "ap" : "") + (opt_.flip_ml ? " ml" : "");
    }
    if (!reason.isEmpty()) rec.metadata["trial.flag"] = reason.toStdString();
    rec.metadata["trial.weight_check"] = weightCheckSkipped_ ? "skipped by the examiner" : "passed";
    weightCheckSkipped_ = false;
    p->info.patient_id = std::to_string(patient_.id);
    p->info.protocol = protocol_.id.toStdString();
    p->info.condition = s.condition.id.toStdString();
    p->info.repetition = s.repetition;
    p->info.status = status.toStdString();
    p->info.examiner = opt_.examiner.toStdString();
    p->info.notes = reason.toStdString();
    p->info.device = deviceId_;
    rec.metadata["device.id"] = deviceId_;
    p->label = s.condition.label;
    p->reason = reason;
    if (protocol_.los) {
        std::string c;
        for (double v : cues_) c += (c.empty() ? "" : ",") + std::to_string(v);
        rec.metadata["los.cues_s"] = c;
        rec.metadata["los.target_percent"] = std::to_string(protocol_.losSettings.target_percent);
        rec.metadata["los.limits_deg"] = "anterior 8.0, posterior 4.5, left 8.0, right 8.0 (Nashner 1993)";
        rec.metadata["los.window_s"] = std::to_string(protocol_.losSettings.window_s);
    }
    const Conventions conv = opt_.conventions ? *opt_.conventions : Conventions{};
    // The trial file is written in the worker too (HDF5 + fsync); only the registry row is written
    // back on the GUI thread.
    p->info.uuid = trialUuid_.empty() ? newUuid().toStdString() : trialUuid_;  // the journal's uuid
    p->info.recorded_utc = QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString();
    const std::string filePath = study_->trialPath(QString::fromStdString(p->info.uuid)).toStdString();
    watcher_.setFuture(QtConcurrent::run(workPool(), [p, conv, filePath]() {
        AnalysisOptions opt;
        opt.conventions = conv;
        p->result = analyze(p->rec, opt);
        p->los = p->result.los;  // from the cues in the metadata (core analyze)
        try {
            writeTrialFile(filePath, p->rec, p->info, &p->result);
        } catch (const std::exception& e) {
            p->writeError = QString::fromStdString(e.what());
        }
        return p;
    }));
}

void GuidedSession::onAnalysed() {
    std::shared_ptr<Pending> p = watcher_.result();
    StoredTrialInfo st;
    st.condition = QString::fromStdString(p->info.condition);
    st.label = p->label;
    st.status = QString::fromStdString(p->info.status);
    st.reason = p->reason;
    st.repetition = p->info.repetition;
    st.duration_s = p->rec.duration();
    bool waiting = false;  // kept locally: the registry's server is unreachable
    try {
        if (!p->writeError.isEmpty()) throw StorageError(p->writeError.toStdString());
        st.uuid = study_->registerTrial(p->info, p->rec.duration(),
                                        static_cast<qint64>(p->rec.recordedSamples()), &p->result);
    } catch (const ServerUnreachableError& e) {
        // Recording never depends on the server: the file is written and the journal kept; the
        // trial is registered from them when the server is back (MainWindow retries).
        st.uuid = QString::fromStdString(p->info.uuid);
        waiting = true;
        emit trialWaitingForRegistry(st.uuid, QString::fromStdString(e.what()));
    } catch (const std::exception& e) {
        // Nothing is lost: the trial's journal is kept and the study recovers it when it is next
        // opened; the examiner is told at once and may retry (the run stays on this trial).
        storingJournal_.reset();  // closed, kept: the study recovers it when it is next opened
        emit problem(tr("The trial could not be stored: %1").arg(QString::fromStdString(e.what())));
        setPhase(Phase::Flagged,
                 tr("Storing failed: %1. Free disk space or check the study folder, then redo.")
                     .arg(QString::fromStdString(e.what())));
        return;
    }
    if (storingJournal_ && !waiting) storingJournal_->remove();  // stored: the journal has done its job
    storingJournal_.reset();  // closed (and unlocked): kept while the trial waits for the registry
    stored_.push_back(st);
    if (protocol_.los) losResults_ = p->los;
    emit trialStored(st.uuid, st.label, st.status);
    if (abortAfterStore_) {
        abortAfterStore_ = false;
        setPhase(Phase::Aborted, tr("Run aborted; %1 trial(s) stored.").arg(stored_.size()));
        emit runFinished(static_cast<int>(stored_.size()), true);
        return;
    }
    if (st.status == QLatin1String("complete")) {
        if (opt_.auto_continue) {
            advance();
            return;
        }
        const bool last = step_ + 1 >= static_cast<int>(steps_.size());
        setPhase(Phase::Stored,
                 (last ? tr("%1 stored (%2 s). Redo it, or keep it to end the protocol (Space).")
                       : tr("%1 stored (%2 s). Redo it, or keep it and go on to the next "
                            "trial (Space)."))
                     .arg(st.label, QLocale().toString(st.duration_s, 'f', 1)));
    } else {
        setPhase(
            Phase::Flagged,
            tr("%1 stopped: %2. Redo this trial, keep it and go on, or abort.").arg(st.label, st.reason));
    }
}

void GuidedSession::advance() {
    ++step_;
    if (step_ >= static_cast<int>(steps_.size())) {
        setPhase(Phase::Finished, tr("Protocol complete: %1 trial(s) stored.").arg(stored_.size()));
        emit runFinished(static_cast<int>(stored_.size()), false);
        return;
    }
    startStepDevice();
}

void GuidedSession::stopTrial() {
    if (phase_ == Phase::Countdown) {
        countdownTimer_.stop();
        setPhase(Phase::Ready, tr("Countdown cancelled. %1").arg(currentStep()->condition.instructions));
    } else if (phase_ == Phase::Recording) {
        finishTrial(QStringLiteral("flagged"), tr("stopped by the examiner"), acq_->samples());
    }
}

void GuidedSession::redo() {
    if (phase_ == Phase::Stored && !stored_.empty()) {
        // The examiner redoes a complete trial: it stays in the study, marked as replaced.
        StoredTrialInfo& last = stored_.back();
        try {
            const auto row = study_->trial(last.uuid);
            study_->setReview(last.uuid, QStringLiteral("rejected"), tr("redone by the examiner"),
                              row ? row->notes : QString());
            last.status = QStringLiteral("rejected");
            emit trialRedone(last.uuid);
        } catch (const std::exception& e) {
            emit problem(tr("The trial to redo could not be marked rejected: %1")
                             .arg(QString::fromStdString(e.what())));
        }
    } else if (phase_ != Phase::Flagged) {
        return;
    }
    startStepDevice();
}

void GuidedSession::keepAndContinue() {
    if (phase_ != Phase::Flagged && phase_ != Phase::Stored) return;
    advance();
}

void GuidedSession::abortAndStore() {
    abort();
    if (phase_ != Phase::Analysing) return;
    // The trial's analysis and file write are under way in the pool: wait for them, then register
    // the trial now (this object is about to go; its queued 'finished' must not run it twice).
    disconnect(&watcher_, nullptr, this, nullptr);
    watcher_.waitForFinished();
    onAnalysed();
}

void GuidedSession::abort() {
    countdownTimer_.stop();
    if (phase_ == Phase::Recording) {
        abortAfterStore_ = true;
        finishTrial(QStringLiteral("aborted"), tr("aborted by the examiner"), acq_->samples());
        return;
    }
    if (phase_ == Phase::Analysing) {
        abortAfterStore_ = true;
        return;
    }
    if (phase_ == Phase::Finished || phase_ == Phase::Aborted) return;
    acq_->stop();
    setPhase(Phase::Aborted, tr("Run aborted; %1 trial(s) stored.").arg(stored_.size()));
    emit runFinished(static_cast<int>(stored_.size()), true);
}

}  // namespace swaylab
