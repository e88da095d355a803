#pragma once
// Collision operators chosen by name (docs/design.md §2): the registry maps "trt", "bgk", "mrt" to a
// CollisionModel, a std::variant of the concrete operators; the solver resolves it once with
// std::visit and instantiates its sweep for the concrete type (no virtual call per cell).
#include <string>
#include <variant>

#include "core/registry.hpp"
#include "lbm/collision_bgk.hpp"
#include "lbm/collision_mrt.hpp"
#include "lbm/collision_trt.hpp"

namespace mlf::lbm {

using CollisionModel = std::variant<Trt, Bgk, Mrt>;

struct CollisionParams {
    double tau = 1.0;
    double lambda = 3.0 / 16.0;  // TRT magic parameter (Ginzburg et al. 2008)
};

using CollisionRegistry = Registry<CollisionModel, const CollisionParams&>;

const CollisionRegistry& collision_registry();
CollisionModel make_collision(const std::string& name, const CollisionParams& params);
double relaxation_time(const CollisionModel& model);
std::string collision_name(const CollisionModel& model);

}  // namespace mlf::lbm
