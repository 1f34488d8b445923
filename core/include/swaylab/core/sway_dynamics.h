#pragma once
// Measures of the sway path's velocity and of its sway density, as the review of Quijoux et al.
// (2021, Physiol Rep 9:e15067) and its toolbox define them. Units SI; ids in the contract's style.
#include <optional>
#include <string>

#include "swaylab/core/measures.h"

namespace swaylab {

/// Per axis, from the velocity by Savitzky–Golay differentiation (window 5, cubic; dsp.h):
/// `<signal>.phase_plane_parameter.ap|.ml` = √(σ_x² + σ_v²), σ_x about `origin` (nullopt: the
/// mean), σ_v about the mean velocity, both with the convention's moments divisor (Riley et al.
/// 1995; the position in m and the velocity in m/s added as numbers) [m];
/// velocity_zero_crossings (how many times the velocity changes sign) [1]; peak_velocity_positive,
/// peak_velocity_negative (the mean of the largest |velocity| between two crossings, on each side)
/// and peak_velocity (of both) [m/s].
void velocityMeasures(const Series& ap, const Series& ml, double fs, const Conventions& c,
                      const std::string& signal, MeasureSet& out,
                      std::optional<Origin> origin = std::nullopt);

/// The sway density curve (Baratto et al. 2002), of the COP alone (analyze): for every sample but the last,
/// how long the path stays within the convention's radius of it (contiguous samples before and after) [s],
/// low-passed at 2.5 Hz (scipy's 4th-order Butterworth, filtfilt); `<signal>.sway_density_mean_peak` the mean
/// of its local maxima [s], sway_density_peak_distance the mean distance between the positions of consecutive
/// maxima [m].
void swayDensityMeasures(const Series& ap, const Series& ml, double fs, const Conventions& c,
                         const std::string& signal, MeasureSet& out);

}  // namespace swaylab
