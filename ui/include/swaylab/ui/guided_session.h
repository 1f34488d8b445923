#pragma once
// The guided acquisition of one protocol run: tare the empty plate, check that the patient is on
// it, show the instructions and a countdown, record each condition with automatic stop on a
// step-off or a lifted foot, offer a redo, and analyse and store every trial in the study.
//
// Phases advance on the *data* (sample indices of the accumulated recording), never on how fast
// blocks arrive, so the same run works in real time and with a simulator running faster than real
// time (tests). Only the countdown is wall-clock time.
#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QObject>
#include <QTimer>
#include <array>
#include <functional>
#include <memory>
#include <optional>

#include "swaylab/core/analysis.h"
#include "swaylab/core/los.h"
#include "swaylab/core/stance_checks.h"
#include "swaylab/storage/journal.h"
#include "swaylab/storage/study.h"
#include "swaylab/ui/protocol.h"

namespace swaylab {

class AcquisitionSession;
class Device;

struct GuidedOptions {
    double countdown_s = 3.0;          // instructions → recording [s of wall-clock time]
    double tare_s = 0.5;               // empty-plate averaging [s]
    double weight_window_s = 1.0;      // load must be steady over this stretch [s]
    double weight_tolerance = 0.15;    // |load − m·g| ≤ tolerance·m·g
    double min_load_n = 150.0;         // without a recorded mass: at least this load [N]
    double step_off_fraction = 0.30;   // load < fraction·m·g → stepped off
    double foot_lift_fraction = 0.05;  // one side < fraction of the load → a foot lifted
    double check_min_s = 0.20;         // a check must hold this long before it stops the trial [s]
    bool auto_tare = false;            // tare at once when the first device starts (plate known empty)
    bool auto_start = false;           // start each trial as soon as the weight check passes
    /// Go on to the next trial at once after a complete one; without it the examiner is offered
    /// Redo and Keep and continue after every trial (unattended runs and tests set it).
    bool auto_continue = false;
    /// The device runs faster than real time: a trial starts at the sample where the previous
    /// phase ended rather than at the newest sample.
    bool fast = false;
    bool speak = false;  // speak the instructions (espeak-ng or spd-say when installed)
    QString examiner;
    unsigned seed = 0;  // condition order when randomised (0: from the clock); recorded with the trial
    std::optional<Conventions> conventions;  // analysis conventions (default: preset bds)
    /// Plate geometry from the settings, for devices that do not report their own (serial, WBB).
    std::optional<PlateGeometry> plate;
    bool flip_ap = false, flip_ml = false;  // load-cell boards mounted the other way round
};

struct StoredTrialInfo {
    QString uuid, condition, label, status, reason;
    int repetition = 1;
    double duration_s = 0;
};

class GuidedSession : public QObject {
    Q_OBJECT
  public:
    enum class Phase {
        Idle,
        Tare,
        WeightCheck,
        Ready,
        Countdown,
        Recording,
        Analysing,
        Flagged,
        Stored,  // a complete trial stored: the examiner redoes it or keeps it and goes on
        Finished,
        Aborted
    };
    Q_ENUM(Phase)
    using DeviceFactory = std::function<std::unique_ptr<Device>(const ProtocolStep&, const Protocol&)>;

    GuidedSession(AcquisitionSession* acq, Study* study, const Patient& patient, Protocol protocol,
                  DeviceFactory factory, GuidedOptions opt = {}, QObject* parent = nullptr);
    ~GuidedSession() override;

    void begin();
    void tareNow();                     // Tare phase: the plate is empty
    void continueWithoutWeightCheck();  // WeightCheck: the examiner overrides
    void startTrial();                  // Ready: countdown, then recording
    void stopTrial();                   // Countdown: back to Ready; Recording: stop, keep, offer redo
    /// Flagged or Stored: record the same condition again (a stored complete trial is marked
    /// rejected, "redone by the examiner", in the study: kept, but out of the medians and norms).
    void redo();
    void keepAndContinue();  // Flagged or Stored: keep the trial, go on
    void abort();            // anywhere: what was recorded is stored, the run ends
    /// abort(), and the trial being recorded or analysed stored before this returns (the run is
    /// about to be replaced or the window closed). Waits at most for one analysis and file write.
    void abortAndStore();
    /// A run that is neither idle nor over.
    bool active() const {
        return phase_ != Phase::Idle && phase_ != Phase::Finished && phase_ != Phase::Aborted;
    }

    Phase phase() const { return phase_; }
    static QString phaseName(Phase p);
    const Protocol& protocol() const { return protocol_; }
    const std::vector<ProtocolStep>& steps() const { return steps_; }
    int stepIndex() const { return step_; }
    const ProtocolStep* currentStep() const;
    double elapsedSeconds() const;
    double trialSeconds() const { return protocol_.trialSeconds(); }
    const std::vector<StoredTrialInfo>& stored() const { return stored_; }
    QString message() const { return message_; }
    /// LOS: the targets [°], the current target (−1: centre) and the last trial's measures.
    const std::array<LosTarget, 8>& losTargetsDeg() const { return targets_; }
    int losTarget() const { return losTarget_; }
    const std::vector<LosDirectionResult>& losResults() const { return losResults_; }
    double bodyWeightN() const;

  signals:
    void phaseChanged(swaylab::GuidedSession::Phase phase, QString message);
    void countdownTick(int secondsLeft);
    void recordingProgress(double elapsed_s, double total_s);
    void trialStored(QString uuid, QString label, QString status);
    void trialRedone(QString uuid);  // a stored complete trial marked rejected: recorded again
    void losTargetChanged(int index);
    void problem(QString message);
    /// A trial stored in its file and journal but not registered: the registry's server could not
    /// be reached (`why`). It is registered when the server is back.
    void trialWaitingForRegistry(QString uuid, QString why);
    void runFinished(int trialsStored, bool aborted);

  private:
    void setPhase(Phase p, const QString& msg);
    void startStepDevice();
    void onData();
    void onDeviceEnded();
    void beginRecording();
    void finishTrial(const QString& status, const QString& reason, std::size_t end);
    void onAnalysed();
    void advance();
    void speak(const QString& text);

    AcquisitionSession* acq_;
    Study* study_;
    Patient patient_;
    Protocol protocol_;
    DeviceFactory factory_;
    GuidedOptions opt_;
    std::vector<ProtocolStep> steps_;
    int step_ = -1;
    Phase phase_ = Phase::Idle;
    QString message_;
    unsigned seed_ = 0;
    std::size_t cursor_ = 0, recordStart_ = 0, scanPos_ = 0;
    std::size_t imuStart_ = 0;  // the trial's first IMU sample
    double trialT0_ = 0;        // the device time of the trial's first plate sample [s]
    // The stance checks (core/stance_checks), made when first needed and reset per trial.
    std::optional<SteadyWeightDetector> weightCheck_;
    std::optional<StepOffDetector> stepOff_;
    std::optional<FootLiftDetector> footLift_;
    // Acquisition journal of the trial being recorded (written in its own thread): what reaches the
    // screen reaches the disk within ~0.3 s; removed once the trial is stored, recovered at the next
    // opening of the study after a crash.
    void journalUpTo(std::size_t end);
    std::unique_ptr<AsyncJournal> journal_, storingJournal_;
    std::size_t journaled_ = 0, journalImu_ = 0;
    std::uint64_t journalSeq_ = 0;
    bool journalErrorShown_ = false;
    std::string trialUuid_;
    QTimer countdownTimer_;
    int countdownLeft_ = 0;
    bool abortAfterStore_ = false, deviceEnded_ = false;
    bool weightCheckSkipped_ = false;  // for the trial about to be recorded: said in its metadata
    QString deviceMessage_;
    std::string deviceId_;
    // LOS
    std::array<LosTarget, 8> targets_{};
    int losTarget_ = -1;
    std::vector<double> cues_;
    std::vector<LosDirectionResult> losResults_;
    // Analysis in a worker thread, storage back in the GUI thread.
    struct Pending {
        Recording rec;
        TrialInfo info;
        TrialResult result;
        std::vector<LosDirectionResult> los;
        QString label, reason;
        QString writeError;  // the trial file could not be written (worker thread)
    };
    QFutureWatcher<std::shared_ptr<Pending>> watcher_;
    std::vector<StoredTrialInfo> stored_;
};

}  // namespace swaylab
