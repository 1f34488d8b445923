#include "swaylab/devices/device_settings.h"

#include <QJsonValue>
#include <stdexcept>
#include <string>

namespace swaylab {

namespace {
constexpr const char* kDeclared = "from the device's header";

std::optional<double> metres(const QJsonObject& o, const char* key, double lo, double hi) {
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined() || v.isNull()) return std::nullopt;
    if (!v.isDouble() || !(v.toDouble() > lo && v.toDouble() <= hi))
        throw std::invalid_argument(std::string(key) + ": expected a number of metres in (" +
                                    std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v.toDouble();
}
}  // namespace

void applyDeviceSettings(Recording& rec, const DeviceSettings& s) {
    if (rec.load_cells && (s.cells_ap_m || s.cells_ml_m)) {
        const auto g = rec.metadata.find("load_cells.geometry");
        if (g == rec.metadata.end() || g->second != kDeclared) {
            if (s.cells_ap_m) rec.load_cells->length_ap = *s.cells_ap_m;
            if (s.cells_ml_m) rec.load_cells->width_ml = *s.cells_ml_m;
            rec.metadata["load_cells.geometry"] = "from the device settings";
        }
    }
    if (rec.imu && s.imu_height_m && !rec.metadata.count("imu.height_m")) {
        rec.metadata["imu.height_m"] = std::to_string(*s.imu_height_m);
        rec.metadata["imu.height_source"] = "the device settings";
    }
}

QJsonObject toJson(const DeviceSettings& s) {
    QJsonObject o;
    if (s.cells_ap_m) o["cells_ap_m"] = *s.cells_ap_m;
    if (s.cells_ml_m) o["cells_ml_m"] = *s.cells_ml_m;
    if (s.imu_height_m) o["imu_height_m"] = *s.imu_height_m;
    return o;
}

DeviceSettings deviceSettingsFromJson(const QJsonObject& o) {
    for (auto it = o.begin(); it != o.end(); ++it)
        if (it.key() != "cells_ap_m" && it.key() != "cells_ml_m" && it.key() != "imu_height_m")
            throw std::invalid_argument(it.key().toStdString() +
                                        ": unknown (known: cells_ap_m, cells_ml_m, imu_height_m)");
    DeviceSettings s;
    s.cells_ap_m = metres(o, "cells_ap_m", 0.0, 2.0);
    s.cells_ml_m = metres(o, "cells_ml_m", 0.0, 2.0);
    s.imu_height_m = metres(o, "imu_height_m", 0.1, 2.5);
    return s;
}

}  // namespace swaylab
