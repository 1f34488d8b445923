#pragma once
// Human names of measure ids and their display units (SI inside; mm or cm on screen and in reports).
#include <QString>
#include <string>

namespace swaylab {

struct DisplayValue {
    double value = 0;
    QString unit;
};

/// "cop.mean_velocity.ap" → "COP mean velocity (AP)".
QString measureName(const std::string& id);
/// SI value and unit → display value and unit: lengths in mm or cm (`cm`), areas in mm² or cm²,
/// velocities in mm/s or cm/s; angles in degrees; others unchanged.
DisplayValue displayValue(double si, const std::string& unit, bool cm);

}  // namespace swaylab
