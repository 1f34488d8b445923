#include "swaylab/core/quality.h"

#include "swaylab/core/dsp.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace swaylab {

const std::vector<const char*>& qualityMessageTexts() {
    using namespace quality_text;
    static const std::vector<const char*> all = {kNoSamples,
                                                 kNoSampleRate,
                                                 kChannelsDiffer,
                                                 kNonFinite,
                                                 kDropout,
                                                 kSaturation,
                                                 kLowFz,
                                                 kGapInterpolated,
                                                 kNoValidSample,
                                                 kSegment,
                                                 kNothingAfterTrim,
                                                 kShortAnalysed,
                                                 kLowpassAboveRate,
                                                 kImuTilt,
                                                 kImuInvalid,
                                                 kForceOffset,
                                                 kComEdges,
                                                 kComImplausible,
                                                 kComImplausibleNoOffset,
                                                 kTimeDuplicate,
                                                 kTimeNonuniform,
                                                 kNoPlateData,
                                                 kNoValidSampleLong,
                                                 kTooShortForTrim,
                                                 kTooShort,
                                                 kTooShortTimeDomain,
                                                 kTooShortSpectrum,
                                                 kTooShortDiffusion,
                                                 kTooShortImu,
                                                 kNoHeight,
                                                 kComNeedsImu,
                                                 kComNeedsForces,
                                                 kNotFinite,
                                                 kZeroMeanDistance,
                                                 kDegeneratePath,
                                                 kConstantNoSpectrum,
                                                 kNoPowerInBand,
                                                 kNoSpectrum,
                                                 kNonFiniteCom,
                                                 kDegenerateDiffusion,
                                                 kLosNoCue,
                                                 kLosTooShort,
                                                 kLosCueOutside,
                                                 kLosNoMovement,
                                                 kLosNotApproaching,
                                                 kImuTooFew,
                                                 kImuAccLengths,
                                                 kImuGyroLengths,
                                                 kImuSensorHeight,
                                                 kImuNotGravity,
                                                 kHeightOutOfRange,
                                                 kMassOutOfRange};
    return all;
}

std::string qualityMessage(std::string_view text, std::initializer_list<std::string> args) {
    std::string out;
    out.reserve(text.size() + 16);
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '%' && i + 1 < text.size() && text[i + 1] >= '1' && text[i + 1] <= '9') {
            const auto k = static_cast<std::size_t>(text[i + 1] - '1');
            if (k < args.size()) out += args.begin()[k];
            ++i;
        } else {
            out += c;
        }
    }
    return out;
}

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
               qualityMessage(quality_text::kTimeDuplicate, {std::to_string(dup)})})
            .spans = spansOf(dupAt, fs);
    if (bad)
        q.add({"time_nonuniform", Severity::Warning, bad, firstBad,
               qualityMessage(quality_text::kTimeNonuniform, {std::to_string(bad)})})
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

namespace {
// Whether every value is finite: v − v is +0 (no bit set) for a finite v and NaN for NaN and ±∞, so
// the OR of all of them is zero exactly when all are finite (two instructions per two values; the
// per-value test was ~3 % of an analysis).
bool allFinite(const Series& x) {
    const std::size_t n = x.size();
    const double* d = x.data();
    std::size_t i = 0;
#if defined(__SSE2__)
    __m128d a = _mm_setzero_pd(), b = _mm_setzero_pd();
    for (; i + 4 <= n; i += 4) {
        const __m128d u = _mm_loadu_pd(d + i), v = _mm_loadu_pd(d + i + 2);
        a = _mm_or_pd(a, _mm_sub_pd(u, u));
        b = _mm_or_pd(b, _mm_sub_pd(v, v));
    }
    if (_mm_movemask_epi8(_mm_cmpeq_epi8(_mm_castpd_si128(_mm_or_pd(a, b)), _mm_setzero_si128())) != 0xFFFF)
        return false;
#endif
    for (; i < n; ++i)
        if (!std::isfinite(d[i])) return false;
    return true;
}
}  // namespace

std::vector<std::uint8_t> findNonFinite(const std::vector<const Series*>& ch) {
    if (ch.empty()) return {};
    const std::size_t n = ch.front()->size();
    std::vector<std::uint8_t> m(n, 0);
    for (const Series* c : ch)
        if (!allFinite(*c))
            for (std::size_t i = 0; i < n; ++i)
                if (!std::isfinite((*c)[i])) m[i] = 1;
    return m;
}

std::size_t countSaturated(const Series& x, std::size_t minRun, std::vector<std::uint8_t>* mask) {
    if (x.size() < minRun) return 0;
    // The extremes of the finite values, then how many samples sit at each: runs need at least
    // minRun of them (the common answer is no). Equality is exact, so the SSE2 count gives the
    // scalar count.
    const auto [lo, hi] = dsp::extremes(x);
    if (!(hi > lo)) return 0;  // a constant channel is not saturation
    std::size_t atLo = 0, atHi = 0;
    std::size_t i = 0;
    const std::size_t n = x.size();
    const double* d = x.data();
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
    // Each run's start and end with memchr (the masks are 0/1 bytes: the COM edge mask of every
    // trial is scanned, ~6000 bytes at 100 Hz, a byte-by-byte loop was a few µs of it).
    const std::uint8_t* const d = mask.data();
    const std::size_t n = mask.size();
    std::size_t i = 0;
    while (i < n && out.size() < kMaxFlagSpans) {
        const void* one = std::memchr(d + i, 1, n - i);
        if (!one) break;
        const std::size_t b = static_cast<std::size_t>(static_cast<const std::uint8_t*>(one) - d);
        const void* zero = std::memchr(d + b, 0, n - b);
        const std::size_t e = zero ? static_cast<std::size_t>(static_cast<const std::uint8_t*>(zero) - d) : n;
        out.push_back({static_cast<double>(b) / fs, static_cast<double>(e) / fs});
        i = e;
    }
    return out;
}

}  // namespace swaylab
