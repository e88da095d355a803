#pragma once
// Small CFD-DEM set-ups for the coupling tests: a box whose gas grid coincides with the particle
// box, an inlet at the bottom (uniform superficial velocity), a pressure outlet at the top and
// free-slip or no-slip side walls.
#include <memory>

#include "dem_fixture.hpp"
#include "dpm/cfd_dem.hpp"

namespace mlf::dpm::test {

struct CfdChoice {
    std::array<double, 3> box{0.04, 0.01, 0.15};
    std::array<int, 3> cells{4, 1, 15};
    double inlet_velocity = 0.0;
    bool inlet = true;
    grid::BoundaryKind side_walls = grid::BoundaryKind::FreeSlipWall;
    std::string drag = "ergun";
    double diameter = 2.5e-3, density = 2526.0;
    double gas_dt = 1e-4;
    double dt_fraction = 0.05;
    ContactChoice contact{};
};

inline std::unique_ptr<CfdDem> make_cfd(const CfdChoice& c) {
    std::vector<Species> species{Species{"glass", c.diameter, c.density, 0}};
    DemSettings dem;
    dem.box_lo = {0, 0, 0};
    dem.box_hi = c.box;
    dem.dt_fraction = c.dt_fraction;
    dem.threads = 1;
    grid::StaggeredGrid g(c.cells, {c.box[0] / c.cells[0], c.box[1] / c.cells[1], c.box[2] / c.cells[2]});
    grid::BoundaryConditions bc;
    for (int a = 0; a < 2; ++a)
        for (int s = 0; s < 2; ++s) bc.face(a, s).kind = c.side_walls;
    if (c.inlet) {
        bc.face(2, 0).kind = grid::BoundaryKind::Inlet;
        bc.face(2, 0).background_velocity = c.inlet_velocity;
    }
    bc.face(2, 1).kind = grid::BoundaryKind::PressureOutlet;
    GasSettings gas;
    gas.dt = c.gas_dt;
    auto table = glass_contacts(species, c.contact);
    return std::make_unique<CfdDem>(species, std::move(table), dem, g, bc, gas, CouplingSettings{},
                                    make_drag_law(c.drag));
}

}  // namespace mlf::dpm::test
