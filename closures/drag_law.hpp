#pragma once
// The one drag interface of the framework (docs/physics/conventions.md §1): every consumer asks for F_d(φ,
// Re), drag only, superficial slip, Re = ρ_g d U_s/μ_g, and derives F_t and β from it. A law is
// chosen by name once, at set-up, into a DragLaw holding a std::variant of the concrete laws;
// hot loops call visit() so the law's code is inlined with no virtual dispatch.
#include <string>
#include <variant>
#include <vector>

#include "closures/drag/bvk.hpp"
#include "closures/drag/carman_kozeny.hpp"
#include "closures/drag/ergun.hpp"
#include "closures/drag/ergun_wen_yu_min.hpp"
#include "closures/drag/fitted_drag.hpp"
#include "closures/drag/gidaspow.hpp"
#include "closures/drag/koch_hill.hpp"
#include "closures/drag/koch_hill_mfix.hpp"
#include "closures/drag/polydisperse.hpp"
#include "closures/drag/schiller_naumann.hpp"
#include "closures/drag/syamlal_obrien.hpp"
#include "closures/drag/tang.hpp"
#include "closures/drag/tenneti.hpp"
#include "closures/drag/van_der_hoef.hpp"
#include "closures/drag/wen_yu.hpp"
#include "core/registry.hpp"

namespace mlf {

using DragVariant = std::variant<drag::SchillerNaumann, drag::Ergun, drag::WenYu, drag::Gidaspow,
                                 drag::ErgunWenYuMin, drag::KochHill, drag::KochHillMfix, drag::VanDerHoef,
                                 drag::Bvk, drag::Tenneti, drag::Tang, drag::SyamlalObrien, drag::CarmanKozeny,
                                 drag::FittedDrag>;  // fitted: a law file of `mlf fit drag`

// Relations of docs/physics/conventions.md §1, shared by every law.
inline double F_t_from_F_d(double F_d, double phi) { return F_d / (1.0 - phi); }
// β [kg/(m³ s)]: force per volume = β (u − v).  β = 18 μ φ (1−φ) F_d / d².
inline double beta_from_F_d(double F_d, double phi, double mu, double d) {
    return 18.0 * mu * phi * (1.0 - phi) * F_d / (d * d);
}
inline double F_d_from_beta(double beta, double phi, double mu, double d) {
    return beta * d * d / (18.0 * mu * phi * (1.0 - phi));
}
// Drag force on one particle [N], magnitude: 3π μ d U_s F_d.
double drag_force_on_particle(double F_d, double mu, double d, double U_s);

class DragLaw {
public:
    DragLaw(DragVariant law, ModelInfo info, drag::DragLawInfo range);

    double F_d(double phi, double re) const {
        return std::visit([&](const auto& law) { return law.F_d(phi, re); }, law_);
    }
    double F_t(double phi, double re) const { return F_t_from_F_d(F_d(phi, re), phi); }
    // β from the flow state: Re = ρ d (1−φ)|u−v| / μ.
    double beta(double phi, double rho_g, double mu, double d, double slip_speed) const;
    // True when (φ, Re) lies outside the region the law was built on: a named law's declared
    // validity box, a fitted law's table hull (closures/drag/drag_span.hpp; its [range] box for a
    // law file without [span]).
    bool extrapolated(double phi, double re) const { return !span_.contains(phi, re); }
    const drag::DragSpan& span() const { return span_; }

    const ModelInfo& info() const { return info_; }
    const drag::DragLawInfo& range() const { return range_; }
    const DragVariant& variant() const { return law_; }

    // Hot loops: call f(concrete_law) once, and evaluate law.F_d inside.
    template <class F>
    decltype(auto) visit(F&& f) const {
        return std::visit(std::forward<F>(f), law_);
    }

private:
    DragVariant law_;
    ModelInfo info_;
    drag::DragLawInfo range_;
    drag::DragSpan span_;
};

using DragRegistry = Registry<DragLaw>;

// Fills `registry` with every built-in law of docs/physics/drag.md §2.
void register_builtin_drag_laws(DragRegistry& registry);
// The process-wide registry, filled with the built-in laws on first use.
DragRegistry& drag_registry();

// Resolves a name as users type it: a registered name, or "fitted:PATH" for a law file written
// by `mlf fit drag` (closures/drag/fitted_drag.hpp; PATH relative to the working directory; its
// validity range is the (phi, Re) range of the fitted data). Throws InputError with the nearest
// names for an unknown one, or naming file, line and key for a bad law file.
DragLaw make_drag_law(const std::string& name);

// Checks (φ, Re) for evaluation; throws InputError naming the bad value.
void check_drag_arguments(double phi, double re);

}  // namespace mlf
