#pragma once
// The analysis pipeline: Recording → COP → COM (every method available) → measures, IMU → sway.
#include <optional>

#include "swaylab/core/anthropometry.h"
#include "swaylab/core/com.h"
#include "swaylab/core/conventions.h"
#include "swaylab/core/cop.h"
#include "swaylab/core/diffusion.h"
#include "swaylab/core/errors.h"
#include "swaylab/core/imu.h"
#include "swaylab/core/los.h"
#include "swaylab/core/measures.h"
#include "swaylab/core/quality.h"

namespace swaylab {

struct AnalysisOptions {
    Conventions conventions;
    std::optional<double> height_m;      // overrides the recording's subject [m]
    std::optional<double> mass_kg;       // [kg]
    std::optional<double> imu_height_m;  // sensor height above the ankle [m]; default: the
                                         // device's (metadata imu.height_m), else 0.53·H
    DiffusionOptions diffusion;
    double max_interpolated_gap_s = 0.1;  // gaps of invalid samples up to this are interpolated
    bool all_com_methods = true;          // every available COM estimator and its measures (com_<method>.*),
                                          // not only the default method
};

struct TrialResult {
    Conventions conventions;
    std::optional<PendulumParams> pendulum;
    double fs = 0;                 // analysis rate [Hz]
    double start_time = 0;         // [s] of the first analysed sample in the recording
    CopSeries cop;                 // analysed COP (after gap handling, trim, resample, low-pass)
    std::vector<ComEstimate> com;  // every available estimator; com.front() is the default method
    std::optional<ImuSway> imu;
    /// A limits-of-stability trial's per-direction results (empty for any other trial): made when
    /// the recording carries its cues (metadata los.cues_s, [s] from the recording's start, one per
    /// target; los.target_percent; los.window_s), from the default COM.
    std::vector<LosDirectionResult> los;
    MeasureSet measures;
    QualityReport quality;
    std::vector<std::pair<std::string, std::string>> subject;  // what the analysis used, for the record
    const ComEstimate* comMethod(const std::string& id) const;
    bool isLimitsOfStability() const { return !los.empty(); }
};

/// Never throws for bad data: every measure that cannot be computed is null with its reason, and
/// the problem is in `quality`. Throws AnalysisError only for invalid options.
TrialResult analyze(const Recording& rec, const AnalysisOptions& opt);

/// A recording whose plate samples carry increasing but irregular time stamps (the Wii Balance
/// Board's event times, a jittered export), resampled by linear interpolation on the stamps onto a
/// uniform grid from its first stamp, at `rec.fs` or, when the stamps' median rate is more than
/// 10 % off it, at that rate in whole hertz; grid points inside a gap of more than 5 intervals are NaN (found
/// and handled as missing by the analysis, never made up). Nullopt when the stamps are uniform within 10 % of
/// 1/fs, missing, or not increasing. analyze() applies it first and says so (quality flag time_resampled);
/// convert writes the resampled rows.
std::optional<Recording> uniformOnStamps(const Recording& rec);

/// The ISway measures (Mancini et al. 2012, J NeuroEng Rehabil 9:59) from tilt-corrected trunk
/// acceleration low-passed at opt.isway_lowpass_hz, and the sway-angle measures.
void imuMeasures(const ImuSway& s, const ImuSwayOptions& opt, const Conventions& c, MeasureSet& out);

}  // namespace swaylab
