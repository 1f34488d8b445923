#include "swaylab/core/measure_catalog.h"

namespace swaylab {

namespace {
constexpr const char* kPrieto = "Prieto TE et al. (1996) IEEE Trans Biomed Eng 43:956";
constexpr const char* kCollins = "Collins JJ, De Luca CJ (1993) Exp Brain Res 95:308";
constexpr const char* kMancini = "Mancini M et al. (2012) J NeuroEng Rehabil 9:59";
constexpr const char* kNashner = "Nashner LM (1993) Computerized dynamic posturography; NeuroCom manual";
}  // namespace

const std::vector<MeasureInfo>& measureCatalog() {
    using F = MeasureFamily;
    static const std::vector<MeasureInfo> all = {
        // Time domain of the COP and COM paths, the mean removed.
        {F::Sway, "mean_distance", "m", SWAYLAB_TR_NOOP("Measures", "mean distance"), "time", kPrieto, kBoth},
        {F::Sway, "rms", "m", SWAYLAB_TR_NOOP("Measures", "RMS distance"), "time", kPrieto, kBoth},
        {F::Sway, "range", "m", SWAYLAB_TR_NOOP("Measures", "range"), "time",
         "Prieto 1996 (resultant: the largest distance between two points)", kBoth},
        {F::Sway, "path_length", "m", SWAYLAB_TR_NOOP("Measures", "path length"), "time", kPrieto, kBoth},
        {F::Sway, "mean_velocity", "m/s", SWAYLAB_TR_NOOP("Measures", "mean velocity"), "time", kPrieto,
         kBoth},
        {F::Sway, "mean_frequency", "Hz", SWAYLAB_TR_NOOP("Measures", "mean frequency"), "time", kPrieto,
         kBoth},
        // Areas.
        {F::Sway, "ellipse_area_95", "m^2", SWAYLAB_TR_NOOP("Measures", "95 % ellipse area"), "area",
         "Schubert P, Kirchner M (2014) Gait Posture 39:518 (prediction); Prieto 1996 (confidence)", kNoAxis},
        {F::Sway, "circle_area_95", "m^2", SWAYLAB_TR_NOOP("Measures", "95 % circle area"), "area", kPrieto,
         kNoAxis},
        {F::Sway, "sway_area_rate", "m^2/s", SWAYLAB_TR_NOOP("Measures", "sway area per second"), "area",
         "Hufschmidt A et al. (1980) Arch Psychiatr Nervenkr 228:135; Prieto 1996", kNoAxis},
        {F::Sway, "fractal_dimension", "1", SWAYLAB_TR_NOOP("Measures", "fractal dimension"), "area",
         "Prieto 1996 (after Katz 1988)", kNoAxis},
        // Welch spectrum.
        {F::Sway, "total_power", "m^2", SWAYLAB_TR_NOOP("Measures", "total power"), "frequency", kPrieto,
         kPerAxis},
        {F::Sway, "f50", "Hz", SWAYLAB_TR_NOOP("Measures", "median frequency (F50)"), "frequency", kPrieto,
         kPerAxis},
        {F::Sway, "f95", "Hz", SWAYLAB_TR_NOOP("Measures", "95 % power frequency (F95)"), "frequency",
         kPrieto, kPerAxis},
        {F::Sway, "centroid_frequency", "Hz", SWAYLAB_TR_NOOP("Measures", "centroidal frequency"),
         "frequency", kPrieto, kPerAxis},
        {F::Sway, "frequency_dispersion", "1", SWAYLAB_TR_NOOP("Measures", "frequency dispersion"),
         "frequency", kPrieto, kPerAxis},
        {F::Sway, "mean_power_frequency", "Hz", SWAYLAB_TR_NOOP("Measures", "mean power frequency"),
         "frequency", "Santos DA, Duarte M (2016) PeerJ 4:e2648", kBoth},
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
