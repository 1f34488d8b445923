#pragma once
// Stabilogram-diffusion analysis (Collins JJ, De Luca CJ 1993, Exp Brain Res 95:308–318).
#include "swaylab/core/measures.h"

namespace swaylab {

struct DiffusionOptions {
    double short_max_s = 0.5;  // short-term region: lags (0, short_max_s]
    double long_min_s = 2.0;   // long-term region: lags [long_min_s, long_max_s]
    double long_max_s = 10.0;
};

/// Mean square displacement <Δx²>(Δt) for lags 0..maxLag samples [m²], in O(N log N) via the FFT.
Series meanSquareDisplacement(const Series& x, std::size_t maxLag);

/// Per axis: D_s and D_l = slope/2 of linear fits of MSD against Δt in each region [m²/s];
/// H_s, H_l = slope/2 of log–log fits (scaling exponents) [1]; the critical point is the
/// intersection of the two linear fits: sda_critical_time [s], sda_critical_msd [m²].
void diffusionMeasures(const Series& ap, const Series& ml, double fs, const DiffusionOptions& opt,
                       const std::string& signal, MeasureSet& out);

}  // namespace swaylab
