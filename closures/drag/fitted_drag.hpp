#pragma once
// A drag law fitted by `mlf fit drag`, read from the LAW.toml the fit writes, usable wherever a
// named law is: drag = "fitted:LAW.toml" (closures/drag_law.hpp, make_drag_law).
//
// LAW.toml (format_version 1) holds:
//   form        built-in form name (closures/drag/forms/: koch_hill_like, bvk_like, tenneti_like)
//               or "expression"
//   expression  the muparser expression in phi, re and the parameters (form = "expression")
//   convention  what the form returns: "F_d" (drag only) or "F_t" (total force, F_d/(1−φ));
//               built-in forms convert inside and always give F_d
//   free        the fitted parameters; covariance is their covariance, row-major, len(free)²
//   [parameters] every parameter of the form: name = value
//   [range]     phi_min, phi_max, re_min, re_max of the data
//   outside     optional: the named law (drag registry, `mlf drag list`) the law joins outside
//               the data; without it the fitted form is used everywhere (older law files)
//   [span]      optional: phi, re (the table's points), band_phi, band_log10re (the join's band)
//   [fit]       informative: source table, n_points, target, rms_rel_error, max_rel_error, ...
//
// The join (with `outside` and [span]). The span S is the convex hull of the table's points in
// (φ, log10 Re) (closures/drag/drag_span.hpp). With t the distance from (φ, Re) to S in the plane
// (φ/b_φ, log10 Re/b_y) — b_φ = band_phi, b_y = band_log10re — and the smoothstep
// s(t) = 3t² − 2t³ on 0 ≤ t ≤ 1 (s = 1 beyond),
//   F_d(φ, Re) = (1 − s(t)) F_fit(φ, Re) + s(t) F_outer(φ, Re).
// Inside S (t = 0) the law is the fitted form, beyond the band (t ≥ 1) it is the outer law, and in
// the band a blend of the two. t is continuous everywhere and continuously differentiable outside
// S (the distance to a closed convex set), and s'(0) = s'(1) = 0, so F_d is continuous with a
// continuous first derivative wherever F_fit and F_outer are. `extrapolated` is "outside S".
// Defaults: b_φ = 0.05, b_y = 0.5 (the band is at most 0.05 in φ or half a decade in Re wide).
//
// Reading is strict (core/case_file.hpp): an unknown or missing key, a wrong type, a parameter the
// form does not have, a covariance of the wrong size give an InputError naming file, line and key.
//
// F_d is templated on the scalar like every law: built-in forms propagate ceres::Jet exactly; an
// expression (double-only muparser) gets its Jet derivatives by central differences.
#include <filesystem>
#include <memory>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "closures/drag/drag_law_info.hpp"
#include "closures/drag/drag_span.hpp"
#include "closures/drag/forms/drag_forms.hpp"
#include "closures/drag/forms/expression_form.hpp"

namespace mlf {
class DragLaw;
}

namespace mlf::drag {

// The two quantities a drag table column or a law's form gives: F_d (drag only) and
// F_t = F_d/(1−φ) (with the mean pressure gradient; docs/physics/conventions.md §1).
inline const std::vector<std::string>& drag_column_names() {
    static const std::vector<std::string> names{"F_d", "F_t"};
    return names;
}

struct FittedLawSpec {
    std::string form;        // built-in form name or "expression"
    std::string expression;  // form == "expression" only
    std::string convention = "F_d";
    std::vector<std::string> names;  // every parameter, in the form's order
    std::vector<double> values;
    std::vector<std::string> free;   // fitted subset
    std::vector<double> covariance;  // free × free, row-major
    double phi_min = 0, phi_max = 1, re_min = 0, re_max = 0;
    std::string outside;                   // outer law name; "" = the fitted form everywhere
    std::vector<double> span_phi, span_re;  // the table's points ([span])
    double band_phi = 0.05, band_log10re = 0.5;
    // Informative fit summary, written to [fit] and read back for reports.
    std::string source;
    std::string target = "F_d";
    int n_points = 0;
    double rms_rel_error = 0, max_rel_error = 0, cv_rms_rel_error = 0, reduced_chi2 = 0;

    double value(const std::string& name) const;  // throws InputError for an unknown name
};

FittedLawSpec read_fitted_law(const std::filesystem::path& file);
std::string fitted_law_to_toml(const FittedLawSpec& spec, const std::string& header_comment = {});
void write_fitted_law(const std::filesystem::path& file, const FittedLawSpec& spec,
                      const std::string& header_comment = {});  // atomic

class FittedDrag {
public:
    // Validates the spec (form known, parameters complete, expression parses, outer law known);
    // throws InputError.
    explicit FittedDrag(FittedLawSpec spec);

    template <class T>
    T F_d(const T& phi, const T& re) const {
        if constexpr (std::is_same_v<T, double>) {
            return eval(phi, re);
        } else if (impl_->expression || impl_->outer) {
            // Jet: value plus first derivatives in φ and Re by central differences.
            T out(eval(phi.a, re.a));
            const double hp = 1e-6 * std::max(1.0, std::abs(phi.a)), hr = 1e-6 * std::max(1.0, std::abs(re.a));
            const double dphi = (eval(phi.a + hp, re.a) - eval(phi.a - hp, re.a)) / (2 * hp);
            const double dre = re.a > hr ? (eval(phi.a, re.a + hr) - eval(phi.a, re.a - hr)) / (2 * hr)
                                         : (eval(phi.a, re.a + hr) - eval(phi.a, re.a)) / hr;
            out.v = dphi * phi.v + dre * re.v;
            return out;
        } else {
            T p[kMaxFormParameters];
            for (std::size_t i = 0; i < impl_->spec.values.size(); ++i) p[i] = T(impl_->spec.values[i]);
            return std::visit([&](const auto& f) { return f.F_d(phi, re, p); }, impl_->form);
        }
    }

    double eval(double phi, double re) const;
    // The fitted form alone (no join), at the law's parameters or at `values` (every parameter).
    double eval_form(double phi, double re) const { return eval_form(phi, re, impl_->spec.values.data()); }
    double eval_form(double phi, double re, const double* values) const;
    // Weight of the fitted form at (φ, Re): 1 − s(t) of the join (1 without a join).
    double fitted_weight(double phi, double re) const;
    // One standard deviation of F_d(φ, Re) from the covariance of the free parameters (delta
    // method: σ² = J C Jᵀ, J = ∂F_d/∂p_free by central differences); NaN without a covariance.
    double standard_error(double phi, double re) const;
    const FittedLawSpec& spec() const { return impl_->spec; }
    const DragSpan& span() const { return impl_->span; }  // the table's hull (everything without [span])
    bool joined() const { return impl_->outer != nullptr; }
    DragLawInfo info() const;  // range of the data; the strings are generic (the name is in ModelInfo)

private:
    struct Impl {
        FittedLawSpec spec;
        DragFormVariant form;  // used when expression is null
        std::unique_ptr<ExpressionForm> expression;
        bool total_force = false;  // expression returns F_t
        DragSpan span;
        std::shared_ptr<const DragLaw> outer;  // null: no join
        std::vector<int> free_index;           // positions of spec.free in spec.names
    };
    std::shared_ptr<const Impl> impl_;
};

}  // namespace mlf::drag
