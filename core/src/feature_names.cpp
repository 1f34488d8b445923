#include "swaylab/core/feature_names.h"

#include <algorithm>
#include <numbers>

#include "swaylab/core/errors.h"

namespace swaylab {

namespace {
// The toolbox's compute_all_features order (positional, dynamic, frequentist, stochastic).
const std::vector<FeatureName> kQuijoux2021 = {
    {"mean_value_ML", "cop.mean_position.ml"},
    {"mean_value_AP", "cop.mean_position.ap"},
    {"mean_distance_ML", "cop.mean_distance.ml"},
    {"mean_distance_AP", "cop.mean_distance.ap"},
    {"mean_distance_Radius", "cop.mean_distance"},
    {"maximal_distance_ML", "cop.max_distance.ml"},
    {"maximal_distance_AP", "cop.max_distance.ap"},
    {"maximal_distance_Radius", "cop.max_distance"},
    {"rms_ML", "cop.rms.ml"},
    {"rms_AP", "cop.rms.ap"},
    {"rms_Radius", "cop.rms"},
    {"range_ML", "cop.range.ml"},
    {"range_AP", "cop.range.ap"},
    {"range_ML_AND_AP", "cop.range"},
    {"range_ratio_ML_AND_AP", "cop.range_ratio"},
    {"planar_deviation_ML_AND_AP", "cop.planar_deviation"},
    {"coefficient_sway_direction_ML_AND_AP", "cop.sway_direction_coefficient"},
    {"confidence_ellipse_area_ML_AND_AP", "cop.ellipse_area_95"},
    {"principal_sway_direction_ML_AND_AP", "cop.sway_direction_angle"},
    {"mean_velocity_ML", "cop.mean_velocity.ml"},
    {"mean_velocity_AP", "cop.mean_velocity.ap"},
    {"mean_velocity_ML_AND_AP", "cop.mean_velocity"},
    {"sway_area_per_second_ML_AND_AP", "cop.sway_area_rate"},
    {"phase_plane_parameter_ML", "cop.phase_plane_parameter.ml"},
    {"phase_plane_parameter_AP", "cop.phase_plane_parameter.ap"},
    {"LFS_ML_AND_AP", "cop.length_over_area"},
    {"fractal_dimension_ML_AND_AP", "cop.fractal_dimension"},
    {"zero_crossing_SPD_ML", "cop.velocity_zero_crossings.ml"},
    {"peak_velocity_pos_SPD_ML", "cop.peak_velocity_positive.ml"},
    {"peak_velocity_neg_SPD_ML", "cop.peak_velocity_negative.ml"},
    {"peak_velocity_all_SPD_ML", "cop.peak_velocity.ml"},
    {"zero_crossing_SPD_AP", "cop.velocity_zero_crossings.ap"},
    {"peak_velocity_pos_SPD_AP", "cop.peak_velocity_positive.ap"},
    {"peak_velocity_neg_SPD_AP", "cop.peak_velocity_negative.ap"},
    {"peak_velocity_all_SPD_AP", "cop.peak_velocity.ap"},
    {"mean_peak_Sway_Density", "cop.sway_density_mean_peak"},
    {"mean_distance_peak_Sway_Density", "cop.sway_density_peak_distance"},
    {"mean_frequency_ML", "cop.mean_frequency.ml"},
    {"mean_frequency_AP", "cop.mean_frequency.ap"},
    {"mean_frequency_ML_AND_AP", "cop.mean_frequency"},
    {"total_power_Power_Spectrum_Density_ML", "cop.total_power.ml"},
    {"total_power_Power_Spectrum_Density_AP", "cop.total_power.ap"},
    {"power_frequency_50_Power_Spectrum_Density_ML", "cop.f50.ml"},
    {"power_frequency_50_Power_Spectrum_Density_AP", "cop.f50.ap"},
    {"power_frequency_95_Power_Spectrum_Density_ML", "cop.f95.ml"},
    {"power_frequency_95_Power_Spectrum_Density_AP", "cop.f95.ap"},
    {"frequency_mode_Power_Spectrum_Density_ML", "cop.frequency_mode.ml"},
    {"frequency_mode_Power_Spectrum_Density_AP", "cop.frequency_mode.ap"},
    {"centroid_frequency_Power_Spectrum_Density_ML", "cop.centroid_frequency.ml"},
    {"centroid_frequency_Power_Spectrum_Density_AP", "cop.centroid_frequency.ap"},
    {"frequency_dispersion_Power_Spectrum_Density_ML", "cop.frequency_dispersion.ml"},
    {"frequency_dispersion_Power_Spectrum_Density_AP", "cop.frequency_dispersion.ap"},
    {"energy_content_below_05_Power_Spectrum_Density_ML", "cop.energy_below_05.ml"},
    {"energy_content_below_05_Power_Spectrum_Density_AP", "cop.energy_below_05.ap"},
    {"energy_content_05_2_Power_Spectrum_Density_ML", "cop.energy_05_2.ml"},
    {"energy_content_05_2_Power_Spectrum_Density_AP", "cop.energy_05_2.ap"},
    {"energy_content_above_2_Power_Spectrum_Density_ML", "cop.energy_above_2.ml"},
    {"energy_content_above_2_Power_Spectrum_Density_AP", "cop.energy_above_2.ap"},
    {"frequency_quotient_Power_Spectrum_Density_ML", "cop.frequency_quotient.ml"},
    {"frequency_quotient_Power_Spectrum_Density_AP", "cop.frequency_quotient.ap"},
    {"short_time_diffusion_Diffusion_ML", "cop.sda_short_diffusion.ml"},
    {"long_time_diffusion_Diffusion_ML", "cop.sda_long_diffusion.ml"},
    {"critical_time_Diffusion_ML", "cop.sda_critical_time.ml"},
    {"critical_displacement_Diffusion_ML", "cop.sda_critical_msd.ml"},
    {"short_time_scaling_Diffusion_ML", "cop.sda_short_scaling.ml"},
    {"long_time_scaling_Diffusion_ML", "cop.sda_long_scaling.ml"},
    {"short_time_diffusion_Diffusion_AP", "cop.sda_short_diffusion.ap"},
    {"long_time_diffusion_Diffusion_AP", "cop.sda_long_diffusion.ap"},
    {"critical_time_Diffusion_AP", "cop.sda_critical_time.ap"},
    {"critical_displacement_Diffusion_AP", "cop.sda_critical_msd.ap"},
    {"short_time_scaling_Diffusion_AP", "cop.sda_short_scaling.ap"},
    {"long_time_scaling_Diffusion_AP", "cop.sda_long_scaling.ap"},
};
}  // namespace

std::vector<std::string> featureNameSchemes() {
    return {"quijoux2021"};
}

const std::vector<FeatureName>& featureNames(const std::string& scheme) {
    if (scheme == "quijoux2021") return kQuijoux2021;
    throw AnalysisError("--feature-names: expected quijoux2021, got '" + scheme + "'");
}

Conventions featureNamePreset(const std::string& scheme) {
    featureNames(scheme);  // known
    return Conventions::fromPreset(scheme);
}

std::vector<std::string> featureNameConflicts(const std::string& scheme, const Conventions& c) {
    // What a pipeline sets (the toolbox's paper pipeline: --resample 25 --lowpass 10) and what
    // changes no named value (the COM, the plate's load threshold).
    return c.differences(featureNamePreset(scheme), {"preset", "resample", "lowpass", "trim", "com_method",
                                                     "anthropometry", "force_offset", "fz_threshold"});
}

std::pair<double, std::string> toCentimetreUnits(double si, const std::string& unit) {
    if (unit == "m") return {si * 100.0, "cm"};
    if (unit == "m^2") return {si * 1e4, "cm^2"};
    if (unit == "m/s") return {si * 100.0, "cm/s"};
    if (unit == "m^2/s") return {si * 1e4, "cm^2/s"};
    if (unit == "m^2/Hz") return {si * 1e4, "cm^2/Hz"};
    if (unit == "1/m") return {si / 100.0, "1/cm"};
    if (unit == "rad") return {si * 180.0 / std::numbers::pi, "deg"};
    return {si, unit};
}

std::vector<NamedFeature> namedFeatures(const std::string& scheme, const MeasureSet& m) {
    std::vector<NamedFeature> out;
    for (const FeatureName& f : featureNames(scheme)) {
        NamedFeature n{f.name, f.measure, {}, std::nullopt, {}};
        const Measure* me = m.find(f.measure);
        if (!me) {
            n.reason = coded(text_code::kNotComputed);
            out.push_back(std::move(n));
            continue;
        }
        if (me->value) {
            auto [v, u] = toCentimetreUnits(*me->value, me->unit);
            n.value = v;
            n.unit = std::move(u);
        } else {
            n.unit = toCentimetreUnits(1.0, me->unit).second;
            n.reason = me->reason;
        }
        out.push_back(std::move(n));
    }
    return out;
}

}  // namespace swaylab
