#pragma once
// C3D reader written from the C3D specification (c3d.org, "The C3D File Format User Guide"):
// header, parameter section and analog data; Intel, DEC and SGI processor formats; integer and
// float data. Analog value = (raw − OFFSET)·SCALE·GEN_SCALE. Force platforms of types 1–4 with
// CAL_MATRIX (type 4), the Kistler 8-channel layout and COP-correction polynomial FPCOPPOLY
// (type 3), the ORIGIN sign convention (normalised so the transducer lies below the surface) and
// the CORNERS mapped to lab-frame axes.
#include <map>
#include <string>
#include <vector>

#include "swaylab/devices/reader.h"

namespace swaylab {

struct C3dParameter {
    int type = 0;  // -1 char, 1 byte, 2 int16, 4 float
    std::vector<int> dims;
    std::vector<double> numbers;       // numeric values (column-major as stored)
    std::vector<std::string> strings;  // char parameters: one string per column of dims[0] chars
};

struct C3dPlate {
    int type = 0;
    // Lab frame, SI units, one value per analog sample.
    Series fx, fy, fz;        // force as stored by the plate [N]
    Series mx, my, mz;        // moment about the plate's surface centre [N·m]
    Series copx, copy, copz;  // centre of pressure [m]; NaN where |Fz| < threshold
    Series tz;                // free moment about the plate normal [N·m]; NaN where |Fz| < threshold
    Series tzx, tzy, tzz;     // the free-moment vector M' + F × COP in the lab frame [N·m]
    double corners[4][3];     // [m]
    double centre[3];         // mean of the corners [m]
    double axes[3][3];        // plate axes x, y, z as unit vectors in the lab frame
    double cal[6]
              [6];  // calibration matrix applied to (Fx Fy Fz Mx My Mz): CAL_MATRIX for type 4, else identity
};

struct C3dFile {
    std::string processor;  // intel, dec, sgi
    bool floatData = false;
    double pointRate = 0, analogRate = 0;
    std::size_t frames = 0, points = 0, analogChannels = 0, analogPerFrame = 0;
    std::size_t declaredFrames = 0;  // the header's count when the data section is shorter (else 0)
    std::map<std::string, C3dParameter> parameters;  // "GROUP:NAME"
    std::vector<std::string> analogLabels;
    std::vector<Series> analog;  // scaled analog channels
    std::vector<C3dPlate> plates;
    const C3dParameter* param(const std::string& groupColonName) const;
};

/// Parses a C3D file already in memory; throws ReadError naming `name` and the byte offset.
/// fzThreshold [N]: COP cells are NaN below it.
C3dFile parseC3d(const std::string& bytes, const std::string& name, double fzThreshold = 20.0);

/// Reads a C3D file into a Recording: plates converted to the internal frame (ap = lab axis
/// `apAxis` projected on the plate, up from the plate normal, force applied by the subject), net
/// COP of all loaded plates, and the lab-frame per-plate quantities as extra channels
/// fp<i>_fx … fp<i>_tz (the convert contract).
Recording readC3d(const std::string& path, const ReadOptions& opt);

}  // namespace swaylab
