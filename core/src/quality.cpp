#include "swaylab/core/quality.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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
    // Extremes of the finite values (|v| < ∞ is false for NaN and ±∞), then how many samples sit at
    // each: runs need at least minRun of them (the common answer is no). Min, max and equality are
    // exact, so the SSE2 loops (four chains of two lanes) give the scalar loops' answer.
    double lo = INFINITY, hi = -INFINITY;
    std::size_t atLo = 0, atHi = 0;
    std::size_t i = 0;
    const std::size_t n = x.size();
    const double* d = x.data();
#if defined(__SSE2__)
    if (n >= 8) {
        const __m128d inf = _mm_set1_pd(INFINITY), ninf = _mm_set1_pd(-INFINITY);
        const __m128d abs = _mm_castsi128_pd(_mm_set1_epi64x(0x7fffffffffffffffLL));
        __m128d l[4] = {inf, inf, inf, inf}, h[4] = {ninf, ninf, ninf, ninf};
        for (; i + 8 <= n; i += 8)
            for (int k = 0; k < 4; ++k) {
                const __m128d v = _mm_loadu_pd(d + i + 2 * k);
                const __m128d fin = _mm_cmplt_pd(_mm_and_pd(v, abs), inf);
                l[k] = _mm_min_pd(l[k], _mm_or_pd(_mm_and_pd(fin, v), _mm_andnot_pd(fin, inf)));
                h[k] = _mm_max_pd(h[k], _mm_or_pd(_mm_and_pd(fin, v), _mm_andnot_pd(fin, ninf)));
            }
        const __m128d l2 = _mm_min_pd(_mm_min_pd(l[0], l[1]), _mm_min_pd(l[2], l[3]));
        const __m128d h2 = _mm_max_pd(_mm_max_pd(h[0], h[1]), _mm_max_pd(h[2], h[3]));
        lo = std::min(_mm_cvtsd_f64(l2), _mm_cvtsd_f64(_mm_unpackhi_pd(l2, l2)));
        hi = std::max(_mm_cvtsd_f64(h2), _mm_cvtsd_f64(_mm_unpackhi_pd(h2, h2)));
    }
#endif
    for (std::size_t j = i; j < n; ++j) {
        const double v = d[j];
        const bool finite = std::abs(v) < INFINITY;
        lo = finite && v < lo ? v : lo;
        hi = finite && v > hi ? v : hi;
    }
    if (!(hi > lo)) return 0;  // a constant channel is not saturation
    i = 0;
#if defined(__SSE2__)
    {
        const __m128d vl = _mm_set1_pd(lo), vh = _mm_set1_pd(hi);
        __m128i cl = _mm_setzero_si128(), ch = _mm_setzero_si128();  // minus the counts, per lane
        for (; i + 2 <= n; i += 2) {
            const __m128d v = _mm_loadu_pd(d + i);
            cl = _mm_add_epi64(cl, _mm_castpd_si128(_mm_cmpeq_pd(v, vl)));
            ch = _mm_add_epi64(ch, _mm_castpd_si128(_mm_cmpeq_pd(v, vh)));
        }
        alignas(16) std::int64_t a[2], b[2];
        _mm_store_si128(reinterpret_cast<__m128i*>(a), cl);
        _mm_store_si128(reinterpret_cast<__m128i*>(b), ch);
        atLo = static_cast<std::size_t>(-(a[0] + a[1]));
        atHi = static_cast<std::size_t>(-(b[0] + b[1]));
    }
#endif
    for (; i < n; ++i) {
        atLo += d[i] == lo;
        atHi += d[i] == hi;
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
