#include "swaylab/core/quality.h"

#include "swaylab/core/dsp.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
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
    if (!dup && !bad) return;
    // Where (the rare case): the samples whose stamp follows the previous one badly.
    std::vector<std::uint8_t> dupAt(t.size(), 0), badAt(t.size(), 0);
    for (std::size_t i = 1; i < t.size(); ++i) {
        const double d = t[i] - t[i - 1];
        if (!(d > 0))
            dupAt[i] = 1;
        else if (std::abs(d - dt) > 0.1 * dt)
            badAt[i] = 1;
    }
    if (dup)
        q.add({"time_duplicate", Severity::Warning, dup, firstDup,
               coded(quality_text::kTimeDuplicate, {std::to_string(dup)})})
            .spans = spansOf(dupAt, fs);
    if (bad)
        q.add({"time_nonuniform", Severity::Warning, bad, firstBad,
               coded(quality_text::kTimeNonuniform, {std::to_string(bad)})})
            .spans = spansOf(badAt, fs);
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

std::size_t countSaturated(const Series& x, std::size_t minRun, std::vector<std::uint8_t>* mask) {
    if (x.size() < minRun) return 0;
    // The extremes of the finite values, then how many samples sit at each: runs need at least
    // minRun of them (the common answer is no).
    const auto [lo, hi] = dsp::extremes(x);
    if (!(hi > lo)) return 0;  // a constant channel is not saturation
    const auto atLo = static_cast<std::size_t>(std::count(x.begin(), x.end(), lo));
    const auto atHi = static_cast<std::size_t>(std::count(x.begin(), x.end(), hi));
    std::size_t total = 0;
    for (auto [extreme, count] : {std::pair{lo, atLo}, std::pair{hi, atHi}}) {
        if (count < minRun) continue;
        std::size_t run = 0;
        for (std::size_t i = 0; i <= x.size(); ++i) {
            if (i < x.size() && x[i] == extreme) {
                ++run;
            } else {
                if (run >= minRun) {
                    total += run;
                    if (mask)
                        std::fill(mask->begin() + static_cast<std::ptrdiff_t>(i - run),
                                  mask->begin() + static_cast<std::ptrdiff_t>(i), std::uint8_t{1});
                }
                run = 0;
            }
        }
    }
    return total;
}

std::vector<TimeSpan> spansOf(const std::vector<std::uint8_t>& mask, double fs) {
    std::vector<TimeSpan> out;
    if (!(fs > 0) || mask.empty()) return out;
    const std::size_t n = mask.size();
    for (std::size_t b = 0; b < n && out.size() < kMaxFlagSpans;) {
        if (!mask[b]) {
            ++b;
            continue;
        }
        std::size_t e = b;
        while (e < n && mask[e]) ++e;
        out.push_back({static_cast<double>(b) / fs, static_cast<double>(e) / fs});
        b = e;
    }
    return out;
}

}  // namespace swaylab
