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
//   [range]     phi_min, phi_max, re_min, re_max of the data (outside: extrapolated)
//   [fit]       informative: source table, n_points, target, rms_rel_error, max_rel_error, ...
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
#include "closures/drag/forms/drag_forms.hpp"
#include "closures/drag/forms/expression_form.hpp"

namespace mlf::drag {

struct FittedLawSpec {
    std::string form;        // built-in form name or "expression"
    std::string expression;  // form == "expression" only
    std::string convention = "F_d";
    std::vector<std::string> names;  // every parameter, in the form's order
    std::vector<double> values;
    std::vector<std::string> free;   // fitted subset
    std::vector<double> covariance;  // free × free, row-major
    double phi_min = 0, phi_max = 1, re_min = 0, re_max = 0;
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
    // Validates the spec (form known, parameters complete, expression parses); throws InputError.
    explicit FittedDrag(FittedLawSpec spec);

    template <class T>
    T F_d(const T& phi, const T& re) const {
        if constexpr (std::is_same_v<T, double>) {
            return eval(phi, re);
        } else if (impl_->expression) {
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
    const FittedLawSpec& spec() const { return impl_->spec; }
    DragLawInfo info() const;  // range of the data; the strings are generic (the name is in ModelInfo)

private:
    struct Impl {
        FittedLawSpec spec;
        DragFormVariant form;  // used when expression is null
        std::unique_ptr<ExpressionForm> expression;
        bool total_force = false;  // expression returns F_t
    };
    std::shared_ptr<const Impl> impl_;
};

}  // namespace mlf::drag
