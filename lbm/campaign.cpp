#include "lbm/campaign.hpp"

#include <filesystem>
#include <fstream>
#include <set>
#include <span>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "core/atomic_file.hpp"
#include "core/csv.hpp"
#include "core/errors.hpp"
#include "core/hdf5_file.hpp"
#include "core/progress.hpp"
#include "lbm/boundary.hpp"
#include "lbm/collision.hpp"

namespace mlf::lbm {

namespace {
const std::vector<std::string> kColumns{"phi", "re", "F_d", "F_t", "F_d_stderr", "realisations", "d",
                                        "tau", "steps", "converged", "wall_s", "re_target", "box"};

std::string check_arrays(const CaseValue& v) {
    for (const auto& a : std::get<std::vector<std::string>>(v)) try {
            array_kind_from_name(a);
        } catch (const InputError& e) {
            return e.what();
        }
    return {};
}

std::string check_registry_name(const CaseValue& v, bool collision) {
    const auto& name = std::get<std::string>(v);
    const auto names = collision ? collision_registry().names() : boundary_registry().names();
    for (const auto& n : names)
        if (n == name) return {};
    return fmt::format("unknown {} '{}'{}", collision ? "collision operator" : "boundary scheme", name,
                       did_you_mean(name, names));
}
}  // namespace

void add_lbm_schema(CaseSchema& schema) {
    TableSpec& t = schema.table("lbm", "LBM drag campaign on fixed sphere arrays -> drag table");
    t.key("arrays", ValueType::StringList, "array kinds: sc, bcc, fcc, random")
        .default_value(std::vector<std::string>{"sc"})
        .check(check_arrays);
    // Not required: in a [workflow] case with a [dpm] table the pipeline derives it from the DPM
    // scene (workflows/scene_sizing.hpp); campaign_settings_from_case insists on it otherwise.
    t.key("phi", ValueType::RealList, "solid fractions (in a pipeline with [dpm]: derived from its scene if not given)")
        .min(0.0, false)
        .max(0.62);
    t.key("re", ValueType::RealList, "Reynolds numbers rho d U_s/mu (0: Stokes flow)")
        .default_value(std::vector<double>{0.0})
        .min(0.0)
        .max(2000.0);
    t.key("d", ValueType::RealList, "resolutions: cells per sphere diameter").default_value(std::vector<double>{16.0}).min(4.0).max(512.0);
    t.key("realisations", ValueType::Integer, "random configurations per point").default_value(std::int64_t{1}).min(1).max(1000);
    t.key("spheres", ValueType::Integer, "spheres in a random array").default_value(std::int64_t{32}).min(1).max(4096);
    t.key("unit_cells", ValueType::Integer, "unit cells per side of an ordered array").default_value(std::int64_t{1}).min(1).max(16);
    t.key("seed", ValueType::Integer, "random seed (realisation k uses seed + k)").default_value(std::int64_t{1}).min(0);
    t.key("collision", ValueType::String, "collision operator (mlf lbm list)")
        .default_value(std::string("trt"))
        .check([](const CaseValue& v) { return check_registry_name(v, true); });
    t.key("lambda", ValueType::Real, "TRT magic parameter").default_value(3.0 / 16.0).min(0.0, false).max(10.0);
    t.key("boundary", ValueType::String, "sphere boundary scheme (mlf lbm list)")
        .default_value(std::string("cli"))
        .check([](const CaseValue& v) { return check_registry_name(v, false); });
    t.key("auto_d", ValueType::Boolean,
          "at finite Re raise d where the sizing's tau - 1/2 would fall below the measured stable margin (0.012)")
        .default_value(true);
    t.key("tau", ValueType::Real, "relaxation time; 0 lets the sizing choose").default_value(0.0).min(0.0);
    t.key("mach_max", ValueType::Real, "design limit on the estimated peak Mach number").default_value(0.17).min(0.0, false).max(0.5);
    t.key("tolerance", ValueType::Real, "steady state: relative change of F_d per check").default_value(1e-5).min(0.0, false).max(0.1);
    t.key("check_interval", ValueType::Integer, "steps between steady-state checks").default_value(std::int64_t{100}).min(4).max(100000);
    t.key("max_steps", ValueType::Integer, "step limit per realisation").default_value(std::int64_t{200000}).min(100);
    t.key("allow_unconverged", ValueType::Boolean, "keep points that miss steady state (flagged) instead of failing").default_value(false);
    t.key("rho_gas", ValueType::Real, "gas density, to state the run in SI").units("kg/m^3").default_value(1.2).min(0.0, false);
    t.key("mu_gas", ValueType::Real, "gas viscosity, to state the run in SI").units("Pa s").default_value(1.8e-5).min(0.0, false);
    t.key("particle_diameter", ValueType::Real, "sphere diameter, to state the run in SI").units("m").default_value(1e-3).min(0.0, false);
    t.key("table", ValueType::String, "base name of the drag table files").default_value(std::string("drag_table"));
}

CampaignSettings campaign_settings_from_case(const CaseTable& c) {
    CampaignSettings s;
    s.arrays = c.strings("arrays");
    if (!c.has("phi"))
        throw InputError(fmt::format("[{}] phi: missing; give the solid fractions of the campaign (a [workflow] case "
                                     "with a [dpm] table derives them from its scene)",
                                     c.path().empty() ? "lbm" : c.path()));
    s.phi = c.reals("phi");
    s.re = c.reals("re");
    s.d = c.reals("d");
    DragPointSpec& b = s.base;
    b.realisations = int(c.integer("realisations"));
    b.spheres = int(c.integer("spheres"));
    b.unit_cells = int(c.integer("unit_cells"));
    b.seed = std::uint64_t(c.integer("seed"));
    b.collision = c.string("collision");
    b.lambda = c.real("lambda");
    b.boundary = c.string("boundary");
    b.tau = c.real("tau");
    if (b.tau != 0 && b.tau <= 0.5)
        throw InputError(fmt::format("{}: lbm.tau = {} must exceed 1/2 (or be 0 for the sizing)", c.path(), b.tau));
    b.mach_max = c.real("mach_max");
    b.tolerance = c.real("tolerance");
    b.check_interval = int(c.integer("check_interval"));
    b.max_steps = c.integer("max_steps");
    b.allow_unconverged = c.boolean("allow_unconverged");
    b.rho_gas = c.real("rho_gas");
    b.mu_gas = c.real("mu_gas");
    b.particle_diameter = c.real("particle_diameter");
    s.table = c.string("table");
    s.auto_d = c.boolean("auto_d");
    // Size every point now, so a bad combination fails before any work starts.
    for (const auto& a : s.arrays)
        for (double phi : s.phi)
            for (double re : s.re)
                for (double d : s.d) {
                    DragPointSpec p = b;
                    p.kind = array_kind_from_name(a);
                    p.phi = phi;
                    p.re = re;
                    p.d = d;
                    try {
                        size_drag_point(p);
                    } catch (const InputError& e) {
                        throw InputError(fmt::format("{}: point {} phi={} Re={} d={}: {}", c.path(), a, phi, re, d, e.what()));
                    }
                }
    return s;
}

namespace {
std::string point_key(const std::string& a, double phi, double re, double d) {
    return fmt::format("{}/{:.6g}/{:.6g}/{:.6g}", a, phi, re, d);
}

void write_tables(const nlohmann::json& rows, const CampaignSettings& s, Manifest& m) {
    CsvTable csv;
    csv.columns = kColumns;
    csv.columns.insert(csv.columns.begin(), "array");
    std::vector<std::vector<double>> cols(kColumns.size());
    std::string arrays;
    for (const auto& r : rows) {
        std::vector<std::string> row{r["array"].get<std::string>()};
        for (std::size_t k = 0; k < kColumns.size(); ++k) {
            const double v = r[kColumns[k]].get<double>();
            cols[k].push_back(v);
            row.push_back(fmt::format("{:.10g}", v));
        }
        csv.rows.push_back(row);
        arrays += (arrays.empty() ? "" : ",") + r["array"].get<std::string>();
    }
    write_csv(m.path(s.table + ".csv"), csv);
    m.add_file(s.table + ".csv", "LBM drag table (F_d drag only, F_t total; REFERENCE.md §1)");
    write_atomic(m.path(s.table + ".h5"), [&](const std::filesystem::path& tmp) {
        Hdf5File h = Hdf5File::create(tmp);
        for (std::size_t k = 0; k < kColumns.size(); ++k)
            h.write("/" + kColumns[k], std::span<const double>(cols[k]), Shape{cols[k].size()},
                    kColumns[k] == "wall_s" ? "s" : (kColumns[k] == "d" || kColumns[k] == "box" ? "cells" : "1"));
        h.set_attribute("/", "array", arrays);
        h.set_attribute("/", "convention", "F_d = f_d/(3 pi mu d U_s), F_t = F_d/(1-phi), Re = rho d U_s/mu");
        h.close();
    });
    m.add_file(s.table + ".h5", "LBM drag table, one dataset per column");
}
}  // namespace

void run_campaign(const CampaignSettings& s, Manifest& m, bool resume) {
    const auto checkpoint = m.path("lbm_checkpoint.json");
    nlohmann::json rows = nlohmann::json::array();
    if (resume && std::filesystem::exists(checkpoint)) {
        std::ifstream in(checkpoint);
        rows = nlohmann::json::parse(in, nullptr, false);
        if (rows.is_discarded() || !rows.is_array())
            throw InputError(fmt::format("{}: not a valid LBM checkpoint; remove it or run without --resume", checkpoint.string()));
        spdlog::info("lbm: resuming with {} points done", rows.size());
    }
    std::set<std::string> done;
    for (const auto& r : rows) done.insert(r["key"].get<std::string>());
    const double total = double(s.arrays.size() * s.phi.size() * s.re.size() * s.d.size());
    Progress progress("lbm campaign", total, "points");
    int index = 0;
    for (const auto& a : s.arrays)
        for (double phi : s.phi)
            for (double re : s.re)
                for (double d : s.d) {
                    progress.update(index++);
                    const std::string key = point_key(a, phi, re, d);
                    if (done.count(key)) continue;
                    DragPointSpec p = s.base;
                    p.kind = array_kind_from_name(a);
                    p.phi = phi;
                    p.re = re;
                    p.d = d;
                    if (s.auto_d && stable_resolution(p) > d) {
                        p.d = std::ceil(stable_resolution(p));
                        m.add_warning(fmt::format("lbm: point {}: d raised from {} to {} so that tau - 1/2 >= {} "
                                                  "(stability at Re = {}; [lbm] auto_d = false keeps d)",
                                                  key, d, p.d, kStableTauMargin, re));
                    }
                    const DragResult r = run_drag_point(p);
                    if (!r.converged) m.add_warning(fmt::format("lbm: point {} did not reach steady state", key));
                    rows.push_back({{"key", key}, {"array", a}, {"phi", phi}, {"re", r.re}, {"re_target", re},
                                    {"F_d", r.F_d}, {"F_t", r.F_t}, {"F_d_stderr", r.F_d_stderr},
                                    {"realisations", double(r.realisations.size())}, {"d", p.d}, {"tau", r.sizing.tau},
                                    {"steps", double(r.steps)}, {"converged", r.converged ? 1.0 : 0.0},
                                    {"wall_s", r.wall_s}, {"box", double(r.sizing.box)}, {"detail", r.to_json()}});
                    write_file_atomic(checkpoint, rows.dump(1) + "\n");
                }
    progress.finish();
    write_tables(rows, s, m);
    m.add_file("lbm_checkpoint.json", "per-point results with every derived lattice quantity");
    nlohmann::json derived = nlohmann::json::array();
    for (const auto& r : rows) derived.push_back(r["detail"]);
    m.set_derived("lbm_points", derived);
    m.save();
}

}  // namespace mlf::lbm
