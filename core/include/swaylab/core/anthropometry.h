#pragma once
// Inverted-pendulum parameters from height and mass (science.md §3).
#include "swaylab/core/conventions.h"

namespace swaylab {

inline constexpr double kGravity = 9.80665;  // standard gravity [m/s²]

struct PendulumParams {
    Anthropometry model;
    double height_m;  // H [m]
    double mass_kg;   // m [kg]
    double d_m;       // COM height above the ankle [m]
    double j0_ap;     // moment of inertia about the ankle, sagittal [kg·m²]
    double j0_ml;     // frontal [kg·m²]
    double k_ap() const { return mass_kg * kGravity * d_m / j0_ap; }  // [s⁻²]
    double k_ml() const { return mass_kg * kGravity * d_m / j0_ml; }  // [s⁻²]
};

/// Brenière Y (1996) Why we walk the way we do. J Motor Behav 28:291–298:
/// d = 0.521·H, J₀ = m·(0.0533·H² + d²) (ap) and m·(0.0572·H² + d²) (ml).
/// Winter DA (2009) Biomechanics and Motor Control of Human Movement, 4th ed., Table 4.1:
/// shanks, thighs and HAT summed above the ankle (segment lengths as fractions of H, masses as
/// fractions of m, radii of gyration about each segment's COM); the same table in both planes.
/// Throws AnalysisError when H or m is outside plausible limits (0.5–2.5 m, 10–300 kg).
PendulumParams pendulumParams(Anthropometry model, double height_m, double mass_kg);

/// Height of the whole-body COM used by the NeuroCom-style equilibrium score: 0.5527·H.
inline double equilibriumComHeight(double height_m) {
    return 0.5527 * height_m;
}

}  // namespace swaylab
