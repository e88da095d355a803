#include "workflows/drag_compare.hpp"

#include <cmath>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "closures/drag_law.hpp"
#include "core/case_file.hpp"
#include "core/csv.hpp"
#include "core/errors.hpp"
#include "core/timer.hpp"
#include "workflows/plotting.hpp"

namespace mlf {

std::vector<std::string> default_compare_laws() {
    return {"ergun", "wen_yu", "gidaspow", "ergun_wen_yu_min", "koch_hill", "koch_hill_mfix", "van_der_hoef", "bvk",
            "tenneti", "tang", "syamlal_obrien"};
}

namespace {
std::string check_law_names(const CaseValue& v) {
    for (const auto& name : std::get<std::vector<std::string>>(v)) {
        if (name.rfind("fitted:", 0) == 0) continue;
        if (!drag_registry().contains(name))
            return fmt::format("unknown drag law '{}'{}", name, did_you_mean(name, drag_registry().names()));
    }
    return {};
}
}  // namespace

void add_compare_schema(CaseSchema& schema) {
    TableSpec& t = schema.table("compare", "drag-law comparison: F_d of several laws over phi and Re");
    t.key("laws", ValueType::StringList, "drag laws by name (mlf drag list), or fitted:LAW.toml")
        .default_value(default_compare_laws())
        .check(check_law_names);
    t.key("re", ValueType::RealList, "Reynolds numbers of the curves against phi").default_value(std::vector<double>{1, 10, 100, 300}).min(0.0);
    t.key("phi_at", ValueType::RealList, "solid fractions of the curves against Re")
        .default_value(std::vector<double>{0.1, 0.3, 0.5})
        .min(0.0, false)
        .max(1.0, false);
    t.key("phi_min", ValueType::Real, "lower end of the phi axis").default_value(0.01).min(0.0, false).max(1.0, false);
    t.key("phi_max", ValueType::Real, "upper end of the phi axis").default_value(0.64).min(0.0, false).max(1.0, false);
    t.key("n_phi", ValueType::Integer, "points on the phi axis").default_value(std::int64_t{128}).min(2).max(100000);
    t.key("re_min", ValueType::Real, "lower end of the Re axis").default_value(0.1).min(0.0, false);
    t.key("re_max", ValueType::Real, "upper end of the Re axis").default_value(1000.0).min(0.0, false);
    t.key("n_re", ValueType::Integer, "points on the Re axis").default_value(std::int64_t{96}).min(2).max(100000);
    t.key("plots", ValueType::Boolean, "draw the charts with matplotlib").default_value(true);
}

DragCompareSettings compare_settings_from_case(const CaseTable& c) {
    DragCompareSettings s;
    s.laws = c.strings("laws");
    s.re = c.reals("re");
    s.phi_at = c.reals("phi_at");
    s.phi_min = c.real("phi_min");
    s.phi_max = c.real("phi_max");
    s.n_phi = static_cast<int>(c.integer("n_phi"));
    s.re_min = c.real("re_min");
    s.re_max = c.real("re_max");
    s.n_re = static_cast<int>(c.integer("n_re"));
    s.plots = c.boolean("plots");
    if (s.phi_min >= s.phi_max)
        throw InputError(fmt::format("{}: compare.phi_min ({}) must be below compare.phi_max ({})", c.path(),
                                     s.phi_min, s.phi_max));
    if (s.re_min >= s.re_max)
        throw InputError(fmt::format("{}: compare.re_min ({}) must be below compare.re_max ({})", c.path(), s.re_min,
                                     s.re_max));
    return s;
}

void run_drag_compare(const DragCompareSettings& s, Manifest& manifest) {
    Timer timer;
    std::vector<DragLaw> laws;
    for (const auto& name : s.laws) laws.push_back(make_drag_law(name));

    CsvTable by_phi;
    by_phi.columns = {"law", "re", "phi", "F_d", "F_t", "F_d_eps2", "extrapolated"};
    std::vector<double> re_values = s.re;
    bool has_re1 = false;
    for (double r : re_values) has_re1 = has_re1 || r == 1.0;
    if (!has_re1) re_values.push_back(1.0);  // the Fig. 2 form needs Re = 1
    for (const auto& law : laws) {
        for (double re : re_values) {
            for (int i = 0; i < s.n_phi; ++i) {
                const double phi = s.phi_min + (s.phi_max - s.phi_min) * i / (s.n_phi - 1);
                const double F_d = law.F_d(phi, re);
                by_phi.rows.push_back({law.info().name, fmt::format("{:g}", re), fmt::format("{:.6g}", phi),
                                       fmt::format("{:.8g}", F_d), fmt::format("{:.8g}", F_t_from_F_d(F_d, phi)),
                                       fmt::format("{:.8g}", F_d * (1 - phi) * (1 - phi)),
                                       law.extrapolated(phi, re) ? "1" : "0"});
            }
        }
    }
    CsvTable by_re;
    by_re.columns = {"law", "phi", "re", "F_d", "F_t", "extrapolated"};
    for (const auto& law : laws) {
        for (double phi : s.phi_at) {
            for (int i = 0; i < s.n_re; ++i) {
                const double re = s.re_min * std::pow(s.re_max / s.re_min, double(i) / (s.n_re - 1));
                const double F_d = law.F_d(phi, re);
                by_re.rows.push_back({law.info().name, fmt::format("{:g}", phi), fmt::format("{:.6g}", re),
                                      fmt::format("{:.8g}", F_d), fmt::format("{:.8g}", F_t_from_F_d(F_d, phi)),
                                      law.extrapolated(phi, re) ? "1" : "0"});
            }
        }
    }
    write_csv(manifest.path("drag_vs_phi.csv"), by_phi);
    manifest.add_file("drag_vs_phi.csv", "F_d and F_t of each law against phi at each Re");
    write_csv(manifest.path("drag_vs_re.csv"), by_re);
    manifest.add_file("drag_vs_re.csv", "F_d and F_t of each law against Re at each phi");
    spdlog::info("drag compare: {} laws, tables written to {}", laws.size(), manifest.run_dir().string());

    if (s.plots) {
        const auto files = run_plot_script("drag_compare.py", {manifest.run_dir().string()});
        for (const auto& f : files) {
            const auto rel = std::filesystem::relative(f, manifest.run_dir()).string();
            manifest.add_file(rel, "chart");
            spdlog::info("chart: {}", f.string());
        }
    }
    spdlog::debug("drag compare took {:.2f} s", timer.seconds());
    manifest.save();
}

}  // namespace mlf
