#include "swaylab/core/quality.h"

#include "swaylab/core/dsp.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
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
    if (atLo < minRun && atHi < minRun) return 0;
    // The channel's quantum: its smallest step between neighbours. The flat top of a smooth peak
    // seen through a coarse resolution (a sinusoid printed with two decimals) is flanked by runs one
    // quantum lower that are a fair part of its length (about 0.2 of it for a parabola: the time
    // within 2q of a peak is √2 × the time within q); a clipped signal reaches its rail in a step
    // larger than its resolution, or crosses the level below in a moment.
    double quantum = INFINITY;
    for (std::size_t i = 1; i < x.size(); ++i)
        if (const double d = std::abs(x[i] - x[i - 1]); d > 0 && d < quantum) quantum = d;
    auto smoothTop = [&](std::size_t b, std::size_t e, double extreme) {
        bool any = false;
        const double need = std::max(1.0, 0.1 * static_cast<double>(e - b));
        for (const int dir : {-1, 1}) {
            const std::size_t j = dir < 0 ? (b > 0 ? b - 1 : x.size()) : e;
            if (j >= x.size() || !std::isfinite(x[j])) continue;
            if (std::abs(x[j] - extreme) > 1.5 * quantum) return false;
            std::size_t run = 0;
            for (std::size_t k = j; k < x.size() && x[k] == x[j]; k += static_cast<std::size_t>(dir)) ++run;
            if (static_cast<double>(run) < need) return false;
            any = true;
        }
        return any;
    };
    std::size_t total = 0;
    for (auto [extreme, count] : {std::pair{lo, atLo}, std::pair{hi, atHi}}) {
        if (count < minRun) continue;
        std::size_t run = 0;
        for (std::size_t i = 0; i <= x.size(); ++i) {
            if (i < x.size() && x[i] == extreme) {
                ++run;
            } else {
                if (run >= minRun && !smoothTop(i - run, i, extreme)) {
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

void checkLink(const std::map<std::string, std::string>& md, QualityReport& q) {
    auto count = [&](const char* key) -> std::size_t {
        const auto it = md.find(key);
        if (it == md.end()) return 0;
        try {
            return static_cast<std::size_t>(std::stoull(it->second));
        } catch (const std::exception&) {
            return 0;  // a value of another program: not ours to flag
        }
    };
    if (const std::size_t lost = count(link_key::kLost)) {
        // "P:0.125-0.250;I:3.010-3.020": the spans on the recording's clock, both streams, in time order.
        std::vector<TimeSpan> spans;
        if (const auto it = md.find(link_key::kGapSpans); it != md.end()) {
            std::size_t b = 0;
            const std::string& s = it->second;
            while (b < s.size() && spans.size() < kMaxFlagSpans) {
                std::size_t e = s.find(';', b);
                if (e == std::string::npos) e = s.size();
                const std::string one = s.substr(b, e - b);
                const auto colon = one.find(':'), dash = one.find('-', one.find(':') + 1);
                if (colon != std::string::npos && dash != std::string::npos) {
                    try {
                        spans.push_back({std::stod(one.substr(colon + 1, dash - colon - 1)),
                                         std::stod(one.substr(dash + 1))});
                    } catch (const std::exception&) {
                    }
                }
                b = e + 1;
            }
            std::sort(spans.begin(), spans.end(),
                      [](const TimeSpan& a, const TimeSpan& c) { return a.start_s < c.start_s; });
        }
        q.add(
             {"link_lost", Severity::Warning, lost, spans.empty() ? 0.0 : spans.front().start_s,
              coded(quality_text::kLinkLost, {std::to_string(lost), std::to_string(count(link_key::kGaps))})})
            .spans = std::move(spans);
    }
    const std::size_t sum = count(link_key::kChecksum), junk = count(link_key::kGarbage);
    if (sum + junk)
        q.add({"link_corrupt", Severity::Warning, sum + junk, 0,
               coded(quality_text::kLinkCorrupt,
                     {std::to_string(sum + junk), std::to_string(sum), std::to_string(junk)})});
    if (const std::size_t late = count(link_key::kLate) + count(link_key::kDuplicate))
        q.add({"link_late", Severity::Warning, late, 0,
               coded(quality_text::kLinkLate, {std::to_string(late)})});
    if (const auto it = md.find(link_key::kEndedEarly); it != md.end() && !it->second.empty())
        q.add({"ended_early", Severity::Warning, 0, 0, coded(quality_text::kEndedEarly, {it->second})});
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
