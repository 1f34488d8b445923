#pragma once
// Every measure SwayLab computes, declared once: its name, SI unit, label, where its formula comes
// from and its domain. The measure code takes units from here, the CLI lists it (`swaylab-cli
// measures`), the review and the report take labels and grouping from it. A new measure is one
// entry here, its computation and its test.
//
// Measure ids (the swaylab-cli contract): <signal>.<name>[.<axis>], signal cop, com, com_<method>
// (the sway family), imu, or los.<direction> (the limits-of-stability family); axis ap or ml, none
// for a resultant or two-dimensional measure.
#include <string>
#include <string_view>
#include <vector>

#include "swaylab/core/text.h"

namespace swaylab {

enum class MeasureFamily { Sway, Imu, Los };

/// Which forms a measure has: per axis (ap, ml) and/or without an axis (resultant, 2-D).
enum MeasureAxes : unsigned { kPerAxis = 1, kNoAxis = 2, kBoth = 3 };

struct MeasureInfo {
    MeasureFamily family;
    const char* name;       // the id's name part, e.g. "mean_velocity"
    const char* unit;       // SI unit text: "m", "m^2", "m/s", "Hz", "s", "rad", "%", "1"
    const char* label;      // English label (translated by the GUI, context "Measures")
    const char* domain;     // "time", "area", "frequency", "diffusion", "clinical", "imu", "los"
    const char* citation;   // the paper the formula comes from
    unsigned axes;          // MeasureAxes
    bool cop_only = false;  // a sway measure of the COP alone (not of the COM estimates)
};

/// The whole catalog, in display order.
const std::vector<MeasureInfo>& measureCatalog();
/// The entry of a measure id ("com_zero_point.rms.ap", "los.forward.reaction_time"); nullptr when
/// the id names no catalogued measure.
const MeasureInfo* measureInfo(std::string_view id);
/// The entries of one family and domain, in catalog order.
std::vector<const MeasureInfo*> measuresOf(MeasureFamily family, std::string_view domain);
/// The SI unit of a measure id; "" when it is not catalogued.
std::string measureUnit(std::string_view id);

/// The parts of a measure id: "com_zero_point.rms.ap" → signal "com_zero_point", name "rms",
/// axis "ap"; "los.forward.reaction_time" → signal "los", direction "forward", name
/// "reaction_time".
struct MeasureId {
    std::string signal, direction, name, axis;
};
MeasureId parseMeasureId(std::string_view id);

}  // namespace swaylab
