#pragma once
// Limits of stability (LOS): the target geometry and the per-direction measures of a directed-lean
// test in the style of the NeuroCom LOS test.
//
// Theoretical limits (COM sway angle about the ankle, upright adult, feet at the standard position):
// 8.0° anterior, 4.5° posterior and 8.0° to each side, i.e. 12.5° sagittal and 16° frontal in total.
// Source: Nashner LM (1993), "Computerized dynamic posturography", in Jacobson GP, Newman CW,
// Kartush JM (eds), Handbook of Balance Function Testing, Mosby, pp. 280–307; the values used by the
// NeuroCom Balance Master / EquiTest LOS protocol. Diagonal limits are interpolated on the ellipse
// through the two neighbouring limits.
//
// Measures per direction (definitions of the NeuroCom LOS protocol, computed from the COM angle):
//   reaction_time [s]       cue → movement onset (the first of ≥ 100 ms of samples whose COM speed
//                           exceeds onset_speed_deg_s while approaching the target);
//   movement_velocity [°/s] mean speed between 5 % and 95 % of the distance from the onset position to
//                           the primary endpoint;
//   endpoint_excursion [%]  projection of the primary endpoint (the end of the first movement: the
//                           speed falls below 10 % of its peak) on the target direction, in % of that
//                           direction's theoretical limit;
//   maximum_excursion [%]   largest projection on the target direction in the window, same unit;
//   directional_control [%] (on-axis − off-axis path) / on-axis path × 100 between onset and the
//                           primary endpoint, on-axis and off-axis being the path components parallel
//                           and perpendicular to the target direction.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "swaylab/core/measures.h"
#include "swaylab/core/text.h"
#include "swaylab/core/types.h"

namespace swaylab {

struct LosLimits {
    double anterior_deg = 8.0, posterior_deg = 4.5, left_deg = 8.0, right_deg = 8.0;
};

struct LosTarget {
    std::string
        id;  // forward, forward_right, right, backward_right, backward, backward_left, left, forward_left
    double dir_ap = 0;              // unit direction, ap component (anterior +)
    double dir_ml = 0;              // ml component (right +)
    double limit_deg = 0;           // theoretical limit in this direction [°]
    double ap_deg = 0, ml_deg = 0;  // target position at the chosen percentage [°]
};

/// The eight targets, clockwise from forward, at `percent` of the theoretical limits.
std::array<LosTarget, 8> losTargets(const LosLimits& lim, double percent);

/// COM sway angles [°] from the COM displacement [m] and the COM height above the ankle d [m].
void comAngles(const Series& com_ap, const Series& com_ml, double d_m, Series& ap_deg, Series& ml_deg);

struct LosOptions {
    LosLimits limits;
    double target_percent = 100.0;   // targets at this % of the limits
    double window_s = 8.0;           // time allowed per target after the cue [s]
    double onset_speed_deg_s = 1.0;  // movement onset threshold [°/s]
    double smoothing_hz = 5.0;       // zero-phase low-pass of the angles before differentiation [Hz]
};

struct LosDirectionResult {
    LosTarget target;
    double cue_time = 0;  // [s] from the start of the recording
    std::optional<double> reaction_time_s, movement_velocity_deg_s, endpoint_excursion_pct,
        maximum_excursion_pct, directional_control_pct;
    Text reason;  // why measures are missing (no movement, window outside the data)
};

/// Per-direction measures. `cues` holds one cue time [s] per target in `targets` order
/// (relative to the first sample); `ap_deg`/`ml_deg` are the COM angles at `fs`.
std::vector<LosDirectionResult> losMeasures(const Series& ap_deg, const Series& ml_deg, double fs,
                                            const std::array<LosTarget, 8>& targets,
                                            const std::vector<double>& cues, const LosOptions& opt);

/// The per-direction results as measures los.<direction>.<name> (measure_catalog.h; SI: the
/// movement velocity in rad/s, excursions and directional control in %); a missing value is null
/// with the direction's reason.
void losMeasureSet(const std::vector<LosDirectionResult>& results, MeasureSet& out);

}  // namespace swaylab
