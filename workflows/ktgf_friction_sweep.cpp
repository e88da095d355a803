#include "workflows/ktgf_friction_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include "closures/ktgf/effective_restitution.hpp"
#include "dpm/granular_scenes.hpp"
#include "fitting/ktgf_fit.hpp"

namespace mlf {

FrictionSweepPoint friction_sweep_point(double e_input, double mu, const FrictionSweepSettings& s) {
    dpm::GranularMaterial m;
    m.e_n = e_input;
    m.friction = mu;
    FrictionSweepPoint r;
    r.e_input = e_input;
    r.mu = mu;
    r.seeds = s.seeds;
    dpm::CoolingSettings c0;
    r.e_binary = dpm::binary_restitution(m, std::sqrt(3.0 * c0.theta0));
    std::vector<double> e_fit, e_drv;
    double rot = 0;
    int rot_n = 0;
    for (int seed = 1; seed <= s.seeds; ++seed) {
        std::vector<fitting::CoolingCurve> curves;
        double drv = 0;
        for (double phi : s.fractions) {
            dpm::CoolingSettings c;
            c.solid_fraction = phi;
            c.particles = s.particles;
            c.duration = s.duration;
            c.samples = s.samples;
            c.seed = static_cast<std::uint64_t>(seed);
            c.rotation_warmup_collisions = s.rotation_warmup;
            const dpm::CoolingResult cr = dpm::run_cooling(m, c);
            fitting::CoolingCurve curve{phi, m.diameter, {}, {}};
            for (std::size_t k = static_cast<std::size_t>(s.skip_samples); k < cr.t.size(); ++k) {
                curve.t.push_back(cr.t[k] - cr.t[s.skip_samples]);
                curve.theta.push_back(cr.theta[k]);
            }
            curves.push_back(curve);
            rot += cr.theta_rot.back() / cr.theta.back();
            drv += cr.driven_restitution / s.fractions.size();
            r.driven_rotation_ratio += cr.driven_rotation_ratio / (s.fractions.size() * s.seeds);
            ++rot_n;
        }
        const fitting::RestitutionFitResult f = fitting::fit_restitution(curves, std::min(0.95, e_input));
        e_fit.push_back(f.e);
        e_drv.push_back(drv);
        r.e_eff_fit_se += f.e_se / s.seeds;
        r.rms_rel_error += f.rms_rel_error / s.seeds;
    }
    auto mean_se = [](const std::vector<double>& x, double fallback) {
        double mean = 0, var = 0;
        for (double v : x) mean += v / x.size();
        for (double v : x) var += (v - mean) * (v - mean);
        return std::pair{mean, x.size() > 1 ? std::sqrt(var / (x.size() - 1) / x.size()) : fallback};
    };
    std::tie(r.e_eff, r.e_eff_se) = mean_se(e_fit, r.e_eff_fit_se);
    std::tie(r.e_driven, r.e_driven_se) = mean_se(e_drv, 0.0);
    r.theta_rot_ratio = rot / rot_n;
    r.e_cs = ktgf::effective_restitution_chialvo_sundaresan(r.e_binary, mu);
    r.e_jz = ktgf::effective_restitution_jenkins_zhang(r.e_binary, mu);
    return r;
}

}  // namespace mlf
