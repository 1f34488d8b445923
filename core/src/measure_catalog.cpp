#include "swaylab/core/measure_catalog.h"

namespace swaylab {

namespace {
constexpr const char* kPrieto = "Prieto TE et al. (1996) IEEE Trans Biomed Eng 43:956";
constexpr const char* kCollins = "Collins JJ, De Luca CJ (1993) Exp Brain Res 95:308";
constexpr const char* kMancini = "Mancini M et al. (2012) J NeuroEng Rehabil 9:59";
constexpr const char* kNashner = "Nashner LM (1993) Computerized dynamic posturography; NeuroCom manual";
constexpr const char* kQuijoux = "Quijoux F et al. (2021) Physiol Rep 9:e15067";
}  // namespace

const std::vector<MeasureInfo>& measureCatalog() {
    using F = MeasureFamily;
    static const std::vector<MeasureInfo> all = {
        // Time domain of the COP and COM paths, taken from their mean (--centre).
        {F::Sway, "mean_position", "m", SWAYLAB_TR_NOOP("Measures", "mean position"), "time",
         "Quijoux F et al. (2021) Physiol Rep 9:e15067 (the origin of the position measures)", kPerAxis},
        {F::Sway, "mean_distance", "m", SWAYLAB_TR_NOOP("Measures", "mean distance"), "time", kPrieto, kBoth},
        {F::Sway, "max_distance", "m", SWAYLAB_TR_NOOP("Measures", "maximal distance"), "time", kQuijoux,
         kBoth},
        {F::Sway, "rms", "m", SWAYLAB_TR_NOOP("Measures", "RMS distance"), "time", kPrieto, kBoth},
        {F::Sway, "range", "m", SWAYLAB_TR_NOOP("Measures", "range"), "time",
         "Prieto 1996 (resultant: the largest distance between two points)", kBoth},
        {F::Sway, "path_length", "m", SWAYLAB_TR_NOOP("Measures", "path length"), "time", kPrieto, kBoth},
        {F::Sway, "mean_velocity", "m/s", SWAYLAB_TR_NOOP("Measures", "mean velocity"), "time", kPrieto,
         kBoth},
        {F::Sway, "mean_frequency", "Hz", SWAYLAB_TR_NOOP("Measures", "mean frequency"), "time", kPrieto,
         kBoth},
        {F::Sway, "range_ratio", "1", SWAYLAB_TR_NOOP("Measures", "range ratio (ML/AP)"), "time", kQuijoux,
         kNoAxis},
        {F::Sway, "planar_deviation", "m", SWAYLAB_TR_NOOP("Measures", "planar deviation"), "time", kQuijoux,
         kNoAxis},
        {F::Sway, "sway_direction_coefficient", "1",
         SWAYLAB_TR_NOOP("Measures", "sway direction coefficient"), "time", kQuijoux, kNoAxis},
        {F::Sway, "sway_direction_angle", "rad",
         SWAYLAB_TR_NOOP("Measures", "principal sway direction (from AP)"), "time",
         "Oliveira LF et al. (1996) Physiol Meas 17:305; Quijoux 2021", kNoAxis},
        // The velocity by Savitzky–Golay differentiation.
        {F::Sway, "phase_plane_parameter", "m", SWAYLAB_TR_NOOP("Measures", "phase plane parameter"),
         "velocity", "Riley MA et al. (1995) J Rehabil Res Dev 32:227; Quijoux 2021", kPerAxis},
        {F::Sway, "velocity_zero_crossings", "1", SWAYLAB_TR_NOOP("Measures", "velocity zero crossings"),
         "velocity", kQuijoux, kPerAxis},
        {F::Sway, "peak_velocity_positive", "m/s", SWAYLAB_TR_NOOP("Measures", "mean positive velocity peak"),
         "velocity", kQuijoux, kPerAxis},
        {F::Sway, "peak_velocity_negative", "m/s", SWAYLAB_TR_NOOP("Measures", "mean negative velocity peak"),
         "velocity", kQuijoux, kPerAxis},
        {F::Sway, "peak_velocity", "m/s", SWAYLAB_TR_NOOP("Measures", "mean velocity peak"), "velocity",
         kQuijoux, kPerAxis},
        // Sway density.
        {F::Sway, "sway_density_mean_peak", "s", SWAYLAB_TR_NOOP("Measures", "sway density, mean peak"),
         "density", "Baratto L et al. (2002) Motor Control 6:246; Quijoux 2021", kNoAxis, true},
        {F::Sway, "sway_density_peak_distance", "m",
         SWAYLAB_TR_NOOP("Measures", "sway density, mean distance between peaks"), "density",
         "Baratto L et al. (2002) Motor Control 6:246; Quijoux 2021", kNoAxis, true},
        // Areas.
        {F::Sway, "ellipse_area_95", "m^2", SWAYLAB_TR_NOOP("Measures", "95 % ellipse area"), "area",
         "Schubert P, Kirchner M (2014) Gait Posture 39:518 (prediction); Prieto 1996 (confidence)", kNoAxis},
        {F::Sway, "circle_area_95", "m^2", SWAYLAB_TR_NOOP("Measures", "95 % circle area"), "area", kPrieto,
         kNoAxis},
        {F::Sway, "sway_area_rate", "m^2/s", SWAYLAB_TR_NOOP("Measures", "sway area per second"), "area",
         "Hufschmidt A et al. (1980) Arch Psychiatr Nervenkr 228:135; Prieto 1996", kNoAxis},
        {F::Sway, "length_over_area", "1/m", SWAYLAB_TR_NOOP("Measures", "length over area (LFS)"), "area",
         kQuijoux, kNoAxis},
        {F::Sway, "fractal_dimension", "1", SWAYLAB_TR_NOOP("Measures", "fractal dimension"), "area",
         "Prieto 1996 (after Katz 1988); --fractal-dimension ellipse: Quijoux 2021", kNoAxis},
        // Welch spectrum.
        {F::Sway, "total_power", "m^2", SWAYLAB_TR_NOOP("Measures", "total power"), "frequency", kPrieto,
         kPerAxis},
        {F::Sway, "f50", "Hz", SWAYLAB_TR_NOOP("Measures", "median frequency (F50)"), "frequency", kPrieto,
         kPerAxis},
        {F::Sway, "f95", "Hz", SWAYLAB_TR_NOOP("Measures", "95 % power frequency (F95)"), "frequency",
         kPrieto, kPerAxis},
        {F::Sway, "frequency_mode", "Hz", SWAYLAB_TR_NOOP("Measures", "frequency mode"), "frequency",
         kQuijoux, kPerAxis},
        {F::Sway, "centroid_frequency", "Hz", SWAYLAB_TR_NOOP("Measures", "centroidal frequency"),
         "frequency", kPrieto, kPerAxis},
        {F::Sway, "frequency_dispersion", "1", SWAYLAB_TR_NOOP("Measures", "frequency dispersion"),
         "frequency", kPrieto, kPerAxis},
        {F::Sway, "mean_power_frequency", "Hz", SWAYLAB_TR_NOOP("Measures", "mean power frequency"),
         "frequency", "Santos DA, Duarte M (2016) PeerJ 4:e2648", kBoth},
        {F::Sway, "energy_below_05", "m^2", SWAYLAB_TR_NOOP("Measures", "power below 0.5 Hz"), "frequency",
         kQuijoux, kPerAxis},
        {F::Sway, "energy_05_2", "m^2", SWAYLAB_TR_NOOP("Measures", "power 0.5–2 Hz"), "frequency", kQuijoux,
         kPerAxis},
        {F::Sway, "energy_above_2", "m^2", SWAYLAB_TR_NOOP("Measures", "power above 2 Hz"), "frequency",
         kQuijoux, kPerAxis},
        {F::Sway, "frequency_quotient", "1", SWAYLAB_TR_NOOP("Measures", "frequency quotient (2–5 / 0–2 Hz)"),
         "frequency", kQuijoux, kPerAxis},
        // Stabilogram diffusion.
        {F::Sway, "sda_short_diffusion", "m^2/s",
         SWAYLAB_TR_NOOP("Measures", "short-term diffusion coefficient"), "diffusion", kCollins, kPerAxis},
        {F::Sway, "sda_long_diffusion", "m^2/s",
         SWAYLAB_TR_NOOP("Measures", "long-term diffusion coefficient"), "diffusion", kCollins, kPerAxis},
        {F::Sway, "sda_critical_time", "s", SWAYLAB_TR_NOOP("Measures", "critical time (diffusion)"),
         "diffusion", kCollins, kPerAxis},
        {F::Sway, "sda_critical_msd", "m^2", SWAYLAB_TR_NOOP("Measures", "critical mean square displacement"),
         "diffusion", kCollins, kPerAxis},
        {F::Sway, "sda_short_scaling", "1", SWAYLAB_TR_NOOP("Measures", "short-term scaling exponent"),
         "diffusion", "Collins JJ, De Luca CJ (1994) Phys Rev Lett 73:764", kPerAxis},
        {F::Sway, "sda_long_scaling", "1", SWAYLAB_TR_NOOP("Measures", "long-term scaling exponent"),
         "diffusion", "Collins JJ, De Luca CJ (1994) Phys Rev Lett 73:764", kPerAxis},
        // Clinical composite.
        {F::Sway, "equilibrium_score", "1", SWAYLAB_TR_NOOP("Measures", "equilibrium score"), "clinical",
         kNashner, kNoAxis},
        // Trunk IMU (ISway).
        {F::Imu, "acc_rms", "m/s^2", SWAYLAB_TR_NOOP("Measures", "RMS acceleration"), "imu", kMancini,
         kPerAxis},
        {F::Imu, "jerk", "m^2/s^6", SWAYLAB_TR_NOOP("Measures", "jerk"), "imu", kMancini, kPerAxis},
        {F::Imu, "path_length", "m/s^2", SWAYLAB_TR_NOOP("Measures", "path length"), "imu", kMancini,
         kPerAxis},
        {F::Imu, "mean_velocity", "m/s^3", SWAYLAB_TR_NOOP("Measures", "mean velocity"), "imu", kMancini,
         kPerAxis},
        {F::Imu, "ellipse_area_95", "m^2/s^4", SWAYLAB_TR_NOOP("Measures", "95 % ellipse area"), "imu",
         kMancini, kNoAxis},
        {F::Imu, "centroid_frequency", "Hz", SWAYLAB_TR_NOOP("Measures", "centroidal frequency"), "imu",
         kMancini, kPerAxis},
        {F::Imu, "f95", "Hz", SWAYLAB_TR_NOOP("Measures", "95 % power frequency (F95)"), "imu", kMancini,
         kPerAxis},
        {F::Imu, "sway_angle_rms", "rad", SWAYLAB_TR_NOOP("Measures", "RMS sway angle"), "imu",
         "Moe-Nilssen R (1998) Clin Biomech 13:320 (tilt); SwayLab science brief §5", kPerAxis},
        {F::Imu, "sway_angle_range", "rad", SWAYLAB_TR_NOOP("Measures", "sway angle range"), "imu",
         "SwayLab science brief §5", kPerAxis},
        // Limits of stability, per direction.
        {F::Los, "reaction_time", "s", SWAYLAB_TR_NOOP("Measures", "reaction time"), "los", kNashner,
         kNoAxis},
        {F::Los, "movement_velocity", "rad/s", SWAYLAB_TR_NOOP("Measures", "movement velocity"), "los",
         kNashner, kNoAxis},
        {F::Los, "endpoint_excursion", "%", SWAYLAB_TR_NOOP("Measures", "endpoint excursion"), "los",
         kNashner, kNoAxis},
        {F::Los, "maximum_excursion", "%", SWAYLAB_TR_NOOP("Measures", "maximum excursion"), "los", kNashner,
         kNoAxis},
        {F::Los, "directional_control", "%", SWAYLAB_TR_NOOP("Measures", "directional control"), "los",
         kNashner, kNoAxis},
    };
    return all;
}

MeasureId parseMeasureId(std::string_view id) {
    MeasureId m;
    const auto dot = id.find('.');
    if (dot == std::string_view::npos) {
        m.name = id;
        return m;
    }
    m.signal = id.substr(0, dot);
    std::string_view rest = id.substr(dot + 1);
    if (m.signal == "los") {
        const auto d2 = rest.find('.');
        if (d2 != std::string_view::npos) m.direction = rest.substr(0, d2), rest = rest.substr(d2 + 1);
    }
    for (std::string_view ax : {".ap", ".ml"})
        if (rest.size() > ax.size() && rest.substr(rest.size() - ax.size()) == ax) {
            m.axis = ax.substr(1);
            rest = rest.substr(0, rest.size() - ax.size());
        }
    m.name = rest;
    return m;
}

const MeasureInfo* measureInfo(std::string_view id) {
    const MeasureId m = parseMeasureId(id);
    const MeasureFamily family = m.signal == "imu"   ? MeasureFamily::Imu
                                 : m.signal == "los" ? MeasureFamily::Los
                                                     : MeasureFamily::Sway;
    for (const auto& e : measureCatalog())
        if (e.family == family && m.name == e.name) return &e;
    return nullptr;
}

std::vector<const MeasureInfo*> measuresOf(MeasureFamily family, std::string_view domain) {
    std::vector<const MeasureInfo*> out;
    for (const auto& e : measureCatalog())
        if (e.family == family && domain == e.domain) out.push_back(&e);
    return out;
}

std::string measureUnit(std::string_view id) {
    const MeasureInfo* e = measureInfo(id);
    return e ? e->unit : "";
}

}  // namespace swaylab
