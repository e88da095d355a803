#include "lbm/collision.hpp"

#include <fmt/format.h>

namespace mlf::lbm {

namespace {
void check_tau(double tau) {
    if (!(tau > 0.5))
        throw InputError(fmt::format("relaxation time tau = {} must exceed 1/2 (nu = (tau - 1/2)/3 > 0)", tau));
}

CollisionRegistry register_builtin_collisions() {
    CollisionRegistry r("collision operator");
    r.add({"trt", "two-relaxation-time, magic parameter Lambda (default 3/16), Guo forcing",
           "lattice units, nu = (tau-1/2)/3", "tau > 1/2, Mach << 1; wall position independent of tau",
           "Ginzburg, Verhaeghe & d'Humieres 2008, Commun. Comput. Phys. 3:427"},
          [](const CollisionParams& p) -> CollisionModel {
              check_tau(p.tau);
              if (!(p.lambda > 0))
                  throw InputError(fmt::format("TRT magic parameter Lambda = {} must be positive", p.lambda));
              return Trt(p.tau, p.lambda);
          });
    r.add({"bgk", "single-relaxation-time BGK, Guo forcing", "lattice units, nu = (tau-1/2)/3",
           "tau > 1/2 (unstable as tau -> 1/2), Mach << 1; wall position drifts with tau",
           "Bhatnagar, Gross & Krook 1954, Phys. Rev. 94:511; Qian et al. 1992, EPL 17:479"},
          [](const CollisionParams& p) -> CollisionModel {
              check_tau(p.tau);
              return Bgk(p.tau);
          });
    r.add({"mrt", "D3Q19 multiple-relaxation-time, Gram-Schmidt moments, Guo forcing in moment space",
           "lattice units, nu = (tau-1/2)/3", "tau > 1/2, Mach << 1",
           "d'Humieres, Ginzburg, Krafczyk, Lallemand & Luo 2002, Phil. Trans. R. Soc. A 360:437"},
          [](const CollisionParams& p) -> CollisionModel {
              check_tau(p.tau);
              return Mrt(p.tau);
          });
    return r;
}
}  // namespace

const CollisionRegistry& collision_registry() {
    static const CollisionRegistry r = register_builtin_collisions();
    return r;
}

CollisionModel make_collision(const std::string& name, const CollisionParams& params) {
    return collision_registry().create(name, params);
}

double relaxation_time(const CollisionModel& model) {
    return std::visit([](const auto& m) { return m.tau; }, model);
}

std::string collision_name(const CollisionModel& model) {
    static const char* names[] = {"trt", "bgk", "mrt"};
    return names[model.index()];
}

}  // namespace mlf::lbm
