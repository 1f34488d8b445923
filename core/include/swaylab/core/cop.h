#pragma once
// Centre of pressure (science.md §2).
#include <cstdint>

#include "swaylab/core/types.h"

namespace swaylab {

/// COP in the plate's (or the common) frame [m], the free moment [N·m] and a validity mask.
struct CopSeries {
    Series ap, ml;  // [m]
    Series tz;      // [N·m] free moment about the vertical through the COP (empty for load cells)
    Series fz;      // [N] vertical load used (sum for two plates / four cells)
    std::vector<std::uint8_t> valid;  // 1 where |Fz| >= threshold and all inputs finite
    std::size_t invalidCount() const;
};

/// Six-component plate: transfers the moments from the transducer origin to the surface,
/// M' = M + F × r with r = surface − origin (C3D ORIGIN semantics), then
/// COP_ap = −M'_ml / F_z, COP_ml = M'_ap / F_z, T_z = M'_z − (COP_ap·F_ml − COP_ml·F_ap)
/// (plate frame x = ap, y = ml, z = down; forces applied by the subject). Samples with
/// |F_z| < fzThreshold [N] are masked: COP holds the last valid value and valid = 0.
/// The COP is reported relative to the plate centre plus geometry.centre_ap/ml.
CopSeries copFromSixAxis(const SixAxis& s, const PlateGeometry& g, double fzThreshold);

/// Four load cells: COP_ml = (W/2)·((TR+BR) − (TL+BL))/Σ, COP_ap = (L/2)·((TL+TR) − (BL+BR))/Σ.
CopSeries copFromLoadCells(const LoadCells& c, double fzThreshold);

/// Left and right load of four cells [N] (left/right weight distribution).
struct LoadDistribution {
    Series left, right;         // [N]
    double mean_left_fraction;  // mean of left/(left+right) over valid samples
};
LoadDistribution loadDistribution(const LoadCells& c);

/// Net COP of several plates in the common frame: Σ(COP_i·Fz_i)/ΣFz_i; valid where ΣFz >= threshold.
CopSeries netCop(const std::vector<CopSeries>& plates, double fzThreshold);

}  // namespace swaylab
