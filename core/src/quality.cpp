#include "swaylab/core/quality.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace swaylab {

const char* toString(Severity s) {
    switch (s) {
        case Severity::Info:
            return "info";
        case Severity::Warning:
            return "warning";
        case Severity::Error:
            return "error";
    }
    return "?";
}

const QualityFlag* QualityReport::find(const std::string& id) const {
    for (const auto& f : flags)
        if (f.id == id) return &f;
    return nullptr;
}

void checkTimestamps(const Series& t, double fs, QualityReport& q) {
    if (t.size() < 2 || !(fs > 0)) return;
    const double dt = 1.0 / fs;
    std::size_t dup = 0, bad = 0;
    double firstDup = 0, firstBad = 0;
    for (std::size_t i = 1; i < t.size(); ++i) {
        const double d = t[i] - t[i - 1];
        if (!(d > 0)) {
            if (!dup++) firstDup = t[i];
        } else if (std::abs(d - dt) > 0.1 * dt) {
            if (!bad++) firstBad = t[i];
        }
    }
    if (dup)
        q.add({"time_duplicate", Severity::Warning, dup, firstDup,
               std::to_string(dup) +
                   " duplicate or backward time stamp(s); samples taken as uniform at the nominal rate"});
    if (bad)
        q.add({"time_nonuniform", Severity::Warning, bad, firstBad,
               std::to_string(bad) + " sampling interval(s) off the nominal 1/fs by more than 10 %"});
}

std::vector<std::uint8_t> findDropouts(const std::vector<const Series*>& ch) {
    if (ch.empty()) return {};
    const std::size_t n = ch.front()->size();
    std::vector<std::uint8_t> m(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        bool allZero = true;
        for (const Series* c : ch)
            if ((*c)[i] != 0.0) {
                allZero = false;
                break;
            }
        m[i] = allZero ? 1 : 0;
    }
    return m;
}

std::vector<std::uint8_t> findNonFinite(const std::vector<const Series*>& ch) {
    if (ch.empty()) return {};
    const std::size_t n = ch.front()->size();
    std::vector<std::uint8_t> m(n, 0);
    for (const Series* c : ch)
        for (std::size_t i = 0; i < n; ++i)
            if (!std::isfinite((*c)[i])) m[i] = 1;
    return m;
}

std::size_t countSaturated(const Series& x, std::size_t minRun) {
    if (x.size() < minRun) return 0;
    // Extremes of the finite values (|v| < ∞ is false for NaN and ±∞), without branches.
    double lo = INFINITY, hi = -INFINITY;
    for (double v : x) {
        const bool finite = std::abs(v) < INFINITY;
        lo = finite && v < lo ? v : lo;
        hi = finite && v > hi ? v : hi;
    }
    if (!(hi > lo)) return 0;  // a constant channel is not saturation
    // Runs need at least minRun samples at the extreme: count them first (the common answer is no).
    std::size_t atLo = 0, atHi = 0;
    for (double v : x) {
        atLo += v == lo;
        atHi += v == hi;
    }
    std::size_t total = 0;
    for (auto [extreme, count] : {std::pair{lo, atLo}, std::pair{hi, atHi}}) {
        if (count < minRun) continue;
        std::size_t run = 0;
        for (std::size_t i = 0; i <= x.size(); ++i) {
            if (i < x.size() && x[i] == extreme) {
                ++run;
            } else {
                if (run >= minRun) total += run;
                run = 0;
            }
        }
    }
    return total;
}

}  // namespace swaylab
