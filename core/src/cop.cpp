#include "swaylab/core/cop.h"

#include <cmath>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "swaylab/core/errors.h"

namespace swaylab {

std::size_t CopSeries::invalidCount() const {
    std::size_t n = 0;
    for (auto v : valid) n += v ? 0 : 1;
    return n;
}

namespace {
void holdInvalid(CopSeries& c) {
    // Masked samples carry the previous valid COP (or the next one at the start) so that plots
    // and filters see no spikes; `valid` tells the analysis which samples are real.
    const std::size_t n = c.valid.size();
    std::size_t first = 0;
    while (first < n && !c.valid[first]) ++first;
    if (first == n) return;
    for (std::size_t i = 0; i < first; ++i) {
        c.ap[i] = c.ap[first];
        c.ml[i] = c.ml[first];
        if (!c.tz.empty()) c.tz[i] = 0.0;
    }
    for (std::size_t i = first + 1; i < n; ++i) {
        if (!c.valid[i]) {
            c.ap[i] = c.ap[i - 1];
            c.ml[i] = c.ml[i - 1];
            if (!c.tz.empty()) c.tz[i] = 0.0;
        }
    }
}
}  // namespace

CopSeries copFromSixAxis(const SixAxis& s, const PlateGeometry& g, double fzThreshold) {
    const std::size_t n = s.size();
    if (s.fx.size() != n || s.fy.size() != n || s.mx.size() != n || s.my.size() != n || s.mz.size() != n)
        throw AnalysisError("six-axis channels have different lengths");
    CopSeries c;
    c.ap.assign(n, 0.0);
    c.ml.assign(n, 0.0);
    c.tz.assign(n, 0.0);
    c.fz = s.fz;
    c.valid.assign(n, 0);
    const double rx = g.surface_from_origin_ap, ry = g.surface_from_origin_ml,
                 rz = g.surface_from_origin_down;
    // One sample: M' = M + F × r (the moment about the surface centre), COP = (−M'y, M'x)/Fz, free
    // moment Tz = M'z − (ap·Fy − ml·Fx). Masked (left 0, then held) where a value is not finite or
    // |Fz| is below the threshold.
    auto one = [&](std::size_t i) {
        const double fx = s.fx[i], fy = s.fy[i], fz = s.fz[i];
        const double mx = s.mx[i] + (fy * rz - fz * ry);
        const double my = s.my[i] + (fz * rx - fx * rz);
        const double mz = s.mz[i] + (fx * ry - fy * rx);
        const bool finite = std::isfinite(fx) && std::isfinite(fy) && std::isfinite(fz) &&
                            std::isfinite(mx) && std::isfinite(my) && std::isfinite(mz);
        if (!finite || std::abs(fz) < fzThreshold || fz == 0.0) return;
        const double ap = -my / fz;
        const double ml = mx / fz;
        c.ap[i] = ap + g.centre_ap;
        c.ml[i] = ml + g.centre_ml;
        c.tz[i] = mz - (ap * fy - ml * fx);
        c.valid[i] = 1;
    };
    std::size_t i = 0;
#if defined(__SSE2__)
    // Two samples per instruction, the same operations in the same order (bit-identical; the two
    // divisions per sample bound the scalar loop): all lanes computed, the masked ones zeroed.
    {
        const __m128d Rx = _mm_set1_pd(rx), Ry = _mm_set1_pd(ry), Rz = _mm_set1_pd(rz);
        const __m128d Cap = _mm_set1_pd(g.centre_ap), Cml = _mm_set1_pd(g.centre_ml);
        const __m128d thr = _mm_set1_pd(fzThreshold), zero = _mm_setzero_pd();
        const __m128d sign = _mm_set1_pd(-0.0),
                      absMask = _mm_castsi128_pd(_mm_set1_epi64x(0x7fffffffffffffffLL));
        for (; i + 2 <= n; i += 2) {
            const __m128d fx = _mm_loadu_pd(s.fx.data() + i), fy = _mm_loadu_pd(s.fy.data() + i),
                          fz = _mm_loadu_pd(s.fz.data() + i);
            const __m128d mx =
                _mm_add_pd(_mm_loadu_pd(s.mx.data() + i), _mm_sub_pd(_mm_mul_pd(fy, Rz), _mm_mul_pd(fz, Ry)));
            const __m128d my =
                _mm_add_pd(_mm_loadu_pd(s.my.data() + i), _mm_sub_pd(_mm_mul_pd(fz, Rx), _mm_mul_pd(fx, Rz)));
            const __m128d mz =
                _mm_add_pd(_mm_loadu_pd(s.mz.data() + i), _mm_sub_pd(_mm_mul_pd(fx, Ry), _mm_mul_pd(fy, Rx)));
            // v − v is +0 for a finite v and NaN otherwise: the sum of the six is 0 exactly when all
            // are finite.
            const __m128d nf = _mm_add_pd(
                _mm_add_pd(_mm_add_pd(_mm_sub_pd(fx, fx), _mm_sub_pd(fy, fy)), _mm_sub_pd(fz, fz)),
                _mm_add_pd(_mm_add_pd(_mm_sub_pd(mx, mx), _mm_sub_pd(my, my)), _mm_sub_pd(mz, mz)));
            const __m128d ok =
                _mm_and_pd(_mm_and_pd(_mm_cmpeq_pd(nf, zero), _mm_cmpnlt_pd(_mm_and_pd(fz, absMask), thr)),
                           _mm_cmpneq_pd(fz, zero));
            const int bits = _mm_movemask_pd(ok);
            if (!bits) continue;  // both masked: the zeros stay
            const __m128d ap = _mm_div_pd(_mm_xor_pd(my, sign), fz), ml = _mm_div_pd(mx, fz);
            const __m128d tz = _mm_sub_pd(mz, _mm_sub_pd(_mm_mul_pd(ap, fy), _mm_mul_pd(ml, fx)));
            _mm_storeu_pd(c.ap.data() + i, _mm_and_pd(ok, _mm_add_pd(ap, Cap)));
            _mm_storeu_pd(c.ml.data() + i, _mm_and_pd(ok, _mm_add_pd(ml, Cml)));
            _mm_storeu_pd(c.tz.data() + i, _mm_and_pd(ok, tz));
            c.valid[i] = bits & 1;
            c.valid[i + 1] = (bits >> 1) & 1;
        }
    }
#endif
    for (; i < n; ++i) one(i);
    holdInvalid(c);
    return c;
}

CopSeries copFromLoadCells(const LoadCells& lc, double fzThreshold) {
    const std::size_t n = lc.size();
    if (lc.tr.size() != n || lc.bl.size() != n || lc.br.size() != n)
        throw AnalysisError("load-cell channels have different lengths");
    CopSeries c;
    c.ap.assign(n, 0.0);
    c.ml.assign(n, 0.0);
    c.fz.assign(n, 0.0);
    c.valid.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        const double tl = lc.tl[i], tr = lc.tr[i], bl = lc.bl[i], br = lc.br[i];
        const double sum = tl + tr + bl + br;
        c.fz[i] = sum;
        if (!std::isfinite(sum) || std::abs(sum) < fzThreshold || sum == 0.0) continue;
        c.ml[i] = 0.5 * lc.width_ml * ((tr + br) - (tl + bl)) / sum;
        c.ap[i] = 0.5 * lc.length_ap * ((tl + tr) - (bl + br)) / sum;
        c.valid[i] = 1;
    }
    holdInvalid(c);
    return c;
}

LoadDistribution loadDistribution(const LoadCells& lc) {
    LoadDistribution d;
    const std::size_t n = lc.size();
    d.left.resize(n);
    d.right.resize(n);
    double acc = 0.0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < n; ++i) {
        d.left[i] = lc.tl[i] + lc.bl[i];
        d.right[i] = lc.tr[i] + lc.br[i];
        const double s = d.left[i] + d.right[i];
        if (std::isfinite(s) && s > 0) {
            acc += d.left[i] / s;
            ++count;
        }
    }
    d.mean_left_fraction = count ? acc / static_cast<double>(count) : std::nan("");
    return d;
}

CopSeries netCop(const std::vector<CopSeries>& plates, double fzThreshold) {
    if (plates.empty()) return {};
    const std::size_t n = plates.front().ap.size();
    for (const auto& p : plates)
        if (p.ap.size() != n) throw AnalysisError("plates have different numbers of samples");
    CopSeries c;
    c.ap.assign(n, 0.0);
    c.ml.assign(n, 0.0);
    c.tz.assign(n, 0.0);
    c.fz.assign(n, 0.0);
    c.valid.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        double sfz = 0.0, sap = 0.0, sml = 0.0, stz = 0.0;
        bool ok = true;
        for (const auto& p : plates) {
            const double fz = p.fz[i];
            if (!std::isfinite(fz)) ok = false;
            // A plate with too little load contributes nothing (its COP is undefined).
            if (!p.valid[i]) continue;
            sfz += fz;
            sap += p.ap[i] * fz;
            sml += p.ml[i] * fz;
            if (!p.tz.empty()) stz += p.tz[i];
        }
        c.fz[i] = sfz;
        if (!ok || std::abs(sfz) < fzThreshold || sfz == 0.0) continue;
        c.ap[i] = sap / sfz;
        c.ml[i] = sml / sfz;
        c.tz[i] = stz;
        c.valid[i] = 1;
    }
    holdInvalid(c);
    return c;
}

}  // namespace swaylab
