// The μ sweep of docs/validation/ktgf.md: fitted e_eff of frictional spheres from DEM homogeneous
// cooling against Jenkins & Zhang (2002) and Chialvo & Sundaresan (2013), one CSV row per (e, μ).
//
//   build/bench/ktgf/ktgf_friction_sweep --out docs/validation/ktgf_friction_sweep.csv
//   options: --e 0.9,0.97  --mu 0,0.05,0.1,0.2,0.3,0.5  --fractions 0.1,0.2  --particles 500
//            --seeds 3  --duration 1  --samples 40
// Columns: e_input, e_binary (head-on e of the integrator), mu, seeds, particles, e_eff (mean over
// seeds), e_eff_se (seed standard error), e_eff_fit_se (mean fit standard error), rms_rel_error,
// theta_rot_ratio (Θ_rot/Θ at the end), e_cs, e_jz (at e_binary), z_cs, z_jz ((e_eff − ref)/e_eff_se).
// Bad arguments: message and exit status 2.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/csv.hpp"
#include "core/errors.hpp"
#include "workflows/ktgf_friction_sweep.hpp"

namespace {
std::vector<double> list(const std::string& arg, const std::string& text) {
    std::vector<double> out;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        char* end = nullptr;
        const double v = std::strtod(item.c_str(), &end);
        if (item.empty() || *end != '\0') throw mlf::InputError(fmt::format("{}: '{}' is not a number", arg, item));
        out.push_back(v);
    }
    if (out.empty()) throw mlf::InputError(fmt::format("{}: empty list", arg));
    return out;
}
}  // namespace

int main(int argc, char** argv) {
    try {
        std::vector<double> es{0.9, 0.97}, mus{0.0, 0.05, 0.1, 0.2, 0.3, 0.5};
        mlf::FrictionSweepSettings s;
        std::string out;
        for (int i = 1; i < argc; ++i) {
            const std::string a = argv[i];
            if (i + 1 >= argc) throw mlf::InputError(fmt::format("{} needs a value", a));
            const std::string v = argv[++i];
            if (a == "--out") out = v;
            else if (a == "--e") es = list(a, v);
            else if (a == "--mu") mus = list(a, v);
            else if (a == "--fractions") s.fractions = list(a, v);
            else if (a == "--particles") s.particles = static_cast<int>(list(a, v).front());
            else if (a == "--seeds") s.seeds = static_cast<int>(list(a, v).front());
            else if (a == "--duration") s.duration = list(a, v).front();
            else if (a == "--samples") s.samples = static_cast<int>(list(a, v).front());
            else if (a == "--rotation-warmup") s.rotation_warmup = list(a, v).front();
            else if (a == "--skip") s.skip_samples = static_cast<int>(list(a, v).front());
            else throw mlf::InputError(fmt::format("unknown option '{}'", a));
        }
        if (out.empty()) throw mlf::InputError("--out FILE.csv is required");
        if (s.seeds < 1 || s.particles < 64) throw mlf::InputError("--seeds must be >= 1 and --particles >= 64");
        mlf::CsvTable t;
        t.columns = {"e_input", "e_binary", "mu", "seeds", "particles", "e_eff", "e_eff_se", "e_eff_fit_se",
                     "rms_rel_error", "theta_rot_ratio", "e_driven", "e_driven_se", "driven_rotation_ratio",
                     "e_cs", "e_jz", "z_cs", "z_jz", "z_driven_cs"};
        for (double e : es)
            for (double mu : mus) {
                const auto p = mlf::friction_sweep_point(e, mu, s);
                std::printf("e = %.3f (binary %.4f), mu = %.3f: e_eff = %.4f +- %.4f (fit se %.4f), driven %.4f +- %.4f, "
                            "CS %.4f, JZ %.4f, Theta_rot/Theta %.3f (driven %.3f)\n",
                            e, p.e_binary, mu, p.e_eff, p.e_eff_se, p.e_eff_fit_se, p.e_driven, p.e_driven_se, p.e_cs,
                            p.e_jz, p.theta_rot_ratio, p.driven_rotation_ratio);
                std::fflush(stdout);
                t.add_row({e, p.e_binary, mu, double(p.seeds), double(s.particles), p.e_eff, p.e_eff_se,
                           p.e_eff_fit_se, p.rms_rel_error, p.theta_rot_ratio, p.e_driven, p.e_driven_se,
                           p.driven_rotation_ratio, p.e_cs, p.e_jz, (p.e_eff - p.e_cs) / p.e_eff_se,
                           (p.e_eff - p.e_jz) / p.e_eff_se,
                           p.e_driven_se > 0 ? (p.e_driven - p.e_cs) / p.e_driven_se : 0.0});
            }
        mlf::write_csv(out, t);
        return 0;
    } catch (const mlf::InputError& e) {
        std::fprintf(stderr, "ktgf_friction_sweep: %s\n", e.what());
        return 2;
    } catch (const mlf::SolverError& e) {
        std::fprintf(stderr, "ktgf_friction_sweep: %s\n", e.what());
        return 3;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "ktgf_friction_sweep: %s\n", e.what());
        return 1;
    }
}
