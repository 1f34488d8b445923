#pragma once
// Stabilogram-diffusion analysis (Collins JJ, De Luca CJ 1993, Exp Brain Res 95:308–318).
#include <optional>

#include "swaylab/core/measures.h"

namespace swaylab {

struct DiffusionOptions {
    double short_max_s = 0.5;  // short-term region: lags (0, short_max_s]
    double long_min_s = 2.0;   // long-term region: lags [long_min_s, long_max_s]
    double long_max_s = 10.0;
};

/// Mean square displacement <Δx²>(Δt) for lags 0..maxLag samples [m²], in O(N log N) via the FFT.
Series meanSquareDisplacement(const Series& x, std::size_t maxLag);

/// A least-squares line y = intercept + slope·x.
struct LineFit {
    double slope = 0, intercept = 0;
    bool ok = false;  // false with fewer than two points or all x equal
};

/// One axis' stabilogram diffusion: the MSD and the four fits the measures come from.
struct DiffusionFit {
    Series msd;                         // <Δx²> at lags 0..the largest lag [m²] (empty when too short)
    LineFit short_linear, long_linear;  // MSD [m²] against Δt [s] in each region (slope: m²/s)
    LineFit short_log, long_log;        // log MSD against log Δt (slope 2H) [1]
    double short_from_s = 0, short_to_s = 0, long_from_s = 0, long_to_s = 0;  // the regions' lags [s]
    bool ok = false;                                                          // all four fits defined
    /// The critical point under the convention (Conventions::sda_critical): where the two linear
    /// fits intersect, when within (0, the largest lag), or where the two log–log lines do (its time
    /// capped at the largest lag): Δt [s] and MSD [m²].
    std::optional<double> critical_time_s, critical_msd;
};

/// The MSD and fits of one axis under the conventions' regions (Conventions::sda_regions: fixed
/// by `opt`, or chosen by the least RMS residual of the log–log fits among lags up to N/3); empty
/// (ok false, no msd) when x lasts less than max(kMinDiffusionSeconds, 2·long_max_s) (fixed) or
/// kMinDiffusionSeconds (least-rmse); without duration limits (Conventions::duration_limits) when
/// it lasts less than the regions need (lags to long_max_s; a third of it beyond 2.5 s).
DiffusionFit diffusionFit(const Series& x, double fs, const DiffusionOptions& opt, const Conventions& c = {});

/// Per axis: the diffusion coefficients D_s, D_l (Conventions::sda_diffusion: slope/2 of linear fits
/// of MSD against Δt in each region [m²/s], or the MSD at 1 s on each log–log line [m²]);
/// H_s, H_l = slope/2 of log–log fits (scaling exponents) [1]; the critical point:
/// sda_critical_time [s], sda_critical_msd [m²].
void diffusionMeasures(const Series& ap, const Series& ml, double fs, const DiffusionOptions& opt,
                       const Conventions& c, const std::string& signal, MeasureSet& out);

}  // namespace swaylab
