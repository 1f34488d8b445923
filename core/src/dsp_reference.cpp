// Signal processing as two public references define it: SWARII (Audiffren & Contal 2016) and the
// scipy.signal filters the Quijoux et al. (2021) toolbox uses (butter + filtfilt, savgol_filter).
// Each follows its reference's definition step by step (dsp.h), so that a result under the
// quijoux2021 conventions equals the toolbox's to rounding.
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "swaylab/core/dsp.h"
#include "swaylab/core/errors.h"

namespace swaylab::dsp {

using std::numbers::pi;

SwariiResult swarii(const Series& t, const std::vector<const Series*>& channels, double fsOut) {
    const std::size_t n = t.size();
    const std::size_t nc = channels.size();
    if (n < 3 || nc < 2 || !(fsOut > 0))
        throw AnalysisError("SWARII needs a planar path of 3 samples or more");
    for (const Series* c : channels)
        if (c->size() != n) throw AnalysisError("SWARII: channels of unequal length");
    SwariiResult r;
    // The artefact purge (Local_SWARII.purge_artefact: thresholds up 2, down 0.5 in the code's cm).
    constexpr double up = 0.02, down = 0.005;  // [m]
    const Series& x = *channels[0];
    const Series& y = *channels[1];
    std::vector<std::size_t> kept;
    kept.reserve(n);
    auto jump = [&](std::size_t i, std::size_t last) {
        return std::abs(x[i] - x[last]) + std::abs(y[i] - y[last]);
    };
    for (std::size_t i = 1; i + 1 < n; ++i) {
        if (t[i] < 0.1) continue;
        if (!kept.empty() && jump(i + 1, kept.back()) < down && jump(i, kept.back()) > up) {
            ++r.artefacts;
            continue;
        }
        if (!kept.empty() && i > 1 && i + 2 < n && jump(i + 2, kept.back()) < down &&
            jump(i, kept.back()) > up) {
            ++r.artefacts;
            continue;
        }
        kept.push_back(i);
    }
    if (kept.size() < 2) throw AnalysisError("SWARII: fewer than two samples after 0.1 s");
    const std::size_t m = kept.size();
    auto tk = [&](std::size_t j) { return t[kept[j]]; };
    const double half = (0.08 - 1e-6) * 0.5;  // the code's window_size − 1e-6, halved
    const double step = 1.0 / fsOut;
    std::vector<double> outTime;
    std::vector<std::vector<double>> out(nc);
    double current = std::max(0.0, tk(0));
    std::size_t lo = 0;  // the first kept sample that may lie in the window
    std::vector<double> value(nc);
    while (current < tk(m - 1)) {
        while (lo < m && !(std::abs(tk(lo) - current) < half) && tk(lo) < current) ++lo;
        std::size_t hi = lo;
        while (hi < m && std::abs(tk(hi) - current) < half) ++hi;
        if (hi == lo) {
            ++r.empty_windows;
        } else if (hi - lo == 1) {
            outTime.push_back(current);
            for (std::size_t c = 0; c < nc; ++c) out[c].push_back((*channels[c])[kept[lo]]);
        } else {
            std::fill(value.begin(), value.end(), 0.0);
            double weight = 0;
            for (std::size_t j = lo; j < hi; ++j) {
                const double left =
                    j == lo || j == 0 ? std::max(tk(0), current - half) : 0.5 * (tk(j) + tk(j - 1));
                const double right =
                    j == hi - 1 ? std::min(tk(m - 1), current + half) : 0.5 * (tk(j + 1) + tk(j));
                const double w = right - left;
                for (std::size_t c = 0; c < nc; ++c) value[c] += (*channels[c])[kept[j]] * w;
                weight += w;
            }
            outTime.push_back(current);
            for (std::size_t c = 0; c < nc; ++c) out[c].push_back(value[c] / weight);
        }
        current += step;
    }
    if (outTime.empty()) throw AnalysisError("SWARII: no window holds a sample");
    r.first_s = outTime.front();
    if (r.empty_windows > 0 && outTime.size() >= 2) {
        // numpy.arange(first, last, step): first + i·((first + step) − first), then scipy's linear
        // interp1d between the windows that had samples.
        const double first = outTime.front(), last = outTime.back();
        const double delta = (first + step) - first;
        const auto count = static_cast<std::size_t>(std::ceil((last - first) / step));
        for (std::size_t c = 0; c < nc; ++c) {
            Series v(count);
            for (std::size_t i = 0; i < count; ++i) {
                const double ti = first + static_cast<double>(i) * delta;
                std::size_t k = static_cast<std::size_t>(
                    std::lower_bound(outTime.begin(), outTime.end(), ti) - outTime.begin());
                k = std::clamp<std::size_t>(k, 1, outTime.size() - 1);
                const double slope = (out[c][k] - out[c][k - 1]) / (outTime[k] - outTime[k - 1]);
                v[i] = slope * (ti - outTime[k - 1]) + out[c][k - 1];
            }
            r.channels.push_back(std::move(v));
        }
    } else {
        for (auto& v : out) r.channels.push_back(Series(v.begin(), v.end()));
    }
    return r;
}

std::pair<std::vector<double>, std::vector<double>> butterworthTransferFunction(int order, double fc,
                                                                                double fs) {
    const double wn = fc / (0.5 * fs);
    if (order < 1 || !(wn > 0 && wn < 1))
        throw AnalysisError("Butterworth cut-off must lie in (0, fs/2); got " + std::to_string(fc) +
                            " Hz at " + std::to_string(fs) + " Hz");
    using C = std::complex<double>;
    // scipy: buttap's poles −exp(iπm/(2N)), m = −N+1, −N+3, …, N−1; lp2lp to the pre-warped
    // 4·tan(π·Wn/2); bilinear_zpk with fs = 2; zpk2tf (numpy.poly).
    const double warped = 4.0 * std::tan(pi * wn / 2.0);
    std::vector<C> p;
    for (int m = -order + 1; m < order; m += 2) p.push_back(-std::exp(C(0, pi * m / (2.0 * order))) * warped);
    double k = std::pow(warped, order);
    C den = 1.0;
    for (const C& q : p) den *= 4.0 - q;
    k = k * (C(1.0) / den).real();
    auto poly = [](const std::vector<C>& roots) {
        std::vector<C> a{1.0};
        for (const C& r : roots) {
            std::vector<C> next(a.size() + 1, 0.0);
            for (std::size_t i = 0; i < a.size(); ++i) {
                next[i] += a[i];
                next[i + 1] -= a[i] * r;
            }
            a = std::move(next);
        }
        return a;
    };
    std::vector<C> pz, zz(static_cast<std::size_t>(order), C(-1.0));
    for (const C& q : p) pz.push_back((4.0 + q) / (4.0 - q));
    const auto bc = poly(zz), ac = poly(pz);
    std::vector<double> b, a;
    for (const C& v : bc) b.push_back(k * v.real());
    for (const C& v : ac) a.push_back(v.real());
    return {b, a};
}

namespace {
// scipy.signal.lfilter (direct form II transposed, a[0] = 1) in place, from state z.
void lfilter(const std::vector<double>& b, const std::vector<double>& a, Series& x, std::vector<double> z) {
    const std::size_t order = b.size() - 1;
    for (double& v : x) {
        const double in = v;
        const double out = z[0] + b[0] * in;
        for (std::size_t k = 0; k + 1 < order; ++k) z[k] = z[k + 1] + in * b[k + 1] - out * a[k + 1];
        z[order - 1] = in * b[order] - out * a[order];
        v = out;
    }
}
}  // namespace

Series filtfiltTransferFunction(const std::vector<double>& b, const std::vector<double>& a, const Series& x) {
    const std::size_t order = b.size() - 1;
    const std::size_t pad = 3 * std::max(a.size(), b.size());
    const std::size_t n = x.size();
    if (a.size() != b.size() || order < 1) throw AnalysisError("filtfilt: b and a of one order expected");
    if (n <= pad)
        throw AnalysisError("filtfilt: " + std::to_string(n) + " samples, more than " + std::to_string(pad) +
                            " needed");
    // lfilter_zi: the state of a unit step's steady state, output g = Σb/Σa.
    double sb = 0, sa = 0;
    for (std::size_t i = 0; i <= order; ++i) sb += b[i], sa += a[i];
    const double g = sb / sa;
    std::vector<double> zi(order, 0.0);
    for (std::size_t k = order; k-- > 0;) zi[k] = (k + 1 < order ? zi[k + 1] : 0.0) + b[k + 1] - a[k + 1] * g;
    Series y;
    y.reserve(n + 2 * pad);
    for (std::size_t i = pad; i >= 1; --i) y.push_back(2.0 * x[0] - x[i]);
    y.insert(y.end(), x.begin(), x.end());
    for (std::size_t i = 1; i <= pad; ++i) y.push_back(2.0 * x[n - 1] - x[n - 1 - i]);
    auto scaled = [&](double v) {
        std::vector<double> z = zi;
        for (double& e : z) e *= v;
        return z;
    };
    lfilter(b, a, y, scaled(y.front()));
    std::reverse(y.begin(), y.end());
    lfilter(b, a, y, scaled(y.front()));
    std::reverse(y.begin(), y.end());
    return Series(y.begin() + static_cast<std::ptrdiff_t>(pad),
                  y.begin() + static_cast<std::ptrdiff_t>(pad + n));
}

Series scipyLowpass(const Series& x, double fs, double fc, int order) {
    const auto [b, a] = butterworthTransferFunction(order, fc, fs);
    return filtfiltTransferFunction(b, a, x);
}

Series savgolDerivative(const Series& x, double fs, int window, int order) {
    const auto w = static_cast<std::size_t>(window);
    if (window < 3 || window % 2 == 0 || order >= window || order < 1 || x.size() < w)
        throw AnalysisError("Savitzky–Golay: an odd window longer than the order, and that many samples");
    const std::size_t half = w / 2, n = x.size();
    // The polynomial's coefficients from the window's samples: P = (AᵀA)⁻¹Aᵀ, A(k, m) = (k − half)^m;
    // the derivative at position s of the window: Σ_m m·(s − half)^(m−1)·P(m, k).
    Eigen::MatrixXd A(window, order + 1);
    for (int k = 0; k < window; ++k)
        for (int m = 0; m <= order; ++m)
            A(k, m) = std::pow(static_cast<double>(k) - static_cast<double>(half), m);
    const Eigen::MatrixXd P = A.colPivHouseholderQr().solve(Eigen::MatrixXd::Identity(window, window));
    auto weights = [&](std::size_t s) {
        std::vector<double> h(w, 0.0);
        const double u = static_cast<double>(s) - static_cast<double>(half);
        for (int m = 1; m <= order; ++m)
            for (std::size_t k = 0; k < w; ++k)
                h[k] += m * std::pow(u, m - 1) * P(m, static_cast<Eigen::Index>(k));
        return h;
    };
    auto apply = [&](const std::vector<double>& h, std::size_t first) {
        double v = 0;
        for (std::size_t k = 0; k < w; ++k) v += h[k] * x[first + k];
        return v * fs;
    };
    Series d(n);
    const auto centre = weights(half);
    for (std::size_t i = half; i + half < n; ++i) d[i] = apply(centre, i - half);
    for (std::size_t s = 0; s < half; ++s) {
        d[s] = apply(weights(s), 0);                            // the first window's polynomial
        d[n - half + s] = apply(weights(half + 1 + s), n - w);  // the last window's
    }
    return d;
}

}  // namespace swaylab::dsp
