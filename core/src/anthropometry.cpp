#include "swaylab/core/anthropometry.h"

#include <cmath>
#include <string>

#include "swaylab/core/errors.h"
#include "swaylab/core/quality.h"

namespace swaylab {

PendulumParams pendulumParams(Anthropometry model, double H, double m) {
    if (!(H >= 0.5 && H <= 2.5))
        throw AnalysisError(coded(quality_text::kHeightOutOfRange, {std::to_string(H)}));
    if (!(m >= 10 && m <= 300))
        throw AnalysisError(coded(quality_text::kMassOutOfRange, {std::to_string(m)}));
    PendulumParams p{model, H, m, 0, 0, 0};
    if (model == Anthropometry::Breniere) {
        p.d_m = 0.521 * H;
        p.j0_ap = m * (0.0533 * H * H + p.d_m * p.d_m);
        p.j0_ml = m * (0.0572 * H * H + p.d_m * p.d_m);
        return p;
    }
    // Winter 2009 Table 4.1 with the segment-length figure (heights as fractions of H):
    // ankle 0.039, knee 0.285, hip (greater trochanter) 0.530, glenohumeral 0.818.
    struct Seg {
        double massFrac, proximalH, distalH, comFromProximal, gyration;
        int count;
    };
    const Seg segs[] = {
        {0.0465, 0.285, 0.039, 0.433, 0.302, 2},  // leg (shank): knee → ankle
        {0.100, 0.530, 0.285, 0.433, 0.323, 2},   // thigh: trochanter → knee
        {0.678, 0.530, 0.818, 0.626, 0.496, 1},   // HAT: trochanter → glenohumeral
    };
    const double ankle = 0.039 * H;
    double mass = 0.0, moment = 0.0, inertia = 0.0;
    for (const auto& s : segs) {
        const double len = std::abs(s.distalH - s.proximalH) * H;
        const double dir = s.distalH > s.proximalH ? 1.0 : -1.0;  // COM towards the distal end
        const double z = s.proximalH * H + dir * s.comFromProximal * len - ankle;
        const double ms = s.massFrac * m * s.count;
        const double rg = s.gyration * len;
        mass += ms;
        moment += ms * z;
        inertia += ms * (rg * rg + z * z);
    }
    p.d_m = moment / mass;
    // k = m·g·d/J₀ must use the same mass that appears in J₀: scale J₀ to the whole body mass.
    p.j0_ap = inertia * (m / mass);
    p.j0_ml = p.j0_ap;
    return p;
}

}  // namespace swaylab
