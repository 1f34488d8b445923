#include "swaylab/ui/acquisition_session.h"

#include <cmath>

#include "swaylab/core/anthropometry.h"
#include "swaylab/core/cop.h"
#include "swaylab/core/quality.h"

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

void AcquisitionSession::setSubject(std::optional<double> height_m, std::optional<double> mass_kg) {
    if (height_m && mass_kg && *height_m > 0.5 && *mass_kg > 10)
        k_ = pendulumParams(Anthropometry::Breniere, *height_m, *mass_kg).k_ap();
    else
        k_ = 9.0;
}

void AcquisitionSession::start(std::unique_ptr<Device> device, double windowSeconds, double drainHz) {
    stop();
    window_ = windowSeconds;
    origin_ = 0;
    cop_.clear();
    com_.clear();
    imu_.clear();
    rec_ = {};
    haveLayout_ = false;
    lastDisplayT_ = lastImuDisplayT_ = -1e9;
    expectedSeq_ = 0;
    seqGaps_ = 0;
    clipped_ = 0;
    comInit_ = false;
    imuSeen_ = 0;
    thAp_ = thMl_ = imuOffAp_ = imuOffMl_ = 0;
    // Buffer for ~10 s of 20-ms blocks: the GUI may stall briefly without losing data.
    runner_ = std::make_unique<DeviceRunner>(std::move(device), 512);
    const std::uint64_t gen = ++generation_;
    lastState_ = DeviceState::Idle;
    connect(runner_->device(), &Device::stateChanged, this, [this, gen](DeviceState s, const QString& msg) {
        if (gen != generation_) return;  // a late signal of a device already replaced
        lastState_ = s;
        emit deviceState(s, msg);
        if (s == DeviceState::Finished || s == DeviceState::Error) {
            drain();
            emit finished();
        }
    });
    connect(runner_->device(), &Device::problem, this, [this, gen](const QString& m) {
        if (gen == generation_) emit deviceProblem(m);
    });
    runner_->prepare();
    runner_->start();
    timer_.start(static_cast<int>(1000.0 / drainHz));
}

void AcquisitionSession::stop() {
    timer_.stop();
    ++generation_;  // state signals still queued from this device are stale from now on
    if (runner_) {
        runner_->shutdown();
        drain();
        runner_.reset();
        if (lastState_ != DeviceState::Error && lastState_ != DeviceState::Finished)
            emit deviceState(DeviceState::Stopped, QString());  // an error stays on show
    }
}

std::uint64_t AcquisitionSession::droppedSamples() const {
    return runner_ ? runner_->buffer()->droppedSamples() : 0;
}

namespace {
std::uint64_t metaCount(const Recording& r, const char* key) {
    const auto it = r.metadata.find(key);
    if (it == r.metadata.end()) return 0;
    char* end = nullptr;
    return std::strtoull(it->second.c_str(), &end, 10);
}
}  // namespace

std::uint64_t AcquisitionSession::linkLostSamples() const {
    return metaCount(rec_, link_key::kLost);
}

std::uint64_t AcquisitionSession::linkGaps() const {
    return metaCount(rec_, link_key::kGaps);
}

void AcquisitionSession::tareNext(double seconds) {
    tareSeconds_ = seconds;
    tareAcc_ = {};
    tareRemaining_ = 1;  // sized from the rate at the next drain
    tare_.reset();
}

double AcquisitionSession::loadAt(std::size_t i) const {
    double fz = 0;
    for (const auto& p : rec_.plates)
        if (i < p.fz.size()) fz += p.fz[i];
    if (rec_.plates.empty() && rec_.load_cells && i < rec_.load_cells->size()) {
        const auto& c = *rec_.load_cells;
        fz = c.tl[i] + c.tr[i] + c.bl[i] + c.br[i];
    }
    return fz;
}

std::optional<std::pair<double, double>> AcquisitionSession::leftRightAt(std::size_t i) const {
    if (rec_.load_cells && i < rec_.load_cells->size()) {
        const auto& c = *rec_.load_cells;
        return std::make_pair(c.tl[i] + c.bl[i], c.tr[i] + c.br[i]);
    }
    if (rec_.plates.size() == 2 && i < rec_.plates[0].fz.size() && i < rec_.plates[1].fz.size()) {
        // Two plates: the one further to the subject's left carries the left foot.
        const bool firstLeft =
            rec_.geometry.size() < 2 || rec_.geometry[0].centre_ml <= rec_.geometry[1].centre_ml;
        const double a = rec_.plates[0].fz[i], b = rec_.plates[1].fz[i];
        return firstLeft ? std::make_pair(a, b) : std::make_pair(b, a);
    }
    return std::nullopt;
}

void AcquisitionSession::accumulateTare(const Recording& d) {
    const std::size_t n = d.samples();
    if (tareAcc_.samples == 0) {
        tareAcc_.plates.assign(d.plates.size(), {0, 0, 0, 0, 0, 0});
        if (d.load_cells) tareAcc_.cells = std::array<double, 4>{0, 0, 0, 0};
        tareRemaining_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(tareSeconds_ * d.fs)));
    }
    const std::size_t take = std::min(n, tareRemaining_);
    for (std::size_t p = 0; p < d.plates.size() && p < tareAcc_.plates.size(); ++p) {
        const SixAxis& s = d.plates[p];
        const Series* ch[6] = {&s.fx, &s.fy, &s.fz, &s.mx, &s.my, &s.mz};
        for (int c = 0; c < 6; ++c)
            for (std::size_t i = 0; i < take && i < ch[c]->size(); ++i) tareAcc_.plates[p][c] += (*ch[c])[i];
    }
    if (d.load_cells && tareAcc_.cells) {
        const auto& lc = *d.load_cells;
        const Series* ch[4] = {&lc.tl, &lc.tr, &lc.bl, &lc.br};
        for (int c = 0; c < 4; ++c)
            for (std::size_t i = 0; i < take && i < ch[c]->size(); ++i) (*tareAcc_.cells)[c] += (*ch[c])[i];
    }
    tareAcc_.samples += take;
    tareRemaining_ -= take;
    if (tareRemaining_ == 0) {
        const double k = 1.0 / static_cast<double>(tareAcc_.samples);
        for (auto& p : tareAcc_.plates)
            for (double& v : p) v *= k;
        if (tareAcc_.cells)
            for (double& v : *tareAcc_.cells) v *= k;
        tare_ = tareAcc_;
        double fz = 0;
        for (const auto& p : tare_->plates) fz += p[2];
        if (tare_->cells)
            fz += (*tare_->cells)[0] + (*tare_->cells)[1] + (*tare_->cells)[2] + (*tare_->cells)[3];
        emit tared(
            tr("Plate tared over %1 samples (vertical offset %2 N).").arg(tare_->samples).arg(fz, 0, 'f', 1));
    }
}

void AcquisitionSession::applyTare(Recording& d) const {
    if (!tare_) return;
    for (std::size_t p = 0; p < d.plates.size() && p < tare_->plates.size(); ++p) {
        SixAxis& s = d.plates[p];
        Series* ch[6] = {&s.fx, &s.fy, &s.fz, &s.mx, &s.my, &s.mz};
        for (int c = 0; c < 6; ++c)
            for (double& v : *ch[c]) v -= tare_->plates[p][static_cast<std::size_t>(c)];
    }
    if (d.load_cells && tare_->cells) {
        auto& lc = *d.load_cells;
        Series* ch[4] = {&lc.tl, &lc.tr, &lc.bl, &lc.br};
        for (int c = 0; c < 4; ++c)
            for (double& v : *ch[c]) v -= (*tare_->cells)[static_cast<std::size_t>(c)];
    }
}

void AcquisitionSession::setTimeOrigin(double deviceTime) {
    origin_ = deviceTime;
    cop_.clear();
    com_.clear();
    imu_.clear();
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
        if (tareRemaining_ > 0) accumulateTare(d);
        applyTare(d);
        // Clipping: samples pinned at an extreme (per block; runs crossing blocks count per part).
        for (const auto& p : d.plates) clipped_ += countSaturated(p.fz, 5);
        if (d.load_cells)
            for (const Series* c :
                 {&d.load_cells->tl, &d.load_cells->tr, &d.load_cells->bl, &d.load_cells->br})
                clipped_ += countSaturated(*c, 5);
        // Live COP of the block (threshold 20 N: the display shows whatever is on the plate).
        CopSeries c;
        if (!d.plates.empty())
            c = copFromSixAxis(d.plates.front(), d.geometry.empty() ? PlateGeometry{} : d.geometry.front(),
                               20.0);
        else if (d.load_cells)
            c = copFromLoadCells(*d.load_cells, 20.0);
        const double dt = d.fs > 0 ? 1.0 / d.fs : 0.01;
        const double w = std::sqrt(k_);
        for (std::size_t i = 0; i < c.ap.size(); ++i) {
            const double t = i < d.time.size() ? d.time[i] : b.device_time + static_cast<double>(i) * dt;
            const double ap = c.ap[i], ml = c.ml[i];
            if (std::isfinite(ap) && std::isfinite(ml)) {
                if (!comInit_) {
                    comAp_ = ap, comMl_ = ml, comVap_ = comVml_ = 0;
                    comInit_ = true;
                }
                // x'' = ω²(u − x) − 2ω·x', semi-implicit Euler (stable for ω·dt ≪ 1).
                comVap_ += dt * (w * w * (ap - comAp_) - 2.0 * w * comVap_);
                comVml_ += dt * (w * w * (ml - comMl_) - 2.0 * w * comVml_);
                comAp_ += dt * comVap_;
                comMl_ += dt * comVml_;
            }
            if (t - lastDisplayT_ >= 1.0 / displayRate_ - 1e-9) {
                cop_.append(t - origin_, ap, ml, window_);
                com_.append(t - origin_, comAp_, comMl_, window_);
                lastDisplayT_ = t;
            }
        }
        if (!c.fz.empty()) lastLoad_ = c.fz.back();
        if (d.imu && d.imu->size() > 0 && d.imu->fs > 0) {
            const ImuData& m = *d.imu;
            const double di = 1.0 / m.fs, tau = 1.0, a = tau / (tau + di);
            const double t0 = b.device_time;
            for (std::size_t i = 0; i < m.size(); ++i) {
                const double accAp = -std::atan2(m.acc_ap[i], m.acc_v[i]);
                const double accMl = -std::atan2(m.acc_ml[i], m.acc_v[i]);
                if (imuSeen_ == 0) thAp_ = accAp, thMl_ = accMl;
                if (m.hasGyro()) {
                    thAp_ = a * (thAp_ + m.gyro_ap[i] * di) + (1 - a) * accAp;
                    thMl_ = a * (thMl_ + m.gyro_ml[i] * di) + (1 - a) * accMl;
                } else {
                    thAp_ = a * thAp_ + (1 - a) * accAp;
                    thMl_ = a * thMl_ + (1 - a) * accMl;
                }
                ++imuSeen_;
                const std::size_t settle = static_cast<std::size_t>(m.fs);  // first second: mounting offset
                if (imuSeen_ <= settle) {
                    imuOffAp_ += (thAp_ - imuOffAp_) / static_cast<double>(imuSeen_);
                    imuOffMl_ += (thMl_ - imuOffMl_) / static_cast<double>(imuSeen_);
                    continue;
                }
                const double t = i < m.time.size() ? m.time[i] : t0 + static_cast<double>(i) * di;
                if (t - lastImuDisplayT_ >= 1.0 / 100.0 - 1e-9) {
                    imu_.append(t - origin_, thAp_ - imuOffAp_, thMl_ - imuOffMl_, window_);
                    lastImuDisplayT_ = t;
                }
            }
        }
        appendBlock(rec_, d);  // everything, at full rate, for the trial
    }
    // What the ring buffer had to drop goes with the trial, not only on screen.
    rec_.metadata["acquisition.dropped_samples"] = std::to_string(runner_->buffer()->droppedSamples());
    rec_.metadata["acquisition.sequence_gaps"] = std::to_string(seqGaps_);
    rec_.metadata["acquisition.clipped_samples"] = std::to_string(clipped_);
    if (tare_) {
        std::string s;
        for (const auto& p : tare_->plates)
            for (double v : p) s += (s.empty() ? "" : ",") + std::to_string(v);
        if (tare_->cells)
            for (double v : *tare_->cells) s += (s.empty() ? "" : ",") + std::to_string(v);
        rec_.metadata["acquisition.tare_offsets"] =
            s;  // plates: fx,fy,fz [N],mx,my,mz [N·m]; cells tl,tr,bl,br [N]
    }
    emit updated();
}

}  // namespace swaylab
