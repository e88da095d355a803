#include "workflows/drag_compare.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "closures/drag_law.hpp"
#include "core/atomic_file.hpp"
#include "core/case_binding.hpp"
#include "core/csv.hpp"
#include "core/errors.hpp"
#include "core/timer.hpp"
#include "workflows/plotting.hpp"
#ifdef MLF_HAVE_FITTING
#include "fitting/drag_table.hpp"
#endif

namespace mlf {

std::vector<std::string> default_compare_laws() {
    return {"ergun", "wen_yu", "gidaspow", "ergun_wen_yu_min", "koch_hill", "koch_hill_mfix", "van_der_hoef", "bvk",
            "tenneti", "tang", "syamlal_obrien"};
}

namespace {
std::string check_law_names(const CaseValue& v) {
    for (const auto& name : std::get<std::vector<std::string>>(v)) {
        if (name == "fitted:@fit") continue;  // written by this run's [fit] stage
        if (name.rfind("fitted:", 0) == 0) {
            if (!std::filesystem::is_regular_file(name.substr(7)))
                return fmt::format("fitted law file '{}' does not exist (relative to the working directory)",
                                   name.substr(7));
            continue;
        }
        if (!drag_registry().contains(name))
            return fmt::format("unknown drag law '{}'{}", name, did_you_mean(name, drag_registry().names()));
    }
    return {};
}
}  // namespace

namespace {
// The [compare] table: every key bound to the member it fills (core/case_binding.hpp).
const TableBinding<DragCompareSettings>& compare_binding() {
    using S = DragCompareSettings;
    static const TableBinding<S> binding = [] {
        TableBinding<S> t("compare", "drag-law comparison: F_d of several laws over phi and Re");
        t.key("laws", &S::laws, "drag laws by name (mlf drag list), fitted:LAW.toml, or fitted:@fit for this run's [fit] law")
            .default_value(default_compare_laws())
            .non_empty()
            .check(check_law_names);
        t.key("re", &S::re, "Reynolds numbers of the curves against phi").min(0.0);
        t.key("phi_at", &S::phi_at, "solid fractions of the curves against Re").min(0.0, false).max(1.0, false);
        t.key("phi_min", &S::phi_min, "lower end of the phi axis").min(0.0, false).max(1.0, false);
        t.key("phi_max", &S::phi_max, "upper end of the phi axis").min(0.0, false).max(1.0, false);
        t.key("n_phi", &S::n_phi, "points on the phi axis").min(2).max(100000);
        t.key("re_min", &S::re_min, "lower end of the Re axis").min(0.0, false);
        t.key("re_max", &S::re_max, "upper end of the Re axis").min(0.0, false);
        t.key("n_re", &S::n_re, "points on the Re axis").min(2).max(100000);
        t.key("plots", &S::plots, "draw the charts with matplotlib");
        t.key("data", &S::data, "drag table to compare the laws with (CSV or HDF5: phi, re, F_d, optional sigma)")
            .optional()
            .check([](const CaseValue& v) {
                const auto& f = std::get<std::string>(v);
                if (!f.empty() && f.front() == '@') return std::string();  // another stage's output (@lbm)
                return std::filesystem::is_regular_file(f) ? std::string()
                                                           : fmt::format("data table '{}' does not exist", f);
            });
        t.key("data_target", &S::data_target, "column of the data table").choices({"F_d", "F_t"});
        t.key("bench", &S::bench, "Google Benchmark JSON of bench_drag_laws: chart of cost against deviation").optional();
        return t;
    }();
    return binding;
}
}  // namespace

void add_compare_schema(CaseSchema& schema) { schema.add(compare_binding().spec()); }

DragCompareSettings compare_settings_from_case(const CaseTable& c) {
    DragCompareSettings s = compare_binding().read(c);
    if (s.phi_min >= s.phi_max)
        throw InputError(fmt::format("{}: compare.phi_min ({}) must be below compare.phi_max ({})", c.path(),
                                     s.phi_min, s.phi_max));
    if (s.re_min >= s.re_max)
        throw InputError(fmt::format("{}: compare.re_min ({}) must be below compare.re_max ({})", c.path(), s.re_min,
                                     s.re_max));
    if (!s.bench.empty() && !std::filesystem::is_regular_file(s.bench))
        throw InputError(fmt::format("{}: compare.bench file '{}' does not exist", c.path(), s.bench));
    return s;
}

std::string resolve_law_name(const std::string& name, const std::filesystem::path& run_dir, const std::string& fit_law) {
    if (name == "fitted:@fit") return "fitted:" + (fit_law.empty() ? (run_dir / "drag_law.toml").string() : fit_law);
    return name;
}

namespace {

struct NamedLaw {
    DragLaw law;
    std::string label;      // in tables and charts
    std::string bench_key;  // benchmark name of bench_drag_laws
};

std::vector<NamedLaw> resolve_laws(const DragCompareSettings& s, const std::filesystem::path& run_dir) {
    std::vector<NamedLaw> out;
    for (const auto& name : s.laws) {
        const std::string resolved = resolve_law_name(name, run_dir, s.fit_law);
        DragLaw law = make_drag_law(resolved);
        std::string label = name, key = name;
        if (resolved.rfind("fitted:", 0) == 0) {
            label = "fitted:" + std::filesystem::path(resolved.substr(7)).stem().string();
            const auto& v = law.variant();
            if (const auto* f = std::get_if<drag::FittedDrag>(&v)) key = "fitted_" + f->spec().form;
        }
        for (const auto& o : out)
            if (o.label == label) label += fmt::format("#{}", out.size() + 1);
        out.push_back({std::move(law), label, key});
    }
    return out;
}

// Distinct values of a noisy column: members within 5 % of a group's first value join it. For Re,
// values below 0.05 form one group (a Stokes-flow point's measured Re is small but not zero; the
// inertial term of every law is below 1 % of F_d there).
bool same_group(double v, double g, double floor) {
    if (std::abs(v) < floor && std::abs(g) < floor) return true;
    return std::abs(v - g) <= 0.05 * std::max(std::abs(g), 1e-12);
}

std::vector<double> distinct_groups(const std::vector<double>& values, double floor = 0.0) {
    std::vector<double> sorted = values;
    std::sort(sorted.begin(), sorted.end());
    std::vector<double> groups;
    for (double v : sorted) {
        bool found = false;
        for (double g : groups) found = found || same_group(v, g, floor);
        if (!found) groups.push_back(v);
    }
    return groups;
}

double group_of(double v, const std::vector<double>& groups, double floor = 0.0) {
    for (double g : groups)
        if (same_group(v, g, floor)) return g;
    return std::numeric_limits<double>::quiet_NaN();
}

constexpr double kStokesRe = 0.05;

std::string num(double x) { return std::isfinite(x) ? fmt::format("{:.8g}", x) : std::string("nan"); }

// One standard deviation of a fitted law's F_d from its parameters' covariance (delta method,
// closures/drag/fitted_drag.hpp); NaN for a named law or a fit without covariance.
double sigma_of(const DragLaw& law, double phi, double re) {
    const auto* f = std::get_if<drag::FittedDrag>(&law.variant());
    return f ? f->standard_error(phi, re) : std::numeric_limits<double>::quiet_NaN();
}

void write_curves(const DragCompareSettings& s, const std::vector<NamedLaw>& laws, const std::vector<double>& re_values,
                  const std::vector<double>& phi_values, Manifest& manifest) {
    CsvTable by_phi;
    by_phi.columns = {"law", "re", "phi", "F_d", "F_t", "F_d_eps2", "extrapolated", "F_d_sigma"};
    for (const auto& l : laws)
        for (double re : re_values)
            for (int i = 0; i < s.n_phi; ++i) {
                const double phi = s.phi_min + (s.phi_max - s.phi_min) * i / (s.n_phi - 1);
                const double F_d = l.law.F_d(phi, re);
                by_phi.rows.push_back({l.label, fmt::format("{:g}", re), fmt::format("{:.6g}", phi), num(F_d),
                                       num(F_t_from_F_d(F_d, phi)), num(F_d * (1 - phi) * (1 - phi)),
                                       l.law.extrapolated(phi, re) ? "1" : "0", num(sigma_of(l.law, phi, re))});
            }
    CsvTable by_re;
    by_re.columns = {"law", "phi", "re", "F_d", "F_t", "extrapolated", "F_d_sigma"};
    for (const auto& l : laws)
        for (double phi : phi_values)
            for (int i = 0; i < s.n_re; ++i) {
                const double re = s.re_min * std::pow(s.re_max / s.re_min, double(i) / (s.n_re - 1));
                const double F_d = l.law.F_d(phi, re);
                by_re.rows.push_back({l.label, fmt::format("{:g}", phi), fmt::format("{:.6g}", re), num(F_d),
                                      num(F_t_from_F_d(F_d, phi)), l.law.extrapolated(phi, re) ? "1" : "0",
                                      num(sigma_of(l.law, phi, re))});
            }
    write_csv(manifest.path("drag_vs_phi.csv"), by_phi);
    manifest.add_file("drag_vs_phi.csv", "F_d and F_t of each law against phi at each Re (F_d_sigma: 1 sigma of a fit)");
    write_csv(manifest.path("drag_vs_re.csv"), by_re);
    manifest.add_file("drag_vs_re.csv", "F_d and F_t of each law against Re at each phi");
}

#ifdef MLF_HAVE_FITTING
struct DataComparison {
    fitting::DragData data;
    std::vector<double> re_groups, phi_groups;
};

DataComparison load_data(const DragCompareSettings& s) {
    DataComparison d{fitting::read_drag_table(s.data, s.data_target), {}, {}};
    d.re_groups = distinct_groups(d.data.re, kStokesRe);
    d.phi_groups = distinct_groups(d.data.phi);
    return d;
}

void write_deviations(const DataComparison& dc, const std::vector<NamedLaw>& laws, Manifest& manifest) {
    const auto& d = dc.data;
    CsvTable data;
    data.columns = {"phi", "re", "F_d", "sigma_F_d", "re_group", "phi_group"};
    for (std::size_t i = 0; i < d.size(); ++i)
        data.rows.push_back({num(d.phi[i]), num(d.re[i]), num(d.F_d(i)), num(d.sigma_F_d(i)),
                             fmt::format("{:g}", group_of(d.re[i], dc.re_groups, kStokesRe)),
                             fmt::format("{:g}", group_of(d.phi[i], dc.phi_groups))});
    write_csv(manifest.path("drag_data.csv"), data);
    manifest.add_file("drag_data.csv", "the compared data: F_d and its sigma at each (phi, Re)");

    CsvTable points, summary;
    points.columns = {"law", "phi", "re", "F_d_data", "F_d_law", "rel_deviation", "extrapolated"};
    summary.columns = {"law", "bench_key", "rms_rel_deviation", "max_rel_deviation", "mean_rel_deviation", "n_points",
                       "n_extrapolated"};
    struct Row {
        std::string law;
        double rms, max, mean;
        int n_extrap;
    };
    std::vector<Row> rows;
    for (const auto& l : laws) {
        double s2 = 0, mx = 0, sum = 0;
        int n_extrap = 0;
        for (std::size_t i = 0; i < d.size(); ++i) {
            const double F = l.law.F_d(d.phi[i], d.re[i]);
            const double rel = (F - d.F_d(i)) / d.F_d(i);
            const bool ex = l.law.extrapolated(d.phi[i], d.re[i]);
            n_extrap += ex;
            s2 += rel * rel;
            sum += rel;
            mx = std::max(mx, std::abs(rel));
            points.rows.push_back({l.label, num(d.phi[i]), num(d.re[i]), num(d.F_d(i)), num(F), num(rel), ex ? "1" : "0"});
        }
        const double n = static_cast<double>(d.size());
        rows.push_back({l.label, std::sqrt(s2 / n), mx, sum / n, n_extrap});
        summary.rows.push_back({l.label, l.bench_key, num(std::sqrt(s2 / n)), num(mx), num(sum / n),
                                std::to_string(d.size()), std::to_string(n_extrap)});
    }
    write_csv(manifest.path("deviation_points.csv"), points);
    manifest.add_file("deviation_points.csv", "relative deviation (F_law - F_data)/F_data of each law at each point");
    write_csv(manifest.path("deviation_summary.csv"), summary);
    manifest.add_file("deviation_summary.csv", "RMS and maximum relative deviation of each law from the data");
    std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.rms < b.rms; });
    std::string md = fmt::format("Deviation of each law from `{}` ({} points), (F_law - F_data)/F_data, sorted by RMS.\n\n"
                                 "| law | RMS deviation | max deviation | mean deviation | points outside law's range |\n"
                                 "|---|---|---|---|---|\n",
                                 d.source, d.size());
    for (const auto& r : rows)
        md += fmt::format("| {} | {:.2f} % | {:.2f} % | {:+.2f} % | {} |\n", r.law, 100 * r.rms, 100 * r.max, 100 * r.mean,
                          r.n_extrap);
    write_file_atomic(manifest.path("deviation_summary.md"), md);
    manifest.add_file("deviation_summary.md", "RMS and maximum deviation per law (Markdown)");
    spdlog::info("drag compare: closest law to the data is {} (RMS {:.2f} %)", rows.front().law, 100 * rows.front().rms);
}
#endif

}  // namespace

void run_drag_compare(const DragCompareSettings& s, Manifest& manifest) {
    Timer timer;
    const std::vector<NamedLaw> laws = resolve_laws(s, manifest.run_dir());
    std::vector<double> re_values = s.re, phi_values = s.phi_at;
#ifdef MLF_HAVE_FITTING
    std::optional<DataComparison> dc;
    if (!s.data.empty()) {
        dc = load_data(s);
        // Curves at the data's own Re and φ values, so the points sit on them (at most 8 each).
        if (dc->re_groups.size() <= 8) re_values = dc->re_groups;
        if (dc->phi_groups.size() <= 6) phi_values = dc->phi_groups;
    }
#else
    if (!s.data.empty()) throw InputError("compare data: this build has no fitting module to read drag tables");
#endif
    if (std::find(re_values.begin(), re_values.end(), 1.0) == re_values.end())
        re_values.push_back(1.0);  // the Fig. 2 form needs Re = 1
    write_curves(s, laws, re_values, phi_values, manifest);
#ifdef MLF_HAVE_FITTING
    if (dc) write_deviations(*dc, laws, manifest);
#endif
    spdlog::info("drag compare: {} laws, tables written to {}", laws.size(), manifest.run_dir().string());

    if (s.plots) {
        std::vector<std::string> args{manifest.run_dir().string()};
        if (!s.bench.empty()) args.push_back(s.bench);
        const auto files = run_plot_script("drag_compare.py", args);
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
