#include "swaylab/devices/ring_buffer.h"

#include <algorithm>

namespace swaylab {

BlockRingBuffer::BlockRingBuffer(std::size_t capacityBlocks)
    : capacity_(capacityBlocks ? capacityBlocks : 1) {}

void BlockRingBuffer::push(SampleBlock&& b) {
    SampleBlock dropped;  // destroyed outside the lock
    bool drop = false;
    {
        std::lock_guard lock(mutex_);
        if (blocks_.size() >= capacity_) {
            dropped = std::move(blocks_.front());
            blocks_.pop_front();
            drop = true;
        }
        blocks_.push_back(std::move(b));
    }
    pushed_.fetch_add(1, std::memory_order_relaxed);
    if (drop) {
        droppedBlocks_.fetch_add(1, std::memory_order_relaxed);
        droppedSamples_.fetch_add(dropped.plateSamples(), std::memory_order_relaxed);
    }
}

std::vector<SampleBlock> BlockRingBuffer::pullAll() {
    std::deque<SampleBlock> taken;
    {
        std::lock_guard lock(mutex_);
        taken.swap(blocks_);
    }
    return {std::make_move_iterator(taken.begin()), std::make_move_iterator(taken.end())};
}

std::size_t BlockRingBuffer::size() const {
    std::lock_guard lock(mutex_);
    return blocks_.size();
}

namespace {
double stamp(const Series& time, std::size_t i, double fs) {
    return i < time.size() ? time[i] : fs > 0 ? static_cast<double>(i) / fs : 0.0;
}
}  // namespace

std::optional<double> recordedUntil(const Recording& r) {
    std::optional<double> until;
    auto stream = [&](const Series& time, std::size_t n, double fs) {
        if (n == 0 || !(fs > 0)) return;
        const double next = stamp(time, n - 1, fs) + 1.0 / fs;
        until = until ? std::min(*until, next) : next;
    };
    stream(r.time, r.samples(), r.fs);
    if (r.imu) stream(r.imu->time, r.imu->size(), r.imu->fs);
    return until;
}

double recordedFrom(const Recording& r) {
    if (!r.time.empty()) return r.time.front();
    return r.imu && !r.imu->time.empty() ? r.imu->time.front() : 0.0;
}

void truncateRecording(Recording& r, double end_s) {
    auto keep = [&](const Series& time, std::size_t n, double fs) {
        std::size_t k = 0;
        while (k < n && stamp(time, k, fs) < end_s - 1e-9) ++k;
        return k;
    };
    auto cut = [](Series& s, std::size_t k) {
        if (s.size() > k) s.resize(k);
    };
    const std::size_t k = keep(r.time, r.samples(), r.fs);
    cut(r.time, k);
    for (SixAxis& p : r.plates)
        for (Series* s : {&p.fx, &p.fy, &p.fz, &p.mx, &p.my, &p.mz}) cut(*s, k);
    if (r.load_cells)
        for (Series* s : {&r.load_cells->tl, &r.load_cells->tr, &r.load_cells->bl, &r.load_cells->br})
            cut(*s, k);
    for (Series* s :
         {&r.cop_ap, &r.cop_ml, &r.truth_com_ap, &r.truth_com_ml, &r.truth_cop_ap, &r.truth_cop_ml})
        cut(*s, k);
    for (ExtraChannel& e : r.extra) cut(e.values, k);
    if (r.imu) {
        ImuData& m = *r.imu;
        const std::size_t j = keep(m.time, m.size(), m.fs);
        for (Series* s : {&m.time, &m.acc_ap, &m.acc_ml, &m.acc_v, &m.gyro_ap, &m.gyro_ml, &m.gyro_v,
                          &r.truth_theta_ap, &r.truth_theta_ml})
            cut(*s, j);
    }
}

void appendBlock(Recording& to, const Recording& d) {
    auto app = [](Series& a, const Series& b) { a.insert(a.end(), b.begin(), b.end()); };
    if (to.fs == 0 && to.samples() == 0 && !(to.imu && to.imu->size() > 0)) {
        to.fs = d.fs;
        to.geometry = d.geometry;
        to.subject = d.subject;
        to.condition = d.condition;
        to.metadata = d.metadata;
        to.plates.assign(d.plates.size(), SixAxis{});
        if (d.load_cells) {
            to.load_cells = LoadCells{};
            to.load_cells->width_ml = d.load_cells->width_ml;
            to.load_cells->length_ap = d.load_cells->length_ap;
        }
        if (d.imu) {
            to.imu = ImuData{};
            to.imu->fs = d.imu->fs;
        }
    }
    // Later blocks bring the link's counters so far (a serial device's link.*): the newest wins.
    for (const auto& [k, v] : d.metadata) to.metadata[k] = v;
    app(to.time, d.time);
    for (std::size_t p = 0; p < d.plates.size() && p < to.plates.size(); ++p) {
        app(to.plates[p].fx, d.plates[p].fx), app(to.plates[p].fy, d.plates[p].fy),
            app(to.plates[p].fz, d.plates[p].fz);
        app(to.plates[p].mx, d.plates[p].mx), app(to.plates[p].my, d.plates[p].my),
            app(to.plates[p].mz, d.plates[p].mz);
    }
    if (d.load_cells && to.load_cells) {
        app(to.load_cells->tl, d.load_cells->tl), app(to.load_cells->tr, d.load_cells->tr);
        app(to.load_cells->bl, d.load_cells->bl), app(to.load_cells->br, d.load_cells->br);
    }
    if (d.imu && to.imu) {
        auto& o = *to.imu;
        app(o.time, d.imu->time), app(o.acc_ap, d.imu->acc_ap), app(o.acc_ml, d.imu->acc_ml),
            app(o.acc_v, d.imu->acc_v);
        app(o.gyro_ap, d.imu->gyro_ap), app(o.gyro_ml, d.imu->gyro_ml), app(o.gyro_v, d.imu->gyro_v);
    }
    app(to.cop_ap, d.cop_ap), app(to.cop_ml, d.cop_ml);
    app(to.truth_com_ap, d.truth_com_ap), app(to.truth_com_ml, d.truth_com_ml);
    app(to.truth_cop_ap, d.truth_cop_ap), app(to.truth_cop_ml, d.truth_cop_ml);
    app(to.truth_theta_ap, d.truth_theta_ap), app(to.truth_theta_ml, d.truth_theta_ml);
}

}  // namespace swaylab
