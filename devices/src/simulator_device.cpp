#include "swaylab/devices/simulator_device.h"

#include <cmath>

#include "swaylab/core/errors.h"

namespace swaylab {

SimulatorDevice::SimulatorDevice(const SimulationParams& p, Pacing pacing, double blockSeconds, double speed)
    : params_(p), pacing_(pacing), blockSeconds_(blockSeconds), speed_(speed > 0 ? speed : 1.0) {}

void SimulatorDevice::lean(double ap_rad, double ml_rad, double reaction_s, double move_s) {
    if (!sim_) return;
    sim_->addLean({sim_->time() + reaction_s, ap_rad, ml_rad, move_s});
}

DeviceDescriptor SimulatorDevice::descriptor() const {
    DeviceDescriptor d;
    d.id = "sim";
    d.vendor = "SwayLab";
    d.model = "physiological simulator (" + params_.condition + ")";
    d.plate_rate_hz = params_.fp_rate_hz;
    d.imu_rate_hz = params_.imu ? params_.imu_rate_hz : 0.0;
    for (const char* f : {"fx", "fy", "fz"})
        d.channels.push_back({f, "N", f[1] == 'x' ? "ap" : f[1] == 'y' ? "ml" : "v", "plate"});
    for (const char* m : {"mx", "my", "mz"})
        d.channels.push_back({m, "N.m", m[1] == 'x' ? "ap" : m[1] == 'y' ? "ml" : "v", "plate"});
    if (params_.imu) {
        for (const char* a : {"acc_ap", "acc_ml", "acc_v"}) d.channels.push_back({a, "m/s^2", a + 4, "imu"});
        for (const char* g : {"gyro_ap", "gyro_ml", "gyro_v"})
            d.channels.push_back({g, "rad/s", g + 5, "imu"});
    }
    return d;
}

void SimulatorDevice::prepare() {
    try {
        sim_ = std::make_unique<BodySimulator>(params_);
    } catch (const AnalysisError& e) {
        setState(DeviceState::Error, QString::fromStdString(e.what()));
        return;
    }
    if (!timer_) {
        timer_ = new QTimer(this);
        timer_->setTimerType(Qt::PreciseTimer);
        connect(timer_, &QTimer::timeout, this, &SimulatorDevice::tick);
    }
    setState(DeviceState::Prepared);
}

void SimulatorDevice::start() {
    if (!sim_) prepare();
    if (state() == DeviceState::Error) return;
    clock_.start();
    timer_->start(pacing_ == Pacing::Fast ? 0
                                          : std::max(1, static_cast<int>(std::lround(blockSeconds_ * 1000))));
    setState(DeviceState::Running);
}

void SimulatorDevice::stop() {
    if (timer_) timer_->stop();
    if (state() == DeviceState::Running) setState(DeviceState::Stopped);
}

void SimulatorDevice::release() {
    if (timer_) timer_->stop();
    sim_.reset();
    setState(DeviceState::Released);
}

void SimulatorDevice::tare() {
    // The simulated plate's offset is its drift; taring removes what has accumulated so far.
    if (sim_) {
        const double t = static_cast<double>(sim_->producedPlateSamples()) / params_.fp_rate_hz;
        fzOffset_ = params_.fz_drift_n * t / params_.duration_s;
    }
    emit problem(QStringLiteral("simulator tared"));
}

void SimulatorDevice::tick() {
    if (!sim_ || sim_->finished()) return;
    std::size_t want;
    if (pacing_ == Pacing::Fast) {
        want = static_cast<std::size_t>(std::max(1.0, 0.5 * params_.fp_rate_hz));
    } else {
        // Absolute deadline: everything due by now, whatever the timer's jitter.
        const double elapsed = static_cast<double>(clock_.nsecsElapsed()) * 1e-9 * speed_;
        const auto due = static_cast<std::size_t>(std::floor(elapsed * params_.fp_rate_hz));
        if (due <= sim_->producedPlateSamples()) return;
        want = due - sim_->producedPlateSamples();
    }
    SampleBlock b;
    b.device_time = static_cast<double>(sim_->producedPlateSamples()) / params_.fp_rate_hz;
    b.data = sim_->emptyRecording();
    sim_->generate(want, b.data);
    if (fzOffset_ != 0.0)
        for (double& v : b.data.plates.front().fz) v -= fzOffset_;
    deliver(std::move(b));
    if (sim_->finished()) {
        timer_->stop();
        setState(DeviceState::Finished, QStringLiteral("trial complete"));
    }
}

}  // namespace swaylab
