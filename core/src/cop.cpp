#include "swaylab/core/cop.h"

#include <cmath>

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
    // Per sample: M' = M + F × r (the moment about the surface centre), COP = (−M'y, M'x)/Fz, free
    // moment Tz = M'z − (ap·Fy − ml·Fx). Masked (left 0, then held) where a value is not finite or
    // |Fz| is below the threshold.
    for (std::size_t i = 0; i < n; ++i) {
        const double fx = s.fx[i], fy = s.fy[i], fz = s.fz[i];
        const double mx = s.mx[i] + (fy * rz - fz * ry);
        const double my = s.my[i] + (fz * rx - fx * rz);
        const double mz = s.mz[i] + (fx * ry - fy * rx);
        const bool finite = std::isfinite(fx) && std::isfinite(fy) && std::isfinite(fz) &&
                            std::isfinite(mx) && std::isfinite(my) && std::isfinite(mz);
        if (!finite || std::abs(fz) < fzThreshold || fz == 0.0) continue;
        const double ap = -my / fz;
        const double ml = mx / fz;
        c.ap[i] = ap + g.centre_ap;
        c.ml[i] = ml + g.centre_ml;
        c.tz[i] = mz - (ap * fy - ml * fx);
        c.valid[i] = 1;
    }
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
