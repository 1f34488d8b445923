#include "swaylab/devices/replay_device.h"

#include <cmath>

#include "swaylab/devices/clock.h"

namespace swaylab {

namespace {
Series cut(const Series& s, std::size_t b, std::size_t e) {
    if (s.empty()) return {};
    b = std::min(b, s.size());
    e = std::min(e, s.size());
    return Series(s.begin() + static_cast<std::ptrdiff_t>(b), s.begin() + static_cast<std::ptrdiff_t>(e));
}
}  // namespace

Recording sliceRecording(const Recording& r, std::size_t b, std::size_t e, std::size_t& imuFrom) {
    Recording o;
    o.fs = r.fs;
    o.geometry = r.geometry;
    o.subject = r.subject;
    o.condition = r.condition;
    o.metadata = r.metadata;
    o.time = cut(r.time, b, e);
    if (o.time.empty())
        for (std::size_t i = b; i < e; ++i) o.time.push_back(static_cast<double>(i) / r.fs);
    for (const auto& p : r.plates)
        o.plates.push_back({cut(p.fx, b, e), cut(p.fy, b, e), cut(p.fz, b, e), cut(p.mx, b, e),
                            cut(p.my, b, e), cut(p.mz, b, e)});
    if (r.load_cells) {
        LoadCells lc = *r.load_cells;
        lc.tl = cut(lc.tl, b, e), lc.tr = cut(lc.tr, b, e), lc.bl = cut(lc.bl, b, e),
        lc.br = cut(lc.br, b, e);
        o.load_cells = std::move(lc);
    }
    o.cop_ap = cut(r.cop_ap, b, e);
    o.cop_ml = cut(r.cop_ml, b, e);
    for (const auto& x : r.extra) o.extra.push_back({x.name, x.unit, cut(x.values, b, e)});
    o.truth_com_ap = cut(r.truth_com_ap, b, e);
    o.truth_com_ml = cut(r.truth_com_ml, b, e);
    o.truth_cop_ap = cut(r.truth_cop_ap, b, e);
    o.truth_cop_ml = cut(r.truth_cop_ml, b, e);
    if (r.imu && r.fs > 0) {
        // IMU samples up to the end time of this slice.
        const double tEnd = static_cast<double>(e) / r.fs;
        const auto& m = *r.imu;
        std::size_t ie = imuFrom;
        while (ie < m.size() && static_cast<double>(ie) / m.fs < tEnd - 1e-12) ++ie;
        if (e >= r.samples()) ie = m.size();
        ImuData d;
        d.fs = m.fs;
        d.time = cut(m.time, imuFrom, ie);
        d.acc_ap = cut(m.acc_ap, imuFrom, ie), d.acc_ml = cut(m.acc_ml, imuFrom, ie),
        d.acc_v = cut(m.acc_v, imuFrom, ie);
        d.gyro_ap = cut(m.gyro_ap, imuFrom, ie), d.gyro_ml = cut(m.gyro_ml, imuFrom, ie),
        d.gyro_v = cut(m.gyro_v, imuFrom, ie);
        o.truth_theta_ap = cut(r.truth_theta_ap, imuFrom, ie);
        o.truth_theta_ml = cut(r.truth_theta_ml, imuFrom, ie);
        o.imu = std::move(d);
        imuFrom = ie;
    }
    return o;
}

std::size_t imuIndexAt(const Recording& r, std::size_t b) {
    if (!r.imu || !(r.fs > 0)) return 0;
    const ImuData& m = *r.imu;
    const double t = b < r.time.size() ? r.time[b] : static_cast<double>(b) / r.fs;
    std::size_t k = 0;
    if (!m.time.empty())
        while (k < m.time.size() && m.time[k] < t - 1e-9) ++k;
    else if (m.fs > 0)
        k = static_cast<std::size_t>(std::ceil(t * m.fs - 1e-9));
    return std::min(k, m.size());
}

void shiftTime(Recording& r, double t0) {
    for (double& t : r.time) t -= t0;
    if (r.imu)
        for (double& t : r.imu->time) t -= t0;
    if (const auto e = clockEpoch(r)) setClockEpoch(r, *e + t0);  // the same instants in Unix time
}

ReplayDevice::ReplayDevice(Recording rec, Pacing pacing, double speed, std::string id)
    : rec_(std::move(rec)), pacing_(pacing), speed_(speed > 0 ? speed : 1.0), id_(std::move(id)) {}

DeviceDescriptor ReplayDevice::descriptor() const {
    DeviceDescriptor d;
    d.id = id_;
    d.vendor = "SwayLab";
    d.model = "file replay";
    d.plate_rate_hz = rec_.fs;
    d.imu_rate_hz = rec_.imu ? rec_.imu->fs : 0;
    return d;
}

void ReplayDevice::prepare() {
    if (!(rec_.fs > 0) || rec_.samples() == 0) {
        setState(DeviceState::Error, QStringLiteral("replay: the recording has no force-plate samples"));
        return;
    }
    if (!timer_) {
        timer_ = new QTimer(this);
        timer_->setTimerType(Qt::PreciseTimer);
        connect(timer_, &QTimer::timeout, this, &ReplayDevice::tick);
    }
    setState(DeviceState::Prepared);
}

void ReplayDevice::start() {
    if (!timer_) prepare();
    if (state() == DeviceState::Error) return;
    clock_.start();
    startOffset_ = static_cast<double>(next_) / rec_.fs;
    timer_->start(pacing_ == Pacing::Fast ? 0 : 20);
    setState(DeviceState::Running);
}

void ReplayDevice::stop() {
    if (timer_) timer_->stop();
    if (state() == DeviceState::Running) setState(DeviceState::Stopped);
}

void ReplayDevice::release() {
    stop();
    setState(DeviceState::Released);
}

void ReplayDevice::tare() {
    emit problem(QStringLiteral("replay: tare has no effect on recorded data"));
}

void ReplayDevice::tick() {
    const std::size_t n = rec_.samples();
    std::size_t end;
    if (pacing_ == Pacing::Fast) {
        end = std::min(n, next_ + static_cast<std::size_t>(std::max(1.0, 0.5 * rec_.fs)));
    } else {
        const double t = startOffset_ + speed_ * static_cast<double>(clock_.nsecsElapsed()) * 1e-9;
        end = std::min(n, static_cast<std::size_t>(std::floor(t * rec_.fs)));
    }
    if (end > next_) {
        SampleBlock b;
        b.device_time = static_cast<double>(next_) / rec_.fs;
        b.data = sliceRecording(rec_, next_, end, imuNext_);
        next_ = end;
        deliver(std::move(b));
    }
    if (next_ >= n) {
        timer_->stop();
        setState(DeviceState::Finished, QStringLiteral("replay complete"));
    }
}

}  // namespace swaylab
