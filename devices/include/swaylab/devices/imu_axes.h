#pragma once
// The mapping of an IMU's sensor axes onto the body axes ap (forward), ml (right) and v (up), shared
// by every IMU reader (APDM-style HDF5, phone exports). A spec names, for ap, ml and v in that order,
// the sensor axis and its sign: "+x,+y,-z" is x forward, y right, z down. Sensor frames are
// right-handed; a spec that is not a rotation (it would flip the angular velocity) is refused.
#include <array>
#include <string>
#include <utility>

#include "swaylab/core/types.h"

namespace swaylab {

struct ImuAxisMap {
    std::array<std::pair<int, double>, 3> axes{};  // ap, ml, v: (sensor axis 0–2, sign)
    std::string spec;
};

/// Parses "AP,ML,V" (e.g. "-z,+x,+y"); throws ReadError naming `file` and "--imu-axes".
ImuAxisMap parseImuAxes(const std::string& file, const std::string& spec);

/// The phone's axes (x to the right of the screen, y to its top, z out of the screen: Android's and
/// iOS's device frame) for a placement on the trunk, top edge up (docs/phone-placement.md):
/// "lower-back" (screen facing backwards, on L3–L5) is "-z,+x,+y"; "sternum" (screen facing
/// forwards) is "+z,-x,+y". Throws ReadError for another name.
std::string phoneAxesFor(const std::string& file, const std::string& placement);

/// Appends one sample: `acc` (m/s², specific force) and, when given, `gyro` (rad/s) in sensor axes,
/// mapped to the body axes. The gyroscope's named rates follow ImuData: gyro_ap is the rate of the
/// ap sway angle (−ω about ml), gyro_ml that of the ml angle (+ω about ap), gyro_v +ω about v.
void appendMapped(ImuData& imu, const ImuAxisMap& map, const double acc[3], const double* gyro);

}  // namespace swaylab
