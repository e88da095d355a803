#pragma once
// Effective restitution coefficient of frictional spheres: the normal restitution e_eff with
// which the frictionless kinetic theory reproduces the translational energy loss of spheres of
// normal restitution e and Coulomb friction μ.
//
//   Jenkins & Zhang (2002, Phys. Fluids 14, 1228), nearly elastic, slightly frictional spheres:
//     e_eff = e − (π/2) μ + (9/2) μ²
//     (their expansion for small 1 − e and small μ; it has a minimum at μ = π/18 ≈ 0.17 and rises
//     again beyond, so it is not used for μ ≳ 0.2).
//   Chialvo & Sundaresan (2013, Phys. Fluids 25, 070603), fitted to DEM simple shear over
//   0 ≤ μ ≤ 1 with the Jenkins–Zhang small-μ slope:
//     e_eff = e − (3/2) μ exp(−3μ)
//     (its expansion −(3/2)μ + (9/2)μ² + O(μ³) matches Jenkins–Zhang to the second order with 3/2
//     for π/2; its minimum is e − ½exp(−1) ≈ e − 0.18 at μ = 1/3).
// Convention: e and e_eff are normal restitution coefficients in (0, 1]; μ ≥ 0.
#include <cmath>

namespace mlf::ktgf {

inline double effective_restitution_jenkins_zhang(double e, double mu) {
    return e - 0.5 * 3.14159265358979323846 * mu + 4.5 * mu * mu;
}

inline double effective_restitution_chialvo_sundaresan(double e, double mu) {
    return e - 1.5 * mu * std::exp(-3.0 * mu);
}

}  // namespace mlf::ktgf
