#include "dpm/cfd_dem.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "core/errors.hpp"

namespace mlf::dpm {

namespace {
double max_diameter(const std::vector<Species>& s) {
    double d = 0.0;
    for (const auto& sp : s) d = std::max(d, sp.diameter);
    return d;
}
int substeps_for(const ContactTable& contacts, const DemSettings& dem, double gas_dt) {
    const double target = dem.dt > 0.0 ? dem.dt : dem.dt_fraction * contacts.min_collision_time();
    return std::max(1, static_cast<int>(std::ceil(gas_dt / target - 1e-9)));
}
DemSettings with_dt(DemSettings dem, double dt) {
    dem.dt = dt;
    return dem;
}
}  // namespace

CfdDem::CfdDem(std::vector<Species> species, ContactTable contacts, DemSettings dem, grid::StaggeredGrid grid,
               grid::BoundaryConditions bc, GasSettings gas, CouplingSettings coupling, DragLaw drag)
    : gas_(grid, std::move(bc), gas),
      coupling_(grid, coupling, std::move(drag), max_diameter(species)),
      substeps_(substeps_for(contacts, dem, gas.dt)) {
    for (int a = 0; a < 3; ++a)
        if (std::fabs(grid.origin(a) - dem.box_lo[a]) > 1e-12 ||
            std::fabs(grid.origin(a) + grid.length(a) - dem.box_hi[a]) > 1e-9)
            throw InputError(fmt::format("dpm: the gas grid along axis {} spans [{}, {}] m but the particle box "
                                         "[{}, {}] m; they must coincide",
                                         a, grid.origin(a), grid.origin(a) + grid.length(a), dem.box_lo[a],
                                         dem.box_hi[a]));
    dem_ = std::make_unique<DemSystem>(std::move(species), std::move(contacts), with_dt(dem, gas.dt / substeps_));
    spdlog::info("dpm: gas dt {:.3g} s, DEM dt {:.3g} s ({} sub-steps, t_c,min {:.3g} s)", gas.dt, dem_->dt(),
                 substeps_, dem_->contacts().min_collision_time());
}

void CfdDem::initialise() {
    dem_->initialise();
    coupling_.map_porosity(dem_->particles(), gas_);
    gas_.eps_old = gas_.eps;
    gas_.apply_boundary_velocities(time_);
}

void CfdDem::step() {
    Particles& p = dem_->particles();
    coupling_.map_porosity(p, gas_);
    coupling_.assemble_drag(p, gas_);
    pressure_iterations_ += gas_.step(time_);
    coupling_.particle_forces(p, gas_);
    for (int s = 0; s < substeps_; ++s) dem_->step();
    ++gas_steps_;
    time_ += gas_.settings().dt;
    dem_->set_time(time_);
}

double CfdDem::pressure_drop() const {
    const auto& g = gas_.grid();
    auto row_mean = [&](int k) {
        double s = 0.0;
        for (int j = 0; j < g.n(1); ++j)
            for (int i = 0; i < g.n(0); ++i) s += gas_.p[g.cell(i, j, k)];
        return s / (g.n(0) * g.n(1));
    };
    const double p0 = g.n(2) > 1 ? row_mean(0) + 0.5 * (row_mean(0) - row_mean(1)) : row_mean(0);
    const double p_out = gas_.boundaries().face(2, 1).pressure;
    const double head = gas_.settings().density * -gas_.settings().gravity[2] * g.length(2);
    return p0 - p_out - head;
}

double CfdDem::bed_weight_per_area() const {
    const auto& p = dem_->particles();
    const auto& sp = dem_->species();
    const double g = -gas_.settings().gravity[2];
    double w = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double rho_s = sp[p.species[i]].density;
        w += (1.0 / p.inv_mass[i]) * (1.0 - gas_.settings().density / rho_s) * g;
    }
    const auto& gr = gas_.grid();
    return w / (gr.length(0) * gr.length(1));
}

double CfdDem::bed_height() const {
    const auto& p = dem_->particles();
    double s = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) s += p.z[i] - dem_->settings().box_lo[2];
    return p.size() ? 2.0 * s / static_cast<double>(p.size()) : 0.0;
}

}  // namespace mlf::dpm
