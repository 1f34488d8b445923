#pragma once
// Centre-of-mass estimators (science.md §4). All return COM in the COP frame [m] with a flag
// for each sample in the unreliable edge regions.
#include <cstdint>
#include <string>

#include "swaylab/core/types.h"

namespace swaylab {

struct ComEstimate {
    std::string method;              // the --com-method id
    Series ap, ml;                   // [m]
    std::vector<std::uint8_t> edge;  // 1 = unreliable (edge transient, extrapolated)
    std::size_t edgeCount() const;
};

/// Pendulum filter X_COM = k/(k+ω²)·X_COP (Winter et al. 1998; Lafond et al. 2004). `useFft`
/// selects the FFT form with odd padding; otherwise the exact O(N) two-sided recursion.
/// Edges: 3/√k seconds at each end.
ComEstimate comIpFilter(const Series& copAp, const Series& copMl, double fs, double kAp, double kMl,
                        bool useFft = false);

/// Gravity-line projection (Zatsiorsky & King 1998; King & Zatsiorsky 1997): where the horizontal
/// ground reaction crosses zero, COM = COP; between crossings, F/m is integrated twice with those two
/// boundary values. grfAp/grfMl are the horizontal ground-reaction forces *on the body* [N].
/// Before the first and after the last crossing the neighbouring segment is extended (flagged).
ComEstimate comZeroPoint(const Series& copAp, const Series& copMl, const Series& grfAp, const Series& grfMl,
                         double mass, double fs);

/// Instantaneous relation x_COM = x_COP + F/(m·k), then a zero-phase low-pass at lowpassHz.
ComEstimate comInstantaneous(const Series& copAp, const Series& copMl, const Series& grfAp,
                             const Series& grfMl, double mass, double kAp, double kMl, double fs,
                             double lowpassHz = 1.0);

/// Zero-phase Butterworth low-pass of COP (Caron et al. 1997), effective cut-off fc [Hz].
ComEstimate comLowpass(const Series& copAp, const Series& copMl, double fs, double fc);

/// From the trunk-IMU sway angle: x_COM = d·θ [m], θ [rad], resampled to n samples at fs. The IMU's
/// first sample lies `lead_s` [s] after the first of the n (an IMU started later than the plate);
/// samples the IMU does not cover hold its nearest value and are marked as edges.
ComEstimate comFromImu(const Series& thetaAp, const Series& thetaMl, double imuFs, double d, double fs,
                       std::size_t n, double copMeanAp, double copMeanMl, double lead_s = 0.0);

}  // namespace swaylab
