#pragma once
// The IMU COM of an analysis against the simulator's true COM, with plain loops (no core code).
#include <cmath>

#include "swaylab/core/analysis.h"

namespace com_truth {

// RMS difference [m] of the analysed IMU COM (ap) and `truth`'s true COM on the trial's time axis,
// both about their means over the samples compared; edges and samples the IMU did not cover (marked
// as edges) left out. INFINITY when there is no IMU COM.
inline double imuComRms(const swaylab::TrialResult& r, const swaylab::Recording& truth) {
    const swaylab::ComEstimate* c = r.comMethod("imu");
    if (!c) return INFINITY;
    const auto b = static_cast<std::size_t>(std::llround(r.start_time * truth.fs));
    if (b + c->ap.size() > truth.truth_com_ap.size()) return INFINITY;
    double sa = 0, st = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < c->ap.size(); ++i)
        if (!c->edge[i]) sa += c->ap[i], st += truth.truth_com_ap[b + i], ++n;
    if (n == 0) return INFINITY;
    sa /= static_cast<double>(n), st /= static_cast<double>(n);
    double s = 0;
    for (std::size_t i = 0; i < c->ap.size(); ++i)
        if (!c->edge[i]) s += std::pow(c->ap[i] - sa - (truth.truth_com_ap[b + i] - st), 2);
    return std::sqrt(s / static_cast<double>(n));
}

}  // namespace com_truth
