#include "workflows/levels.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <fstream>
#include <functional>
#include <limits>
#include <mutex>
#include <numeric>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "core/atomic_file.hpp"
#include "core/csv.hpp"
#include "core/errors.hpp"
#include "core/hdf5_file.hpp"
#include "core/strings.hpp"
#include "dpm/dpm_scene.hpp"
#include "tfm/tfm_scene.hpp"
#include "workflows/stage_cache.hpp"

namespace mlf {

void add_levels_schema(CaseSchema& schema) {
    TableSpec& t = schema.table("levels", "the verdict: DPM seeds and TFM grids, the TFM (fitted, standard) against the DPM");
    t.key("seeds", ValueType::Integer, "DPM realisations (seeds seed, seed+1, ...; the [dpm] run is the first)")
        .default_value(std::int64_t{3})
        .min(1)
        .max(20);
    t.key("grids", ValueType::Integer, "TFM grids per closure set (3: Richardson extrapolation; 1: the DPM's grid only)")
        .default_value(std::int64_t{3})
        .min(1)
        .max(3);
    t.key("times", ValueType::RealList, "times after the jet opens at which the bubble diameters are compared (two; "
          "clipped to the scene's end)")
        .units("s")
        .default_value(std::vector<double>{0.1, 0.2});
    t.key("threads", ValueType::Integer, "extra runs at a time").default_value(std::int64_t{2}).min(1).max(64);
}

Richardson richardson(double fc, double fm, double ff, double r) {
    Richardson out;
    const double d1 = fm - fc, d2 = ff - fm;
    const double scale = std::max({std::fabs(fc), std::fabs(fm), std::fabs(ff), 1e-300});
    if (std::fabs(d1) <= 1e-12 * scale && std::fabs(d2) <= 1e-12 * scale) {
        out.converged = true, out.status = "grid-independent", out.extrapolated = ff;
        return out;
    }
    if (std::fabs(d1) <= 1e-12 * scale) {
        out.status = "divergent";
        return out;
    }
    const double R = d2 / d1;
    if (R <= 0) {
        out.status = "oscillatory";
        return out;
    }
    if (R >= 1) {
        out.status = "divergent";
        return out;
    }
    out.converged = true;
    out.status = "monotone";
    out.order = -std::log(R) / std::log(r);
    out.extrapolated = ff + d2 / (std::pow(r, out.order) - 1.0);
    return out;
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

nlohmann::json number(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

nlohmann::json read_json(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) return nlohmann::json::object();
    auto j = nlohmann::json::parse(in, nullptr, false);
    return j.is_discarded() ? nlohmann::json::object() : j;
}

// A time series with time counted from the jet opening.
struct Series {
    std::vector<double> t, d, z, h, dp;
};

Series read_series(const std::filesystem::path& file, double t0) {
    const CsvTable c = read_csv(file);
    const std::string src = file.string();
    for (const char* col : {"time_s", "d_b_m", "z_b_m", "bed_height_m", "dp_Pa"})
        if (!c.has_column(col)) throw InputError(fmt::format("{}: no column '{}'", src, col));
    Series s{c.numbers("time_s", src), c.numbers("d_b_m", src), c.numbers("z_b_m", src), c.numbers("bed_height_m", src),
             c.numbers("dp_Pa", src)};
    for (double& t : s.t) t -= t0;
    return s;
}

// A map on an x–z grid (averaged over y), row-major with x fastest.
struct Map {
    int nx = 0, nz = 0;
    std::vector<double> v;
};

Map read_map(const Hdf5File& f, const std::string& dataset) {
    const auto d = f.read_reals(dataset);
    if (d.shape.size() < 3) throw InputError(fmt::format("{}: expected [z][y][x]", dataset));
    Map m{static_cast<int>(d.shape[2]), static_cast<int>(d.shape[0]), {}};
    const std::size_t ny = d.shape[1];
    m.v.assign(static_cast<std::size_t>(m.nx) * m.nz, 0.0);
    for (int k = 0; k < m.nz; ++k)
        for (std::size_t j = 0; j < ny; ++j)
            for (int i = 0; i < m.nx; ++i) m.v[i + m.nx * k] += d.values[i + m.nx * (j + ny * k)] / ny;
    return m;
}

// Overlap-weighted mean of `src` on an nx x nz grid over the same box.
Map remap(const Map& src, int nx, int nz) {
    if (src.nx == nx && src.nz == nz) return src;
    Map out{nx, nz, std::vector<double>(static_cast<std::size_t>(nx) * nz, 0.0)};
    auto overlap = [](double a0, double a1, double b0, double b1) { return std::max(0.0, std::min(a1, b1) - std::max(a0, b0)); };
    for (int k = 0; k < nz; ++k)
        for (int i = 0; i < nx; ++i) {
            double sum = 0.0, w_sum = 0.0;
            for (int ks = 0; ks < src.nz; ++ks) {
                const double wz = overlap(double(k) / nz, double(k + 1) / nz, double(ks) / src.nz, double(ks + 1) / src.nz);
                if (wz <= 0) continue;
                for (int is = 0; is < src.nx; ++is) {
                    const double w = wz * overlap(double(i) / nx, double(i + 1) / nx, double(is) / src.nx, double(is + 1) / src.nx);
                    if (w > 0) sum += w * src.v[is + src.nx * ks], w_sum += w;
                }
            }
            out.v[i + nx * k] = w_sum > 0 ? sum / w_sum : 0.0;
        }
    return out;
}

// Time means of ε_s and Θ over the steps of a TFM fields.h5 inside [a, b].
std::pair<Map, Map> tfm_time_means(const std::filesystem::path& fields, double a, double b) {
    const Hdf5File f = Hdf5File::open_read(fields);
    Map eps, theta;
    int n = 0;
    for (const auto& g : f.list("/")) {
        if (g.rfind("step_", 0) != 0) continue;
        const double t = f.real_attribute("/" + g, "time");
        if (t < a - 1e-9 || t > b + 1e-9) continue;
        const Map e = read_map(f, "/" + g + "/eps_s"), th = read_map(f, "/" + g + "/theta");
        if (n == 0) eps = Map{e.nx, e.nz, std::vector<double>(e.v.size(), 0.0)}, theta = eps;
        for (std::size_t c = 0; c < e.v.size(); ++c) eps.v[c] += e.v[c], theta.v[c] += th.v[c];
        ++n;
    }
    if (n == 0) throw InputError(fmt::format("{}: no field step inside the averaging window [{:g}, {:g}] s", fields.string(), a, b));
    for (std::size_t c = 0; c < eps.v.size(); ++c) eps.v[c] /= n, theta.v[c] /= n;
    return {eps, theta};
}

std::vector<double> row_profile(const Map& m) {
    std::vector<double> p(m.nz, 0.0);
    for (int k = 0; k < m.nz; ++k)
        for (int i = 0; i < m.nx; ++i) p[k] += m.v[i + m.nx * k] / m.nx;
    return p;
}

// The scalar metrics of one run.
struct RunMetrics {
    double d1 = kNaN, d2 = kNaN, rise = kNaN, expansion = kNaN, dp_mean = kNaN, dp_std = kNaN;
    std::vector<double> profile;  // on the DPM's rows
    Map eps, theta;               // on the DPM's grid
    double profile_rms = kNaN, theta_log_rms = kNaN;  // against the DPM seed mean
};

double nearest(const Series& s, const std::vector<double>& v, double t) {
    double best = std::numeric_limits<double>::infinity(), out = kNaN;
    for (std::size_t k = 0; k < s.t.size(); ++k)
        if (std::fabs(s.t[k] - t) < best) best = std::fabs(s.t[k] - t), out = v[k];
    return out;
}

void series_metrics(const Series& s, double t1, double t2, double a, double b, RunMetrics& r) {
    r.d1 = nearest(s, s.d, t1), r.d2 = nearest(s, s.d, t2);
    // rise velocity: least squares z(t) over [t1, t2], samples with a bubble
    double n = 0, st = 0, sz = 0, stt = 0, stz = 0;
    for (std::size_t k = 0; k < s.t.size(); ++k)
        if (s.t[k] >= t1 - 1e-9 && s.t[k] <= t2 + 1e-9 && s.d[k] > 0)
            n += 1, st += s.t[k], sz += s.z[k], stt += s.t[k] * s.t[k], stz += s.t[k] * s.z[k];
    if (n >= 2 && n * stt - st * st > 0) r.rise = (n * stz - st * sz) / (n * stt - st * st);
    const double h0 = nearest(s, s.h, 0.0);
    std::vector<double> h, dp;
    for (std::size_t k = 0; k < s.t.size(); ++k)
        if (s.t[k] >= a - 1e-9 && s.t[k] <= b + 1e-9) h.push_back(s.h[k]), dp.push_back(s.dp[k]);
    if (!dp.empty()) {
        const double hm = std::accumulate(h.begin(), h.end(), 0.0) / h.size();
        r.expansion = h0 > 0 ? hm / h0 - 1.0 : kNaN;
        r.dp_mean = std::accumulate(dp.begin(), dp.end(), 0.0) / dp.size();
        double v = 0;
        for (double x : dp) v += (x - r.dp_mean) * (x - r.dp_mean);
        r.dp_std = dp.size() > 1 ? std::sqrt(v / (dp.size() - 1)) : 0.0;
    }
}

double profile_rms(const std::vector<double>& a, const std::vector<double>& ref) {
    double s = 0;
    int n = 0;
    for (std::size_t k = 0; k < ref.size() && k < a.size(); ++k)
        if (ref[k] > 0.01 || a[k] > 0.01) s += (a[k] - ref[k]) * (a[k] - ref[k]), ++n;
    return n ? std::sqrt(s / n) : kNaN;
}

double theta_log_rms(const Map& theta, const Map& ref_theta, const Map& ref_eps) {
    double s = 0;
    int n = 0;
    for (std::size_t c = 0; c < ref_theta.v.size(); ++c)
        if (ref_eps.v[c] > 0.05 && ref_theta.v[c] > 0 && theta.v[c] > 0) {
            const double l = std::log(theta.v[c] / ref_theta.v[c]);
            s += l * l, ++n;
        }
    return n ? std::sqrt(s / n) : kNaN;
}

// Runs the jobs, `threads` at a time; the first failure is rethrown after all have stopped.
void run_jobs(const std::vector<std::function<void()>>& jobs, int threads) {
    std::atomic<std::size_t> next{0};
    std::exception_ptr failure;
    std::mutex mutex;
    auto worker = [&] {
        for (std::size_t k; (k = next++) < jobs.size();) {
            {
                std::lock_guard lock(mutex);
                if (failure) return;
            }
            try {
                jobs[k]();
            } catch (...) {
                std::lock_guard lock(mutex);
                if (!failure) failure = std::current_exception();
            }
        }
    };
    std::vector<std::thread> pool;
    for (int t = 0; t < std::max(1, threads); ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
}

// A run of the ensemble is reused on --resume when its folder holds the stamp of the same inputs.
bool reusable(const std::filesystem::path& dir, const std::string& hash, bool resume) {
    return resume && read_json(dir / "levels_run.json").value("hash", std::string()) == hash &&
           std::filesystem::exists(dir / "series.csv");
}
void stamp(const std::filesystem::path& dir, const std::string& hash) {
    write_file_atomic(dir / "levels_run.json", nlohmann::json{{"hash", hash}}.dump() + "\n");
}

// A CSV cell: no commas inside (core/csv has no quoting).
std::string cell(std::string text) {
    std::replace(text.begin(), text.end(), ',', ';');
    return text;
}

struct Level {
    std::string key, label;
    std::vector<std::filesystem::path> dirs;  // DPM: seeds; TFM: coarse, medium, fine (or one)
    std::vector<std::array<int, 2>> grids;
    std::vector<RunMetrics> runs;
    std::size_t dpm_grid_run = 0;  // TFM: the run on the DPM's grid
};

struct MetricSpec {
    std::string key, label, unit;
    double scale;  // display factor
    double RunMetrics::*field;
};

std::string fmt_value(double v, double scale) { return std::isfinite(v) ? fmt::format("{:.3g}", v * scale) : "n/a"; }

}  // namespace

std::vector<double> dpm_theta_map(const std::filesystem::path& dpm_dir) {
    const Hdf5File f = Hdf5File::open_read(dpm_dir / "averages.h5");
    return read_map(f, "/step_000000/theta_mean").v;
}

void run_levels_stage(const Case& c, Manifest& m, const RunOptions& o) {
    for (const char* needed : {"dpm", "tfm"})
        if (!c.root.has_table(needed))
            throw InputError(fmt::format("{}: the [levels] stage compares the DPM with the TFM and needs a [{}] table",
                                         c.file.string(), needed));
    const CaseTable& lt = c.root.table("levels");
    const CaseTable& dt = c.root.table("dpm");
    const CaseTable& tt = c.root.table("tfm");
    const auto out = o.stage_output("levels");
    std::filesystem::create_directories(out);
    const dpm::DpmScene scene = dpm::dpm_scene_from_case(dt);
    const int seeds = static_cast<int>(lt.integer("seeds")), grids = static_cast<int>(lt.integer("grids"));
    const bool with_standard = tt.has("closures") && std::filesystem::exists(o.stage_output("tfm") / "standard" / "series.csv");

    // The extra runs.
    Level dpm{"dpm", "DPM", {o.stage_output("dpm")}, {}, {}, 0};
    std::vector<std::function<void()>> jobs;
    for (int k = 1; k < seeds; ++k) {
        const auto dir = out / fmt::format("dpm_seed_{}", scene.seed + k);
        dpm.dirs.push_back(dir);
        CaseTable t = dt;
        t.set("seed", static_cast<std::int64_t>(t.integer("seed") + k));
        const std::string hash = hash_json({{"dpm", to_json(t)}, {"version", program_version()}});
        if (reusable(dir, hash, o.resume)) continue;
        jobs.push_back([t, dir, hash] {
            dpm::DpmScene s = dpm::dpm_scene_from_case(t);
            s.snapshot_interval = 0, s.checkpoint_interval = 0, s.threads = 1;
            std::filesystem::remove_all(dir);
            Manifest mm(dir, fmt::format("levels: DPM seed {}", s.seed));
            dpm::run_dpm_scene(s, dir, mm, false);
            mm.save();
            stamp(dir, hash);
        });
    }
    const int nx = static_cast<int>(tt.integer("nx")), nz = static_cast<int>(tt.integer("nz"));
    std::vector<std::array<int, 2>> grid_list{{nx, nz}};
    std::size_t dpm_grid_run = 0;
    int ratio = 2;
    if (grids == 3) {
        // The DPM's grid in the middle where its counts divide (by 2, else by 3); else it is the coarsest.
        if (nx % 2 == 0 && nz % 2 == 0) grid_list = {{nx / 2, nz / 2}, {nx, nz}, {2 * nx, 2 * nz}}, dpm_grid_run = 1;
        else if (nx % 3 == 0 && nz % 3 == 0) ratio = 3, grid_list = {{nx / 3, nz / 3}, {nx, nz}, {3 * nx, 3 * nz}}, dpm_grid_run = 1;
        else grid_list = {{nx, nz}, {2 * nx, 2 * nz}, {4 * nx, 4 * nz}};
    }
    std::vector<Level> tfms;
    for (const bool fitted : {true, false}) {
        if (!fitted && !with_standard) continue;
        const std::string key = !tt.has("closures") ? "tfm" : fitted ? "tfm_fitted" : "tfm_standard";
        Level l{key, !tt.has("closures") ? "TFM" : fitted ? "TFM fitted closures" : "TFM standard closures", {}, grid_list, {},
                dpm_grid_run};
        for (std::size_t g = 0; g < grid_list.size(); ++g) {
            if (g == dpm_grid_run) {
                l.dirs.push_back(fitted ? o.stage_output("tfm") : o.stage_output("tfm") / "standard");
                continue;
            }
            const auto dir = out / fmt::format("{}_{}x{}", key, grid_list[g][0], grid_list[g][1]);
            l.dirs.push_back(dir);
            CaseTable t = tt;
            if (!fitted) t.mutable_values().erase("closures");
            t.set("nx", static_cast<std::int64_t>(grid_list[g][0]));
            t.set("nz", static_cast<std::int64_t>(grid_list[g][1]));
            const std::string hash = hash_json({{"tfm", to_json(t)}, {"version", program_version()}});
            if (reusable(dir, hash, o.resume)) continue;
            jobs.push_back([t, dir, hash, fitted, cells = grid_list[g]] {
                std::filesystem::remove_all(dir);
                Manifest mm(dir, fmt::format("levels: TFM {} on {} x {}", fitted ? "fitted" : "standard", cells[0], cells[1]));
                tfm::run_tfm_scene(tfm::tfm_scene_from_case(t), dir, mm);
                mm.save();
                stamp(dir, hash);
            });
        }
        tfms.push_back(std::move(l));
    }
    spdlog::info("levels: {} extra runs ({} DPM seeds, TFM grids {}), {} at a time", jobs.size(), seeds - 1,
                 [&] {
                     std::vector<std::string> g;
                     for (const auto& x : grid_list) g.push_back(fmt::format("{}x{}", x[0], x[1]));
                     return join(g, ", ");
                 }(),
                 lt.integer("threads"));
    run_jobs(jobs, static_cast<int>(lt.integer("threads")));

    // DPM seeds: when each opened its jets.
    std::vector<double> openings;
    for (const auto& dir : dpm.dirs) {
        const auto man = read_json(dir / "manifest.json");
        const auto op = man.value("derived", nlohmann::json::object()).value("dpm", nlohmann::json::object()).value("jet_opening", nlohmann::json());
        openings.push_back(op.is_object() ? op.value("time_s", 0.0) : 0.0);
    }
    // Times after the jet opening. With jet_after_settling end_time and average_start count from it;
    // else from t = 0 (the fixed jet start is then the earliest jet's). The TFM's time 0 is the jet
    // opening when it starts from the DPM's bed (or the DPM settles); else its jets start as the DPM's.
    const double shift = scene.jet_after_settling ? 0.0 : openings.front();
    const double tfm_t0 = (tt.has("initial_state") || scene.jet_after_settling) ? 0.0 : openings.front();
    const double t_end = scene.end_time - shift;
    const auto asked = lt.reals("times");
    if (asked.size() != 2 || !(asked[0] > 0) || !(asked[1] > asked[0]))
        throw InputError(fmt::format("{}:{}: [levels] times needs two increasing positive times (s after the jet opens)",
                                     c.file.string(), lt.line("times")));
    const bool full_times = t_end >= asked[1] - 1e-9;
    const double t2 = std::min(asked[1], t_end), t1 = full_times ? asked[0] : std::min(asked[0], 0.5 * t2);
    const double win_a = std::max(0.0, scene.average_start - shift), win_b = t_end;
    const std::string times_rule =
        full_times ? fmt::format("{:.3g} s and {:.3g} s after the jet opens ([levels] times)", t1, t2)
                   : fmt::format("the scene ends {:.3g} s after the jet opens, so {:.3g} s and {:.3g} s instead of the "
                                 "[levels] times {:.3g} s and {:.3g} s", t_end, t1, t2, asked[0], asked[1]);
    Map dpm_eps_mean, dpm_theta_mean;
    std::vector<Map> seed_eps, seed_theta;
    for (std::size_t s = 0; s < dpm.dirs.size(); ++s) {
        const auto& dir = dpm.dirs[s];
        const double t0 = scene.jet_after_settling ? openings[s] : 0.0;
        RunMetrics r;
        series_metrics(read_series(dir / "series.csv", t0), t1, t2, win_a, win_b, r);
        const Hdf5File f = Hdf5File::open_read(dir / "averages.h5");
        r.eps = read_map(f, "/step_000000/eps_s_mean");
        r.theta = Map{r.eps.nx, r.eps.nz, dpm_theta_map(dir)};
        r.profile = row_profile(r.eps);
        seed_eps.push_back(r.eps), seed_theta.push_back(r.theta);
        dpm.runs.push_back(r);
    }
    dpm_eps_mean = seed_eps.front(), dpm_theta_mean = seed_theta.front();
    for (std::size_t c = 0; c < dpm_eps_mean.v.size(); ++c) {
        double e = 0, t = 0;
        for (std::size_t s = 0; s < seed_eps.size(); ++s) e += seed_eps[s].v[c], t += seed_theta[s].v[c];
        dpm_eps_mean.v[c] = e / seed_eps.size(), dpm_theta_mean.v[c] = t / seed_theta.size();
    }
    const auto dpm_profile = row_profile(dpm_eps_mean);
    for (auto& r : dpm.runs) {
        r.profile_rms = profile_rms(r.profile, dpm_profile);
        r.theta_log_rms = theta_log_rms(r.theta, dpm_theta_mean, dpm_eps_mean);
    }
    // TFM runs.
    for (auto& l : tfms)
        for (const auto& dir : l.dirs) {
            RunMetrics r;
            series_metrics(read_series(dir / "series.csv", tfm_t0), t1, t2, win_a, win_b, r);
            auto [eps, theta] = tfm_time_means(dir / "fields.h5", win_a + tfm_t0, win_b + tfm_t0);
            r.eps = remap(eps, dpm_eps_mean.nx, dpm_eps_mean.nz);
            r.theta = remap(theta, dpm_eps_mean.nx, dpm_eps_mean.nz);
            r.profile = row_profile(r.eps);
            r.profile_rms = profile_rms(r.profile, dpm_profile);
            r.theta_log_rms = theta_log_rms(r.theta, dpm_theta_mean, dpm_eps_mean);
            l.runs.push_back(std::move(r));
        }

    const std::vector<MetricSpec> specs{
        {"bubble_diameter_t1", fmt::format("bubble diameter at t = {:.3g} s", t1), "mm", 1e3, &RunMetrics::d1},
        {"bubble_diameter_t2", fmt::format("bubble diameter at t = {:.3g} s", t2), "mm", 1e3, &RunMetrics::d2},
        {"rise_velocity", fmt::format("bubble rise velocity over [{:.3g}, {:.3g}] s", t1, t2), "m/s", 1.0, &RunMetrics::rise},
        {"bed_expansion", "bed expansion (mean height / height at the jet opening - 1)", "%", 100.0, &RunMetrics::expansion},
        {"dp_mean", "pressure drop, mean over the window", "Pa", 1.0, &RunMetrics::dp_mean},
        {"dp_std", "pressure drop, standard deviation over the window", "Pa", 1.0, &RunMetrics::dp_std},
        {"eps_profile_rms", "time-averaged eps_s profile: RMS difference from the DPM", "-", 1.0, &RunMetrics::profile_rms},
        {"theta_log_rms", "granular temperature map: RMS of ln(Theta_TFM / theta_DPM)", "-", 1.0, &RunMetrics::theta_log_rms}};
    // Metrics that are themselves a difference from the DPM: the DPM's value is 0, its spread the seeds' own.
    auto is_difference = [](const std::string& key) { return key == "eps_profile_rms" || key == "theta_log_rms"; };

    nlohmann::json metrics = nlohmann::json::object();
    std::string table = "quantity,unit,DPM,";
    for (const auto& l : tfms) table += cell(l.label) + "," + cell(l.label) + " - DPM,";
    table += "closer\n";
    int fitted_closer = 0, standard_closer = 0, unresolved = 0;
    std::vector<std::string> verdict_lines;
    for (const auto& spec : specs) {
        nlohmann::json mj;
        mj["label"] = spec.label;
        mj["unit"] = spec.unit;
        mj["scale_to_unit"] = spec.scale;
        std::vector<double> dv;
        for (const auto& r : dpm.runs) dv.push_back(r.*spec.field);
        std::vector<double> finite;
        for (double x : dv)
            if (std::isfinite(x)) finite.push_back(x);
        double mean = kNaN, spread = kNaN;
        if (!finite.empty()) {
            mean = std::accumulate(finite.begin(), finite.end(), 0.0) / finite.size();
            double v = 0;
            for (double x : finite) v += (x - mean) * (x - mean);
            spread = finite.size() > 1 ? std::sqrt(v / (finite.size() - 1)) : kNaN;
        }
        const double ref = is_difference(spec.key) ? 0.0 : mean;
        if (is_difference(spec.key)) spread = mean, mean = 0.0;  // the seeds' own scatter about their mean
        nlohmann::json seeds_json = nlohmann::json::array();
        for (double x : dv) seeds_json.push_back(number(x));
        mj["dpm"] = {{"value", number(mean)}, {"spread", number(spread)}, {"seeds", seeds_json},
                     {"spread_is", is_difference(spec.key) ? "RMS of each seed about the seed mean, averaged over the seeds"
                                                           : "sample standard deviation over the seeds"}};
        std::string row = fmt::format("{},{},{} ± {},", cell(spec.label), spec.unit, fmt_value(mean, spec.scale), fmt_value(spread, spec.scale));
        std::vector<double> errors, uncertainties;
        for (const auto& l : tfms) {
            std::vector<double> gv;
            nlohmann::json gj = nlohmann::json::array();
            for (std::size_t g = 0; g < l.runs.size(); ++g) {
                gv.push_back(l.runs[g].*spec.field);
                gj.push_back({{"nx", l.grids[g][0]}, {"nz", l.grids[g][1]}, {"value", number(gv.back())}});
            }
            const double value = gv[l.dpm_grid_run];
            double u = kNaN;
            nlohmann::json rj = nullptr;
            std::string status = "one grid";
            if (gv.size() == 3 && std::all_of(gv.begin(), gv.end(), [](double x) { return std::isfinite(x); })) {
                const Richardson rr = richardson(gv[0], gv[1], gv[2], ratio);
                status = rr.status;
                if (rr.converged) u = std::fabs(rr.extrapolated - value);
                else u = *std::max_element(gv.begin(), gv.end()) - *std::min_element(gv.begin(), gv.end());
                rj = {{"converged", rr.converged}, {"status", rr.status}, {"order", number(rr.converged ? rr.order : kNaN)},
                      {"extrapolated", number(rr.converged ? rr.extrapolated : kNaN)}};
            }
            const double err = value - ref;
            errors.push_back(err);
            uncertainties.push_back(u);
            mj[l.key] = {{"value", number(value)}, {"uncertainty", number(u)},
                         {"uncertainty_is", status == "monotone" || status == "grid-independent"
                                                ? "distance of the DPM-grid value from the Richardson extrapolation"
                                                : status == "one grid" ? "none (one grid)" : "spread of the three grids (Richardson does not converge: " + status + ")"},
                         {"grids", gj}, {"richardson", rj}, {"minus_dpm", number(err)},
                         {"relative_to_dpm", number(ref != 0 && std::isfinite(ref) ? err / ref : kNaN)}};
            row += fmt::format("{} ± {}{},{},", fmt_value(value, spec.scale), fmt_value(u, spec.scale),
                               status == "monotone" || status == "grid-independent" || status == "one grid" ? "" : " (grids: " + status + ")",
                               fmt_value(err, spec.scale));
        }
        std::string closer = "-";
        if (errors.size() == 2 && std::isfinite(errors[0]) && std::isfinite(errors[1])) {
            const double ef = std::fabs(errors[0]), es = std::fabs(errors[1]);
            const double u = std::hypot(std::isfinite(uncertainties[0]) ? uncertainties[0] : 0.0,
                                        std::isfinite(uncertainties[1]) ? uncertainties[1] : 0.0);
            const bool resolved = std::fabs(ef - es) > u;
            closer = ef < es ? "fitted" : ef > es ? "standard" : "equal";
            mj["closer"] = closer;
            mj["resolved"] = resolved;
            mj["closer_by"] = number(std::fabs(ef - es));
            if (closer == "fitted") ++fitted_closer;
            if (closer == "standard") ++standard_closer;
            if (!resolved) ++unresolved;
            const std::string rel = std::isfinite(ref) && ref != 0
                                        ? fmt::format(" ({:.1f} % of the DPM's value)", 100.0 * std::fabs(ef - es) / std::fabs(ref))
                                        : "";
            verdict_lines.push_back(fmt::format("{}: {} closer by {} {}{}{}", spec.label, closer, fmt_value(std::fabs(ef - es), spec.scale),
                                                spec.unit, rel, resolved ? "" : ", within the TFM's grid uncertainty"));
            closer += resolved ? "" : " (unresolved)";
        }
        row += closer + "\n";
        table += row;
        metrics[spec.key] = mj;
    }
    std::string verdict;
    if (tfms.size() == 2) {
        verdict = fmt::format("Of {} metrics the TFM with the fitted closures is closer to the DPM in {}, the standard closures in {}"
                              " ({} of them within the TFM's grid uncertainty).",
                              specs.size(), fitted_closer, standard_closer, unresolved);
        const auto& d2 = metrics["bubble_diameter_t2"];
        if (d2["dpm"]["value"].is_number() && d2["tfm_fitted"]["value"].is_number()) {
            const double rel = d2["tfm_fitted"]["relative_to_dpm"].is_number() ? d2["tfm_fitted"]["relative_to_dpm"].get<double>() : kNaN;
            verdict += fmt::format(" Bubble diameter at {:.3g} s: TFM fitted {} against the DPM's {}{}.", t2,
                                   fmt_value(d2["tfm_fitted"]["value"].get<double>(), 1e3) + " mm",
                                   fmt_value(d2["dpm"]["value"].get<double>(), 1e3) + " mm",
                                   std::isfinite(rel) ? fmt::format(" ({:+.0f} %; the goal at seed scale: within 15 %)", 100 * rel)
                                                      : std::string(" (no bubble in the bed then at one of the levels)"));
        }
    }
    nlohmann::json grids_json = nlohmann::json::array();
    for (const auto& g : grid_list) grids_json.push_back({g[0], g[1]});
    nlohmann::json seeds_json = nlohmann::json::array();
    for (int k = 0; k < seeds; ++k) seeds_json.push_back(scene.seed + k);
    nlohmann::json j = {{"times_s", {t1, t2}}, {"times_rule", times_rule}, {"time_origin", "the jet opening at each level"},
                        {"averaging_window_s", {win_a, win_b}},
                        {"dpm", {{"seeds", seeds_json}, {"jet_opening_s", openings}, {"folders", nlohmann::json::array()}}},
                        {"tfm_grids", grids_json}, {"tfm_grid_ratio", ratio}, {"tfm_dpm_grid", {nx, nz}},
                        {"metrics", metrics},
                        {"verdict", {{"fitted_closer", fitted_closer}, {"standard_closer", standard_closer},
                                     {"unresolved", unresolved}, {"text", verdict}, {"per_metric", verdict_lines}}}};
    // Folders relative to the run folder (the stage writes into its staging folder, which becomes levels/).
    for (std::size_t k = 0; k < dpm.dirs.size(); ++k)
        j["dpm"]["folders"].push_back(k == 0 ? std::string("dpm") : "levels/" + dpm.dirs[k].filename().string());
    write_file_atomic(out / "levels.json", j.dump(1) + "\n");
    write_file_atomic(out / "levels_table.csv", table);
    m.add_file(std::filesystem::relative(out / "levels.json", m.run_dir()).string(), "the verdict: every level metric with its uncertainty");
    m.add_file(std::filesystem::relative(out / "levels_table.csv", m.run_dir()).string(), "the verdict as a table (report)");
    m.set_derived("levels", {{"verdict", verdict}, {"times_s", {t1, t2}}, {"seeds", seeds}, {"grids", grids_json}});
    spdlog::info("levels: {}", verdict);
}

}  // namespace mlf
