#include "swaylab/core/com.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "swaylab/core/dsp.h"
#include "swaylab/core/errors.h"

namespace swaylab {

std::size_t ComEstimate::edgeCount() const {
    return static_cast<std::size_t>(std::count(edge.begin(), edge.end(), std::uint8_t{1}));
}

namespace {
std::vector<std::uint8_t> edgeMask(std::size_t n, double fs, double seconds) {
    std::vector<std::uint8_t> e(n, 0);
    const std::size_t m = std::min(n, static_cast<std::size_t>(std::ceil(seconds * fs)));
    for (std::size_t i = 0; i < m; ++i) {
        e[i] = 1;
        e[n - 1 - i] = 1;
    }
    return e;
}
void checkSame(const Series& a, const Series& b) {
    if (a.size() != b.size()) throw AnalysisError("COM: ap and ml series differ in length");
}
}  // namespace

ComEstimate comIpFilter(const Series& ap, const Series& ml, double fs, double kAp, double kMl, bool useFft) {
    checkSame(ap, ml);
    if (!(kAp > 0) || !(kMl > 0)) throw AnalysisError("COM ip_filter: k must be positive");
    ComEstimate c;
    c.method = "ip_filter";
    const double aAp = std::sqrt(kAp), aMl = std::sqrt(kMl);
    const double edgeS = 3.0 / std::min(aAp, aMl);
    if (useFft) {
        c.ap = dsp::twoSidedExponentialFft(ap, fs, aAp, 2.0 * edgeS);
        c.ml = dsp::twoSidedExponentialFft(ml, fs, aMl, 2.0 * edgeS);
    } else {
        c.ap = dsp::twoSidedExponential(ap, fs, aAp);
        c.ml = dsp::twoSidedExponential(ml, fs, aMl);
    }
    c.edge = edgeMask(ap.size(), fs, edgeS);
    return c;
}

namespace {
// One axis of the zero-point method. Returns the flags of extrapolated samples through `edge`.
Series zeroPointAxis(const Series& cop, const Series& grf, double mass, double fs,
                     std::vector<std::uint8_t>& edge) {
    const std::size_t n = cop.size();
    Series acc(n);
    for (std::size_t i = 0; i < n; ++i) acc[i] = grf[i] / mass;
    const Series vel = dsp::cumulativeTrapezoid(acc, fs);
    const Series pos = dsp::cumulativeTrapezoid(vel, fs);
    // Zero points: the sample nearer to each sign change of the force (or an exact zero).
    std::vector<std::size_t> zp;
    for (std::size_t i = 0; i + 1 < n; ++i) {
        if (grf[i] == 0.0) {
            if (zp.empty() || zp.back() != i) zp.push_back(i);
        } else if ((grf[i] < 0) != (grf[i + 1] < 0) && grf[i + 1] != 0.0) {
            const std::size_t j = std::abs(grf[i]) <= std::abs(grf[i + 1]) ? i : i + 1;
            if (zp.empty() || zp.back() != j) zp.push_back(j);
        }
    }
    Series out(n, 0.0);
    if (zp.size() < 2) {
        // No usable crossings: the method cannot anchor the integral. Fall back to the COP mean
        // plus the double integral's detrended shape, all flagged.
        Series p = pos;
        dsp::detrendInPlace(p, Detrend::Linear);
        const double m = dsp::mean(cop);
        for (std::size_t i = 0; i < n; ++i) out[i] = p[i] + m;
        std::fill(edge.begin(), edge.end(), std::uint8_t{1});
        return out;
    }
    auto fill = [&](std::size_t a, std::size_t b, std::size_t from, std::size_t to) {
        // Linear correction c0 + c1·(i − a) so that x(a) = cop(a), x(b) = cop(b).
        const double c0 = cop[a] - pos[a];
        const double c1 = (cop[b] - pos[b] - c0) / static_cast<double>(b - a);
        for (std::size_t i = from; i <= to; ++i)
            out[i] = pos[i] + c0 + c1 * (static_cast<double>(i) - static_cast<double>(a));
    };
    for (std::size_t s = 0; s + 1 < zp.size(); ++s) fill(zp[s], zp[s + 1], zp[s], zp[s + 1]);
    if (zp.front() > 0) {
        fill(zp[0], zp[1], 0, zp[0]);
        for (std::size_t i = 0; i < zp.front(); ++i) edge[i] = 1;
    }
    if (zp.back() < n - 1) {
        const std::size_t a = zp[zp.size() - 2], b = zp.back();
        fill(a, b, b, n - 1);
        for (std::size_t i = b + 1; i < n; ++i) edge[i] = 1;
    }
    return out;
}
}  // namespace

ComEstimate comZeroPoint(const Series& ap, const Series& ml, const Series& grfAp, const Series& grfMl,
                         double mass, double fs) {
    checkSame(ap, ml);
    if (grfAp.size() != ap.size() || grfMl.size() != ap.size())
        throw AnalysisError("COM zero_point: forces and COP differ in length");
    if (!(mass > 0)) throw AnalysisError("COM zero_point: body mass must be positive");
    ComEstimate c;
    c.method = "zero_point";
    c.edge.assign(ap.size(), 0);
    c.ap = zeroPointAxis(ap, grfAp, mass, fs, c.edge);
    c.ml = zeroPointAxis(ml, grfMl, mass, fs, c.edge);
    return c;
}

ComEstimate comInstantaneous(const Series& ap, const Series& ml, const Series& grfAp, const Series& grfMl,
                             double mass, double kAp, double kMl, double fs, double lowpassHz) {
    checkSame(ap, ml);
    if (grfAp.size() != ap.size() || grfMl.size() != ap.size())
        throw AnalysisError("COM instantaneous: forces and COP differ in length");
    ComEstimate c;
    c.method = "instantaneous";
    Series xa(ap.size()), xm(ap.size());
    for (std::size_t i = 0; i < ap.size(); ++i) {
        xa[i] = ap[i] + grfAp[i] / (mass * kAp);
        xm[i] = ml[i] + grfMl[i] / (mass * kMl);
    }
    c.ap = dsp::zeroPhaseLowpass(xa, fs, lowpassHz);
    c.ml = dsp::zeroPhaseLowpass(xm, fs, lowpassHz);
    c.edge = edgeMask(ap.size(), fs, 1.0 / lowpassHz);
    return c;
}

ComEstimate comLowpass(const Series& ap, const Series& ml, double fs, double fc) {
    checkSame(ap, ml);
    ComEstimate c;
    c.method = "lowpass";
    c.ap = dsp::zeroPhaseLowpass(ap, fs, fc);
    c.ml = dsp::zeroPhaseLowpass(ml, fs, fc);
    c.edge = edgeMask(ap.size(), fs, 1.0 / fc);
    return c;
}

ComEstimate comFromImu(const Series& thetaAp, const Series& thetaMl, double imuFs, double d, double fs,
                       std::size_t n, double copMeanAp, double copMeanMl, double lead_s) {
    ComEstimate c;
    c.method = "imu";
    Series a = dsp::resample(thetaAp, imuFs, fs);
    Series m = dsp::resample(thetaMl, imuFs, fs);
    // Onto the n samples: from `lead` on (a negative lead drops the IMU's first samples).
    const double leadSamples = std::isfinite(lead_s) ? std::round(lead_s * fs) : 0.0;
    const auto k0 = static_cast<std::ptrdiff_t>(std::clamp(leadSamples, -1e15, 1e15));
    const std::ptrdiff_t covered = std::min(std::ssize(a), std::ssize(m));
    c.ap.assign(n, copMeanAp);
    c.ml.assign(n, copMeanMl);
    c.edge = edgeMask(n, fs, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
        const std::ptrdiff_t j = static_cast<std::ptrdiff_t>(i) - k0;
        // Held samples, where the IMU recorded nothing, are no estimate: marked.
        if (j < 0 || j >= covered) c.edge[i] = 1;
        if (covered == 0) continue;
        const auto k = static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(j, 0, covered - 1));
        // The IMU gives sway about the mean posture: place it on the mean COP (the COM's mean
        // position equals the COP's mean in quiet stance, since ẍ averages to zero).
        c.ap[i] += d * a[k];
        c.ml[i] += d * m[k];
    }
    return c;
}

}  // namespace swaylab
