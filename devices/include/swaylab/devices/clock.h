#pragma once
// One clock for a plate and an IMU recorded apart. Within one Recording the plate's `time` and the
// IMU's `time` share a clock (types.h), and the analysis places the IMU by them. Recordings read
// from two files share one only when both sources say where their clock's zero lies in Unix time
// (kClockEpochKey): a Wii Balance Board's kernel event times, a phone export's stamps (Sensor
// Logger's ns since the epoch, phyphox's meta/time.csv), an APDM file's µs since the epoch, a text
// export whose time column is Unix time. attachImu then aligns them by those stamps and records the
// offset; else the IMU is taken to start with the plate, and that is recorded too.
#include <optional>
#include <string>

#include "swaylab/core/types.h"

namespace swaylab {

/// Metadata key: the Unix time [s, UTC] of the recording's clock zero (time = 0 of its `time` and
/// `imu->time`), written with microseconds. Absent: the source gives no absolute clock.
inline constexpr const char* kClockEpochKey = "time.epoch_s";

/// Whether `s` [s] is a plausible Unix time (1973 to 2286): a stamp in another unit or from another
/// origin is no clock.
inline bool looksUnixTime(double s) {
    return s > 1e8 && s < 1e10;
}

std::optional<double> clockEpoch(const Recording& r);
void setClockEpoch(Recording& r, double unixSeconds);

/// How attachImu placed the IMU on the plate's time: `offset_s` [s] is the IMU's first sample
/// minus the plate's first sample; `how` says by what (recorded as imu.alignment).
struct ImuPlacement {
    double offset_s = 0;
    std::string how;
};

/// Puts the IMU of `imuRec` (read from `imuName`) on `plate` (read from `plateName`): by the two
/// clocks' Unix times when both are known; by `offset_s` when given (the IMU's first sample that
/// many seconds after the plate's, overriding the clocks); else by their first samples. The
/// placement is recorded in the plate's metadata (imu.alignment, imu.offset_s, imu.source.file and
/// the IMU reader's imu.* keys). Throws ReadError naming the IMU file when it has no IMU channels
/// or its stamps do not overlap the plate's.
ImuPlacement attachImu(Recording& plate, Recording imuRec, const std::string& plateName,
                       const std::string& imuName, std::optional<double> offset_s = std::nullopt);

}  // namespace swaylab
