#pragma once
// GUI-thread side of acquisition: drains the device's ring buffer on one 30 Hz timer (never one
// signal per sample), keeps time-bounded decimated buffers for the live plots, and accumulates the
// full recording for analysis and storage.
#include <QObject>
#include <QTimer>
#include <deque>
#include <memory>

#include "swaylab/devices/device.h"

namespace swaylab {

/// A time-bounded, decimated (≤ displayRate) series for plotting.
struct LiveSeries {
    std::deque<double> t, ap, ml;
    void append(double time, double a, double m, double window);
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
    const LiveSeries& cop() const { return cop_; }
    const Recording& recording() const { return rec_; }
    std::uint64_t droppedSamples() const;
    std::uint64_t drains() const { return drains_; }
    double displayRateHz() const { return displayRate_; }
    double lastLoadN() const { return lastLoad_; }
    /// Drains once now (also called by the timer); public for tests and benchmarks.
    void drain();

  signals:
    /// Once per drain that brought data.
    void updated();
    void deviceState(swaylab::DeviceState state, QString message);
    /// Checksum errors, sequence gaps, taring messages: one line for the status bar.
    void deviceProblem(QString message);
    void finished();

  private:
    std::unique_ptr<DeviceRunner> runner_;
    QTimer timer_;
    LiveSeries cop_;
    Recording rec_;
    double window_ = 60.0, displayRate_ = 100.0, lastDisplayT_ = -1e9, lastLoad_ = 0.0;
    std::uint64_t drains_ = 0, expectedSeq_ = 0, seqGaps_ = 0;
    bool haveLayout_ = false;
};

}  // namespace swaylab
