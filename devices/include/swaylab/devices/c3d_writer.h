#pragma once
// A small C3D writer (Intel processor, float data, analog channels, type-2 or type-4 force platforms), used
// for the project's own fixtures and benchmarks and for exports to tools that read C3D.
#include <string>
#include <vector>

#include "swaylab/core/types.h"

namespace swaylab {

struct C3dWriteSpec {
    double point_rate_hz = 100;
    int analog_per_frame = 10;  // analog rate = point_rate × analog_per_frame
    std::vector<std::string> labels, units;
    std::vector<Series> analog;  // equal lengths, a multiple of analog_per_frame
    struct Plate {
        int channel[6];        // 1-based analog channels Fx Fy Fz Mx My Mz
        double corners[4][3];  // [mm], lab frame
        double origin[3];      // [mm], plate frame
        int type = 2;          // 2, or 4 with a FORCE_PLATFORM:CAL_MATRIX among `extra`
    };
    std::vector<Plate> plates;
    /// Further float parameters written as given (group created when new), e.g.
    /// FORCE_PLATFORM:CAL_MATRIX with dims {6, 6, plates}, column-major.
    struct Parameter {
        std::string group, name;
        std::vector<int> dims;
        std::vector<float> values;
    };
    std::vector<Parameter> extra;
};

/// The bytes of a C3D file; throws std::invalid_argument for inconsistent input.
std::string writeC3d(const C3dWriteSpec& spec);

}  // namespace swaylab
