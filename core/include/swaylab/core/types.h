#pragma once
// Typed recordings: what every device and reader produces and what the analysis consumes.
// All quantities are SI. Axis names follow the anatomy: ap (antero-posterior, anterior +),
// ml (medio-lateral, subject's right +), v (vertical, up +).
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace swaylab {

using Series = std::vector<double>;

/// Six-component force plate signals in the *plate* frame used internally:
/// x = ap (anterior +), y = ml (right +), z = down (the AMTI/BDS frame, right-handed).
/// Forces [N] are those applied *by the subject on the plate* (fz > 0 when loaded);
/// moments [N·m] are about the transducer origin.
struct SixAxis {
    Series fx, fy, fz;  // [N]
    Series mx, my, mz;  // [N·m]
    std::size_t size() const { return fz.size(); }
};

/// Where the transducer origin sits: the position of the centre of the plate's working surface
/// relative to the transducer origin, in plate axes [m] (C3D ORIGIN semantics). For a plate whose
/// transducer lies below the surface, `surface_from_origin_down` is negative (z points down).
struct PlateGeometry {
    double surface_from_origin_ap = 0.0;    // [m]
    double surface_from_origin_ml = 0.0;    // [m]
    double surface_from_origin_down = 0.0;  // [m]
    double length_ap = 0.5;                 // [m] plate size, for display and sanity checks
    double width_ml = 0.5;                  // [m]
    double centre_ap = 0.0;                 // [m] position of this plate's surface centre in the
    double centre_ml = 0.0;                 //     common frame (two plates, one under each foot)
};

/// Four load cells at the corners of a rectangle (Wii Balance Board or DIY plate).
/// TL = front-left, TR = front-right, BL = back-left, BR = back-right (subject's view). [N]
struct LoadCells {
    Series tl, tr, bl, br;
    double width_ml = 0.433;   // [m] distance between left and right cells (WBB: 433 mm)
    double length_ap = 0.238;  // [m] distance between front and back cells (WBB: 238 mm)
    std::size_t size() const { return tl.size(); }
};

/// Lower-trunk IMU in sensor axes (as mounted; tilt is corrected in the analysis).
/// acc_* is specific force [m/s²] (what an accelerometer reads: +g on acc_v at rest);
/// gyro_ap / gyro_ml are the rates of the ap / ml sway angles [rad/s], gyro_v is yaw rate.
struct ImuData {
    double fs = 0.0;  // [Hz]
    /// [s] on the recording's one clock, the plate's `time`'s: where both carry stamps, the analysis
    /// places the IMU on the plate by them (an IMU started later starts later). May be empty: then
    /// sample j is at j/fs from the plate's first sample.
    Series time;
    Series acc_ap, acc_ml, acc_v;
    Series gyro_ap, gyro_ml, gyro_v;
    std::size_t size() const { return acc_ap.size(); }
    bool hasGyro() const { return !gyro_ap.empty(); }
};

/// A channel the reader did not recognise: kept, never dropped.
struct ExtraChannel {
    std::string name;
    std::string unit;
    Series values;
};

struct Subject {
    std::optional<double> height_m;  // [m]
    std::optional<double> mass_kg;   // [kg]
    std::optional<double> age_years;
    std::string sex;  // F, M, X or empty
};

/// One trial as acquired or imported. Force-plate quantities share `fs` and `time`.
struct Recording {
    double fs = 0.0;  // force-plate sample rate [Hz]
    Series time;      // [s] plate sample times (device time; the IMU's `time` is on the same clock)
    std::vector<SixAxis> plates;
    std::vector<PlateGeometry> geometry;  // one per plate (defaults if missing)
    std::optional<LoadCells> load_cells;
    /// COP given directly by the file [m], common frame. When forces are present too, this COP is
    /// used as given (it is what the file's authors analysed) and the forces give the load mask and
    /// the horizontal forces.
    Series cop_ap, cop_ml;
    std::optional<ImuData> imu;
    std::vector<ExtraChannel> extra;
    Subject subject;
    std::string condition;  // eo-firm, ec-firm, eo-foam, ec-foam, or free text
    /// Free-form provenance: source format, the vendor's original sign convention, ...
    std::map<std::string, std::string> metadata;
    /// Ground truth from the simulator (empty otherwise) [m] / [rad]: COM and COP at the plate's
    /// rate (`fs`), the sway angles at the IMU's (`imu->fs`), one per IMU sample.
    Series truth_com_ap, truth_com_ml, truth_cop_ap, truth_cop_ml, truth_theta_ap, truth_theta_ml;

    std::size_t samples() const;  // the plate's (or the file's COP's) samples
    /// What a trial is listed with: the plate's samples and seconds, or the IMU's when it was
    /// recorded alone (a phone export).
    std::size_t recordedSamples() const { return samples() > 0 || !imu ? samples() : imu->size(); }
    double duration() const {
        if (samples() == 0 && imu && imu->fs > 0) return static_cast<double>(imu->size()) / imu->fs;
        return fs > 0 ? static_cast<double>(samples()) / fs : 0.0;
    }
};

}  // namespace swaylab
