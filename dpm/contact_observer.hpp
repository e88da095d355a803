#pragma once
// Optional measurements of the contacts, accumulated by the pair and wall loops of the DEM engine
// (dpm/dem_system.hpp) when DemSystem::measure_contacts(true); otherwise the loops are compiled
// with NoContactObserver and contain none of this.
//
//   virial      W = Σ_pairs r_ab ⊗ f_b←a of the last force evaluation (r_ab = x_b − x_a through
//               the periodic image, f_b←a the force of a on b): W/V is the contact stress,
//               positive in compression; particle–wall forces are not in it
//   dissipated  energy taken out per step by the normal dashpot, (F_n − F_n,elastic) v_n Δt; by the
//               tangential dashpot and sliding, −F_t·v_t Δt − Δ(½ k_t ξ²) (dpm/contact/
//               tangential_coulomb.hpp, plus the spring energy a separating pair drops); by
//               rolling resistance, −M_r·ω_rel Δt — pairs and walls, cumulative
//   collisions  contacts begun: a pair overlapping now that did not one step earlier (the earlier
//               separation from the half-step velocities that made the drift), cumulative
#include <array>

namespace mlf::dpm {

struct ContactMeasurements {
    std::array<double, 9> virial{};  // J, row-major
    double dissipated_normal = 0, dissipated_tangential = 0, dissipated_rolling = 0;  // J
    long collisions = 0;
    double dissipated() const { return dissipated_normal + dissipated_tangential + dissipated_rolling; }
};

struct NoContactObserver {
    static constexpr bool active = false;
    void merge(const NoContactObserver&) {}
};

struct ContactObserver {
    static constexpr bool active = true;
    double w[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    double normal = 0, tangential = 0, rolling = 0;
    long begun = 0;
    void merge(const ContactObserver& o) {
        for (int k = 0; k < 9; ++k) w[k] += o.w[k];
        normal += o.normal, tangential += o.tangential, rolling += o.rolling;
        begun += o.begun;
    }
};

}  // namespace mlf::dpm
