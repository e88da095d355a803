#pragma once
// Shared set-up of the dpm tests: 2.5 mm glass (2526 kg/m³, Deen et al.'s (2006) Table 1 particles)
// in a box, one material pair for particle–particle and particle–wall contacts.
#include <memory>

#include "dpm/dem_system.hpp"

namespace mlf::dpm::test {

inline Species glass(double d = 2.5e-3, double rho = 2526.0) { return Species{"glass", d, rho, 0}; }

struct ContactChoice {
    double k_n = 1e4, e_n = 0.9, friction = 0.0;
    double wall_friction = -1.0;  // < 0: same as friction
    double k_t_ratio = 2.0 / 7.0, eta_t_ratio = 0.5;
    ContactEnd end = ContactEnd::Overlap;
};

inline ContactTable glass_contacts(const std::vector<Species>& species, const ContactChoice& c) {
    MaterialPairParams p{c.k_n, c.e_n, c.k_t_ratio, c.eta_t_ratio, c.friction};
    MaterialPairParams w = p;
    if (c.wall_friction >= 0.0) w.friction = c.wall_friction;
    return ContactTable(species, {"glass"}, {{{"glass", "glass"}, p}, {{"glass", "wall"}, w}}, c.end);
}

inline std::unique_ptr<DemSystem> make_system(const ContactChoice& c, DemSettings s, double d = 2.5e-3) {
    std::vector<Species> species{glass(d)};
    auto table = glass_contacts(species, c);
    return std::make_unique<DemSystem>(species, std::move(table), s);
}

}  // namespace mlf::dpm::test
