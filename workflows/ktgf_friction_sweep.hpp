#pragma once
// Effective restitution of frictional spheres measured by the DEM: homogeneous cooling scenes
// (dpm/granular_scenes.hpp) with the Coulomb contact model at friction μ, fitted with Haff's law
// (fitting/ktgf_fit.hpp, fit_restitution) exactly as the "ktgf" stage does, repeated over seeds.
// The reference values are Jenkins & Zhang (2002) and Chialvo & Sundaresan (2013)
// (closures/ktgf/effective_restitution.hpp), evaluated at the binary-collision e of the integrator
// (the normal restitution the spheres actually have) and at the input e.
#include <cstdint>
#include <vector>

namespace mlf {

struct FrictionSweepSettings {
    std::vector<double> fractions{0.1, 0.2};  // cooling scenes fitted together
    int particles = 500;
    int seeds = 3;                            // seeds 1..seeds
    double duration = 1.0;                    // Haff times of the input e
    int samples = 40;
    int skip_samples = 0;                     // leading samples left out of the fit
    double rotation_warmup = 20;              // dpm::CoolingSettings::rotation_warmup_collisions
};

struct FrictionSweepPoint {
    double e_input = 0, e_binary = 0, mu = 0;
    int seeds = 0;
    double e_eff = 0;          // mean over seeds of the fitted e_eff
    double e_eff_se = 0;       // standard error of that mean (seed spread / √seeds)
    double e_eff_fit_se = 0;   // mean of the fit's own standard error
    double rms_rel_error = 0;  // mean over seeds of the Haff fit's rms relative residual
    double theta_rot_ratio = 0;  // Θ_rot/Θ at the end of cooling, mean over seeds and fractions
    // Effective e of the driven balance before cooling (dpm::CoolingResult::driven_restitution):
    // mean over seeds and fractions, standard error from the spread of the seeds' means; Θ_rot/Θ.
    double e_driven = 0, e_driven_se = 0, driven_rotation_ratio = 0;
    double e_cs = 0, e_jz = 0;   // references at e_binary
};

FrictionSweepPoint friction_sweep_point(double e_input, double mu, const FrictionSweepSettings& s);

}  // namespace mlf
