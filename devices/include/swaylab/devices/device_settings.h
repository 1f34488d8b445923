#pragma once
// What a device does not say about itself, set per kind of device (the registry's ids: "serial",
// "wbb", ...) in the study (<study>/devices.json, Study::deviceSettings) and edited in the GUI's
// settings and with `swaylab-cli devices`: the load cells' distances and the IMU's height. A
// device's own declaration (a version-2 serial header's CELLS, IMU_HEIGHT) always wins; the trial
// records where each value came from.
#include <QJsonObject>
#include <QString>
#include <optional>

#include "swaylab/core/types.h"

namespace swaylab {

struct DeviceSettings {
    std::optional<double> cells_ap_m;    // [m] between the front and the back load cells' centres
    std::optional<double> cells_ml_m;    // [m] between the left and the right load cells' centres
    std::optional<double> imu_height_m;  // [m] the IMU above the ankle, as worn
    bool empty() const { return !cells_ap_m && !cells_ml_m && !imu_height_m; }
};

/// Applies the settings where the device declared nothing itself; says so in the metadata
/// (load_cells.geometry, imu.height_m and imu.height_source).
void applyDeviceSettings(Recording& rec, const DeviceSettings& s);

QJsonObject toJson(const DeviceSettings& s);
/// Reads one kind's settings; std::invalid_argument naming the key and the allowed range.
DeviceSettings deviceSettingsFromJson(const QJsonObject& o);

}  // namespace swaylab
