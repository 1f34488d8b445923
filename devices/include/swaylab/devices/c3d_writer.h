#pragma once
// A small C3D writer (Intel processor, float data, analog channels and type-2 force platforms), used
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
    };
    std::vector<Plate> plates;  // type 2
};

/// The bytes of a C3D file; throws std::invalid_argument for inconsistent input.
std::string writeC3d(const C3dWriteSpec& spec);

}  // namespace swaylab
