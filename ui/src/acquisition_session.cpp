#include "swaylab/ui/acquisition_session.h"

#include "swaylab/core/cop.h"

namespace swaylab {

void LiveSeries::append(double time, double a, double m, double window) {
    t.push_back(time);
    ap.push_back(a);
    ml.push_back(m);
    while (!t.empty() && t.front() < time - window) {
        t.pop_front();
        ap.pop_front();
        ml.pop_front();
    }
}

AcquisitionSession::AcquisitionSession(QObject* parent) : QObject(parent) {
    connect(&timer_, &QTimer::timeout, this, &AcquisitionSession::drain);
}

AcquisitionSession::~AcquisitionSession() {
    stop();
}

void AcquisitionSession::start(std::unique_ptr<Device> device, double windowSeconds, double drainHz) {
    stop();
    window_ = windowSeconds;
    cop_ = {};
    rec_ = {};
    haveLayout_ = false;
    lastDisplayT_ = -1e9;
    expectedSeq_ = 0;
    seqGaps_ = 0;
    // Buffer for ~10 s of 20-ms blocks: the GUI may stall briefly without losing data.
    runner_ = std::make_unique<DeviceRunner>(std::move(device), 512);
    connect(runner_->device(), &Device::stateChanged, this, [this](DeviceState s, const QString& msg) {
        emit deviceState(s, msg);
        if (s == DeviceState::Finished || s == DeviceState::Error) {
            drain();
            emit finished();
        }
    });
    connect(runner_->device(), &Device::problem, this, &AcquisitionSession::deviceProblem);
    runner_->prepare();
    runner_->start();
    timer_.start(static_cast<int>(1000.0 / drainHz));
}

void AcquisitionSession::stop() {
    timer_.stop();
    if (runner_) {
        runner_->shutdown();
        drain();
        runner_.reset();
    }
}

std::uint64_t AcquisitionSession::droppedSamples() const {
    return runner_ ? runner_->buffer()->droppedSamples() : 0;
}

void AcquisitionSession::drain() {
    if (!runner_) return;
    auto blocks = runner_->buffer()->pullAll();
    if (blocks.empty()) return;
    ++drains_;
    for (auto& b : blocks) {
        if (b.sequence != expectedSeq_) ++seqGaps_;
        expectedSeq_ = b.sequence + 1;
        Recording& d = b.data;
        if (!haveLayout_) {
            haveLayout_ = true;
            displayRate_ = std::min(100.0, d.fs);
        }
        // Live COP of the block (threshold 20 N: the display shows whatever is on the plate).
        CopSeries c;
        if (!d.plates.empty())
            c = copFromSixAxis(d.plates.front(), d.geometry.empty() ? PlateGeometry{} : d.geometry.front(),
                               20.0);
        else if (d.load_cells)
            c = copFromLoadCells(*d.load_cells, 20.0);
        for (std::size_t i = 0; i < c.ap.size(); ++i) {
            const double t = i < d.time.size() ? d.time[i] : b.device_time + static_cast<double>(i) / d.fs;
            if (t - lastDisplayT_ >= 1.0 / displayRate_ - 1e-9) {
                cop_.append(t, c.ap[i], c.ml[i], window_);
                lastDisplayT_ = t;
            }
        }
        if (!c.fz.empty()) lastLoad_ = c.fz.back();
        appendBlock(rec_, d);  // everything, at full rate, for the trial
    }
    // What the ring buffer had to drop goes with the trial, not only on screen.
    rec_.metadata["acquisition.dropped_samples"] = std::to_string(runner_->buffer()->droppedSamples());
    rec_.metadata["acquisition.sequence_gaps"] = std::to_string(seqGaps_);
    emit updated();
}

}  // namespace swaylab
