#include "dpm/contact_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "core/strings.hpp"
#include "dpm/contact/families.hpp"

namespace mlf::dpm {

const EnumNames<ContactEnd>& contact_end_names() {
    static const EnumNames<ContactEnd> names{{"overlap", ContactEnd::Overlap}, {"force", ContactEnd::Force}};
    return names;
}

ContactEnd contact_end_from_string(const std::string& name) { return value_of(contact_end_names(), name, "contact_end"); }

std::string to_string(ContactEnd end) { return name_of(contact_end_names(), end); }

namespace {
// Schwager & Pöschel: the force-based duration in units of 1/ω₀, for x = β/ω₀ < 1/√2.
double force_end_duration(double x) {
    const double s = std::sqrt(1.0 - x * x);  // ω/ω₀
    // arctan(2βω/(ω²−β²)) continued through ω = β by atan2.
    return (kPi - std::atan2(2.0 * x * s, 1.0 - 2.0 * x * x)) / s;
}
double force_end_restitution(double x) { return std::exp(-x * force_end_duration(x)); }
const double kForceEndMinRestitution = std::exp(-kPi / 2.0);
}  // namespace

double damping_from_restitution(double k_n, double m_eff, double e, ContactEnd end) {
    if (!(e > 0.0) || e > 1.0) throw InputError(fmt::format("restitution e_n = {} must lie in (0, 1]", e));
    if (e == 1.0) return 0.0;
    const double omega0 = std::sqrt(k_n / m_eff);
    if (end == ContactEnd::Overlap) {
        const double l = std::log(e);
        return 2.0 * std::sqrt(k_n * m_eff) * std::fabs(l) / std::sqrt(kPi * kPi + l * l);
    }
    if (e <= kForceEndMinRestitution * 1.0001)
        throw InputError(fmt::format("restitution e_n = {} is below {:.4f}, the smallest the force-based contact end "
                                     "(Schwager & Pöschel 2007) reaches for beta < omega0/sqrt(2); use "
                                     "contact_end = \"overlap\"", e, kForceEndMinRestitution));
    // e(x) decreases monotonically on (0, 1/√2): bisection to round-off.
    double lo = 0.0, hi = 1.0 / std::sqrt(2.0);
    for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        (force_end_restitution(mid) > e ? lo : hi) = mid;
    }
    return 2.0 * m_eff * omega0 * 0.5 * (lo + hi);
}

double collision_time(double k_n, double m_eff, double eta_n, ContactEnd end) {
    const double omega0 = std::sqrt(k_n / m_eff);
    const double beta = eta_n / (2.0 * m_eff);
    if (end == ContactEnd::Overlap) return kPi / std::sqrt(omega0 * omega0 - beta * beta);
    return force_end_duration(beta / omega0) / omega0;
}

double restitution_from_damping(double k_n, double m_eff, double eta_n, ContactEnd end) {
    const double beta = eta_n / (2.0 * m_eff);
    return std::exp(-beta * collision_time(k_n, m_eff, eta_n, end));
}

namespace {
ContactCoefficients make_coefficients(const MaterialPairParams& p, double m_eff, double r_eff,
                                      const ContactModelChoice& model, const ContactFamilies& f) {
    ContactCoefficients c;
    c.m_eff = m_eff;
    c.r_eff = r_eff;
    c.mu = p.friction;
    c.mu_r = p.rolling_friction;
    c.eta_t_ratio = p.eta_t_ratio;
    if (f.cohesion == CohesionKind::VanDerWaals) {
        c.vdw_ar6 = p.hamaker * r_eff / 6.0;
        c.vdw_s_min = model.vdw_min_separation;
        c.vdw_s_cut = model.vdw_cutoff;
    }
    if (f.normal == NormalKind::Linear) {
        c.k_n = p.k_n;
        c.eta_n = damping_from_restitution(p.k_n, m_eff, p.e_n, model.end);
        c.k_t = p.k_t_ratio * p.k_n;
        c.eta_t = p.eta_t_ratio * c.eta_n;
        c.t_c = collision_time(p.k_n, m_eff, c.eta_n, model.end);
        return c;
    }
    const double E = p.youngs_modulus, nu = p.poisson_ratio;
    const double e_star = E / (2.0 * (1.0 - nu * nu));
    const double g_star = E / (4.0 * (2.0 - nu) * (1.0 + nu));
    c.hertz_k = 4.0 / 3.0 * e_star * std::sqrt(r_eff);
    c.mindlin_k = 8.0 * g_star * std::sqrt(r_eff);
    const bool clip = model.end == ContactEnd::Force;
    const double alpha = hertz_damping_for_restitution(p.e_n, clip);
    c.hertz_damping = alpha * std::sqrt(m_eff * c.hertz_k);
    const double v = model.impact_speed;
    const double x_s = std::pow(m_eff * v * v / c.hertz_k, 0.4);
    c.t_c = hertz_collision(alpha, clip).duration * x_s / v;
    // Linear-equivalent stiffness at the characteristic overlap (k_n for messages and tests).
    c.k_n = 1.5 * c.hertz_k * std::sqrt(x_s);
    return c;
}
}  // namespace

ContactTable::ContactTable(const std::vector<Species>& species, const std::vector<std::string>& materials,
                           const std::vector<std::pair<std::pair<std::string, std::string>, MaterialPairParams>>& pairs,
                           ContactEnd end)
    : ContactTable(species, materials, pairs, ContactModelChoice{ContactModelNames{}, end, 1.0}) {}

ContactTable::ContactTable(const std::vector<Species>& species, const std::vector<std::string>& materials,
                           const std::vector<std::pair<std::pair<std::string, std::string>, MaterialPairParams>>& pairs,
                           const ContactModelChoice& model)
    : ns_(static_cast<int>(species.size())),
      choice_(model),
      families_(resolve_contact_families(model.names, model.end == ContactEnd::Force)) {
    auto find = [&](const std::string& a, const std::string& b) -> const MaterialPairParams& {
        for (const auto& [names, params] : pairs)
            if ((names.first == a && names.second == b) || (names.first == b && names.second == a)) return params;
        throw InputError(fmt::format("contact parameters for the material pair ({}, {}) are missing", a, b));
    };
    const bool hertz = families_.normal == NormalKind::Hertz;
    if (hertz && !(model.impact_speed > 0.0))
        throw InputError(fmt::format("contact: impact_speed = {} m/s must be positive (it sets the Hertz collision time)",
                                     model.impact_speed));
    if (families_.cohesion == CohesionKind::VanDerWaals &&
        (!(model.vdw_min_separation > 0.0) || !(model.vdw_cutoff > model.vdw_min_separation)))
        throw InputError(fmt::format("contact: cohesion \"van_der_waals\" needs 0 < vdw_min_separation < vdw_cutoff "
                                     "(given {} m and {} m)",
                                     model.vdw_min_separation, model.vdw_cutoff));
    for (const auto& [names, params] : pairs) {
        if (!(params.hamaker >= 0.0) || !(params.hamaker <= 1e-17))
            throw InputError(fmt::format("contact ({}, {}): hamaker = {} J is outside [0, 1e-17] J (Hamaker constants "
                                         "of solids in air are 1e-21 to 1e-18 J)",
                                         names.first, names.second, params.hamaker));
        if (!hertz && !(params.k_n > 0.0))
            throw InputError(fmt::format("contact ({}, {}): k_n = {} N/m must be positive", names.first,
                                         names.second, params.k_n));
        if (hertz && (!(params.youngs_modulus > 0.0) || !(params.poisson_ratio > 0.0) || !(params.poisson_ratio < 0.5)))
            throw InputError(fmt::format("contact ({}, {}): the Hertz model needs youngs_modulus > 0 and 0 < "
                                         "poisson_ratio < 0.5 (given {} Pa, {})",
                                         names.first, names.second, params.youngs_modulus, params.poisson_ratio));
        if (params.friction < 0.0 || params.k_t_ratio < 0.0 || params.eta_t_ratio < 0.0 || params.rolling_friction < 0.0)
            throw InputError(fmt::format("contact ({}, {}): friction, k_t_ratio, eta_t_ratio and rolling_friction "
                                         "must be >= 0",
                                         names.first, names.second));
    }
    pp_.resize(static_cast<std::size_t>(ns_) * ns_);
    pw_.resize(ns_);
    for (int a = 0; a < ns_; ++a) {
        const std::string& ma = materials.at(species[a].material);
        for (int b = 0; b < ns_; ++b) {
            const std::string& mb = materials.at(species[b].material);
            const double m_eff = species[a].mass() * species[b].mass() / (species[a].mass() + species[b].mass());
            const double r_eff = species[a].radius() * species[b].radius() / (species[a].radius() + species[b].radius());
            pp_[a * ns_ + b] = make_coefficients(find(ma, mb), m_eff, r_eff, choice_, families_);
        }
        pw_[a] = make_coefficients(find(ma, "wall"), species[a].mass(), species[a].radius(), choice_, families_);
    }
    // A family whose coefficient is zero for every pair gives exactly no force (Coulomb with μ = 0:
    // F_t = 0 and ξ = 0 at every step; constant rolling with μ_r = 0: M = 0); run it as "none".
    auto all_zero = [&](double ContactCoefficients::*field) {
        return std::all_of(pp_.begin(), pp_.end(), [&](const ContactCoefficients& c) { return c.*field == 0.0; }) &&
               std::all_of(pw_.begin(), pw_.end(), [&](const ContactCoefficients& c) { return c.*field == 0.0; });
    };
    if (families_.tangential == TangentialKind::Coulomb && all_zero(&ContactCoefficients::mu))
        families_.tangential = TangentialKind::None;
    if (families_.rolling == RollingKind::Constant && all_zero(&ContactCoefficients::mu_r))
        families_.rolling = RollingKind::None;
    if (families_.cohesion == CohesionKind::VanDerWaals && all_zero(&ContactCoefficients::vdw_ar6))
        families_.cohesion = CohesionKind::None;
}

double ContactTable::cohesion_range() const {
    return families_.cohesion == CohesionKind::VanDerWaals ? choice_.vdw_cutoff : 0.0;
}

double ContactTable::min_collision_time() const {
    double t = std::numeric_limits<double>::infinity();
    for (const auto& c : pp_) t = std::min(t, c.t_c);
    for (const auto& c : pw_) t = std::min(t, c.t_c);
    return t;
}

std::string ContactTable::describe_collision_time() const {
    if (families_.normal == NormalKind::Hertz)
        return fmt::format("t_c = {:.4g} s (Hertz, at the characteristic impact speed {:g} m/s)", min_collision_time(),
                           choice_.impact_speed);
    return fmt::format("t_c = {:.4g} s", min_collision_time());
}

}  // namespace mlf::dpm
