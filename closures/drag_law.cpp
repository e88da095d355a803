#include "closures/drag_law.hpp"

#include <cmath>

#include <fmt/format.h>

#include "closures/drag/fitted_law_check.hpp"
#include "core/constants.hpp"

namespace mlf {

double drag_force_on_particle(double F_d, double mu, double d, double U_s) { return 3.0 * kPi * mu * d * U_s * F_d; }

DragLaw::DragLaw(DragVariant law, ModelInfo info, drag::DragLawInfo range)
    : law_(std::move(law)), info_(std::move(info)), range_(range) {
    const auto* fitted = std::get_if<drag::FittedDrag>(&law_);
    span_ = fitted && fitted->span().is_hull()
                ? fitted->span()
                : drag::DragSpan::box(range_.phi_min, range_.phi_max, range_.re_min, range_.re_max);
}

double DragLaw::beta(double phi, double rho_g, double mu, double d, double slip_speed) const {
    const double re = rho_g * d * (1.0 - phi) * slip_speed / mu;
    return beta_from_F_d(F_d(phi, re), phi, mu, d);
}

namespace {
template <class Law>
void add_law(DragRegistry& registry) {
    constexpr drag::DragLawInfo r = Law::info;
    ModelInfo info{std::string(r.name), std::string(r.description), std::string(r.convention),
                   fmt::format("phi {:g}-{:g}, Re {:g}-{:g}", r.phi_min, r.phi_max, r.re_min, r.re_max),
                   std::string(r.reference)};
    registry.add(info, [info, r]() { return DragLaw(DragVariant{Law{}}, info, r); });
}
}  // namespace

void register_builtin_drag_laws(DragRegistry& registry) {
    add_law<drag::SchillerNaumann>(registry);
    add_law<drag::Ergun>(registry);
    add_law<drag::WenYu>(registry);
    add_law<drag::Gidaspow>(registry);
    add_law<drag::ErgunWenYuMin>(registry);
    add_law<drag::KochHill>(registry);
    add_law<drag::KochHillMfix>(registry);
    add_law<drag::VanDerHoef>(registry);
    add_law<drag::Bvk>(registry);
    add_law<drag::Tenneti>(registry);
    add_law<drag::Tang>(registry);
    add_law<drag::SyamlalObrien>(registry);
    add_law<drag::CarmanKozeny>(registry);
}

DragRegistry& drag_registry() {
    static DragRegistry registry = [] {
        DragRegistry r("drag law");
        register_builtin_drag_laws(r);
        return r;
    }();
    return registry;
}

DragLaw make_drag_law(const std::string& name) {
    if (name.rfind("fitted:", 0) == 0) {
        const std::string path = name.substr(7);
        if (path.empty()) throw InputError(fmt::format("drag law '{}': give the law file, fitted:LAW.toml", name));
        drag::FittedDrag law(drag::read_fitted_law(path));
        drag::check_fitted_law_values(law, path);
        const auto& s = law.spec();
        ModelInfo info{name,
                       s.form == "expression" ? fmt::format("fitted expression {}", s.expression)
                                              : fmt::format("fitted form {}", s.form),
                       "F_d, superficial Re",
                       fmt::format("fitted data: phi {:g}-{:g}, Re {:g}-{:g}{}", s.phi_min, s.phi_max, s.re_min,
                                   s.re_max, s.outside.empty() ? "" : "; joins " + s.outside + " outside the table's hull"),
                       s.source.empty() ? std::string("mlf fit drag") : "mlf fit drag on " + s.source};
        const drag::DragLawInfo range = law.info();
        return DragLaw(DragVariant{std::move(law)}, std::move(info), range);
    }
    return drag_registry().create(name);
}

void check_drag_arguments(double phi, double re) {
    if (!std::isfinite(phi) || phi <= 0.0 || phi >= 1.0)
        throw InputError(fmt::format("solid fraction phi = {} is outside (0, 1)", phi));
    if (!std::isfinite(re) || re < 0.0) throw InputError(fmt::format("Reynolds number re = {} must be >= 0", re));
}

}  // namespace mlf
