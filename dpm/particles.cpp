#include "dpm/particles.hpp"

#include <algorithm>

#include "core/constants.hpp"

namespace mlf::dpm {

double Species::volume() const { return kPi * diameter * diameter * diameter / 6.0; }

namespace {
template <class V>
void permute_one(V& v, const std::vector<std::uint32_t>& order, V& scratch) {
    scratch.resize(v.size());
    for (std::size_t a = 0; a < order.size(); ++a) scratch[a] = v[order[a]];
    v.swap(scratch);
}
}  // namespace

void Particles::reserve(std::size_t n) {
    for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &wx, &wy, &wz, &fx, &fy, &fz, &tx, &ty, &tz, &ex, &ey, &ez, &radius,
                    &inv_mass, &inv_inertia})
        v->reserve(n);
    species.reserve(n);
    id.reserve(n);
}

std::size_t Particles::add(const Species& s, int species_index, double px, double py, double pz, double ux,
                           double uy, double uz) {
    x.push_back(px), y.push_back(py), z.push_back(pz);
    vx.push_back(ux), vy.push_back(uy), vz.push_back(uz);
    for (auto* v : {&wx, &wy, &wz, &fx, &fy, &fz, &tx, &ty, &tz, &ex, &ey, &ez}) v->push_back(0.0);
    radius.push_back(s.radius());
    inv_mass.push_back(1.0 / s.mass());
    inv_inertia.push_back(1.0 / s.inertia());
    species.push_back(species_index);
    id.push_back(static_cast<std::int64_t>(id.size()));
    return x.size() - 1;
}

void Particles::permute(const std::vector<std::uint32_t>& order) {
    std::vector<double> scratch;
    for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &wx, &wy, &wz, &fx, &fy, &fz, &tx, &ty, &tz, &ex, &ey, &ez, &radius,
                    &inv_mass, &inv_inertia})
        permute_one(*v, order, scratch);
    std::vector<std::int32_t> s32;
    permute_one(species, order, s32);
    std::vector<std::int64_t> s64;
    permute_one(id, order, s64);
}

void Particles::clear_forces() {
    for (auto* v : {&fx, &fy, &fz, &tx, &ty, &tz}) std::fill(v->begin(), v->end(), 0.0);
}

double kinetic_energy(const Particles& p) {
    double e = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        e += 0.5 / p.inv_mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]);
        e += 0.5 / p.inv_inertia[i] * (p.wx[i] * p.wx[i] + p.wy[i] * p.wy[i] + p.wz[i] * p.wz[i]);
    }
    return e;
}

double momentum(const Particles& p, int axis) {
    const auto& v = axis == 0 ? p.vx : (axis == 1 ? p.vy : p.vz);
    double m = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) m += v[i] / p.inv_mass[i];
    return m;
}

}  // namespace mlf::dpm
