#pragma once
// GUI-thread side of acquisition: drains the device's ring buffer on one 30 Hz timer (never one
// signal per sample), keeps time-bounded decimated buffers for the live plots, and accumulates the
// full recording for analysis and storage.
#include <QObject>
#include <QTimer>
#include <array>
#include <deque>
#include <memory>
#include <optional>

#include "swaylab/devices/device.h"

namespace swaylab {

/// A time-bounded, decimated (≤ displayRate) series for plotting.
struct LiveSeries {
    std::deque<double> t, ap, ml;
    void append(double time, double a, double m, double window);
    void clear() { t.clear(), ap.clear(), ml.clear(); }
};

/// Software tare: the mean of each load channel over a stretch with the plate empty, subtracted
/// from everything recorded afterwards (and recorded in the trial's metadata).
struct TareOffsets {
    std::vector<std::array<double, 6>> plates;   // fx, fy, fz [N], mx, my, mz [N·m] per plate
    std::optional<std::array<double, 4>> cells;  // tl, tr, bl, br [N]
    std::size_t samples = 0;
};

class AcquisitionSession : public QObject {
    Q_OBJECT
  public:
    explicit AcquisitionSession(QObject* parent = nullptr);
    ~AcquisitionSession() override;
    /// Takes ownership of the device; starts it in its worker thread.
    void start(std::unique_ptr<Device> device, double windowSeconds = 60.0, double drainHz = 30.0);
    void stop();
    bool running() const { return runner_ != nullptr; }
    Device* device() const { return runner_ ? runner_->device() : nullptr; }
    const LiveSeries& cop() const { return cop_; }
    /// Live COM estimate: COP through a causal critically damped 2nd-order low-pass at ω = √k (the
    /// pendulum's own frequency). For display only; trials use the chosen COM estimator offline.
    const LiveSeries& com() const { return com_; }
    /// Live trunk sway angle [rad] (complementary filter of gyroscope and accelerometer), relative
    /// to the first second; empty without an IMU.
    const LiveSeries& imuAngle() const { return imu_; }
    const Recording& recording() const { return rec_; }
    std::size_t samples() const { return rec_.samples(); }
    std::uint64_t droppedSamples() const;
    std::uint64_t sequenceGaps() const { return seqGaps_; }
    /// What the device's link reported so far (a serial device's link.* counters): samples lost
    /// between sequence numbers, and the gaps they were lost in.
    std::uint64_t linkLostSamples() const;
    std::uint64_t linkGaps() const;
    /// Samples pinned at a channel's extreme (saturation / clipping) since start.
    std::uint64_t clippedSamples() const { return clipped_; }
    std::uint64_t drains() const { return drains_; }
    double displayRateHz() const { return displayRate_; }
    double lastLoadN() const { return lastLoad_; }
    /// Total vertical load [N] of plate sample i (tared), and the left/right shares where the
    /// hardware tells them apart (four load cells or two plates).
    double loadAt(std::size_t i) const;
    std::optional<std::pair<double, double>> leftRightAt(std::size_t i) const;
    /// Body height [m] and mass [kg] for the live COM filter.
    void setSubject(std::optional<double> height_m, std::optional<double> mass_kg);
    /// Averages the next `seconds` of data as the empty-plate offsets; emits tared() when done.
    void tareNext(double seconds = 0.5);
    bool taring() const { return tareRemaining_ > 0; }
    const std::optional<TareOffsets>& tare() const { return tare_; }
    void clearTare() { tare_.reset(); }
    /// The live series' time axis counts from this device time [s]: a trial's start, so that the
    /// plots show the trial's elapsed time. Clears what the series hold. start() resets it to 0.
    void setTimeOrigin(double deviceTime);
    /// Drains once now (also called by the timer); public for tests and benchmarks.
    void drain();

  signals:
    /// Once per drain that brought data.
    void updated();
    void deviceState(swaylab::DeviceState state, QString message);
    /// Checksum errors, sequence gaps, taring messages: one line for the status bar.
    void deviceProblem(QString message);
    void tared(QString summary);
    void finished();

  private:
    void applyTare(Recording& d) const;
    void accumulateTare(const Recording& d);
    std::unique_ptr<DeviceRunner> runner_;
    QTimer timer_;
    LiveSeries cop_, com_, imu_;
    double origin_ = 0;  // device time shown as 0 [s]
    Recording rec_;
    double window_ = 60.0, displayRate_ = 100.0, lastDisplayT_ = -1e9, lastImuDisplayT_ = -1e9,
           lastLoad_ = 0.0;
    std::uint64_t drains_ = 0, expectedSeq_ = 0, seqGaps_ = 0, clipped_ = 0;
    bool haveLayout_ = false;
    std::uint64_t generation_ = 0;
    DeviceState lastState_ = DeviceState::Idle;  // which device the queued state signals belong to
    // Live COM filter state [m], [m/s] and gain k [s⁻²].
    double k_ = 9.0, comAp_ = 0, comMl_ = 0, comVap_ = 0, comVml_ = 0;
    bool comInit_ = false;
    // Live IMU angle state [rad].
    double thAp_ = 0, thMl_ = 0, imuOffAp_ = 0, imuOffMl_ = 0;
    std::size_t imuSeen_ = 0;
    // Tare accumulation.
    std::optional<TareOffsets> tare_;
    TareOffsets tareAcc_;
    std::size_t tareRemaining_ = 0;
    double tareSeconds_ = 0.5;
};

}  // namespace swaylab
