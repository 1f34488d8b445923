#pragma once
// Sway measures (science.md §6) with the ids of the swaylab-cli contract:
// <signal>.<measure>[.<axis>], axis ap or ml, none = resultant / two-dimensional.
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "swaylab/core/conventions.h"
#include "swaylab/core/dsp.h"
#include "swaylab/core/text.h"
#include "swaylab/core/types.h"

namespace swaylab {

struct Measure {
    std::optional<double> value;  // SI
    std::string unit;             // SI unit text, e.g. "m", "m^2", "m/s", "Hz", "1"
    Text reason;                  // why value is empty
};

/// The point the position measures are taken from [m] (Conventions::centre).
struct Origin {
    double ap = 0, ml = 0;
};

/// Ordered map of measure id → Measure (insertion order is the display order).
class MeasureSet {
  public:
    /// The unit of every measure comes from the catalog (measure_catalog.h).
    void set(const std::string& id, double value);
    /// The same in a unit other than the catalog's, where a convention changes it (a power summed
    /// without the bin width is in m²/Hz, a diffusion read off the log–log line in m²).
    void set(const std::string& id, double value, std::string unit);
    void null(const std::string& id, const Text& reason);
    const Measure* find(const std::string& id) const;
    std::optional<double> value(const std::string& id) const;
    const std::vector<std::pair<std::string, Measure>>& items() const { return items_; }
    std::size_t size() const { return items_.size(); }

  private:
    std::vector<std::pair<std::string, Measure>> items_;
};

/// The 95 % ellipse as a shape for plots: centre, semi-axes and the angle of the major axis from the
/// ml axis towards ap [rad], scaled so that π·a·b equals ellipseArea95 under the same convention.
struct Ellipse {
    double centre_ap = 0, centre_ml = 0, a = 0, b = 0, angle = 0;
    bool valid = false;
};
Ellipse ellipse95(const Series& ap, const Series& ml, const Conventions& c);

/// Minimum durations below which a family of measures is null with reason "trial too short".
inline constexpr double kMinTimeDomainSeconds = 2.0;
inline constexpr double kMinSpectralSeconds = 10.0;
inline constexpr double kMinDiffusionSeconds = 20.0;
/// The reason of a measure null because the trial is too short: `text` (a quality_text with %1 for
/// the trial's duration and %2 for the minimum, both [s]), e.g. "trial too short: 0.5 s < 2 s".
Text tooShortReason(const char* code, double seconds, double minimum);
/// A measure id of the contract: "<signal>.<name>[.<axis>]".
std::string measureId(const std::string& signal, const char* name, const char* axis = nullptr);
/// Every measure of `signal` in one family's domain of the catalog null, with the reason.
void nullMeasures(MeasureSet& out, const std::string& signal, std::string_view domain, const Text& reason);
/// Below this range [m] a signal is taken as constant (frequencies, directions and shapes undefined).
inline constexpr double kConstantLimit = 1e-9;

/// Prieto et al. (1996) time-domain measures of a planar sway path ap/ml [m] sampled at fs, taken
/// from `origin` (nullopt: the path's own mean). Adds `<signal>.mean_position.ap|.ml` (the origin),
/// mean_distance[.ap|.ml], max_distance, rms, range, path_length, mean_velocity, mean_frequency, and
/// the 2-D range_ratio, planar_deviation, sway_direction_coefficient, sway_direction_angle,
/// ellipse_area_95, circle_area_95, sway_area_rate, length_over_area, fractal_dimension.
void timeDomainMeasures(const Series& ap, const Series& ml, double fs, const Conventions& c,
                        const std::string& signal, MeasureSet& out,
                        std::optional<Origin> origin = std::nullopt);

/// 95 % ellipse area of a planar path (mean removed) under the convention's ellipse kind [unit²]:
/// prediction π·k·√(λ1λ2) with k = F.95(2,n−2)·2(n−1)(n+1)/(n(n−2)) (Schubert & Kirchner 2014),
/// confidence 2π·F.95[2,n−2]·√det (Prieto 1996), or χ² π·5.991·√det; NaN for n < 3.
double ellipseArea95(const Series& ap, const Series& ml, const Conventions& c);
/// The same from the sums of squares and cross-products about the mean, and the sample count.
double ellipseAreaFromMoments(double sxx, double syy, double sxy, double n, const Conventions& c);

/// The Welch spectrum of one axis under the conventions.
dsp::Spectrum swaySpectrum(const Series& x, double fs, const Conventions& c);

/// Spectral measures per axis: total_power, f50, f95, frequency_mode, centroid_frequency,
/// frequency_dispersion, mean_power_frequency, the energy in (0, 0.5], (0.5, 2] and (2, ∞) Hz and
/// the frequency quotient (power in (2, 5] over (0, 2] Hz), all within the band; and the resultant
/// mean_power_frequency (axes weighted by each axis's plain sum of PSD bins in the band, as in the
/// BDS code).
void spectralMeasures(const Series& ap, const Series& ml, double fs, const Conventions& c,
                      const std::string& signal, MeasureSet& out);

/// NeuroCom-style equilibrium score ES = 100·(12.5° − (θmax − θmin))/12.5°, with θ = atan(COM_ap/h),
/// h = 0.5527·H (Nashner; NeuroCom SOT manual). comAp [m] is demeaned first.
void equilibriumScore(const Series& comAp, double height_m, const std::string& signal, MeasureSet& out);

/// Romberg quotient (eyes closed / eyes open) of one measure between two trials; nullopt when either
/// is missing or the eyes-open value is zero.
std::optional<double> rombergQuotient(const MeasureSet& eyesOpen, const MeasureSet& eyesClosed,
                                      const std::string& id);

/// F-distribution quantile for (2, m) degrees of freedom: x_p = (m/2)·((1−p)^(−2/m) − 1).
double fQuantile2(double p, double m);

}  // namespace swaylab
