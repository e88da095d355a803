"""Level comparison of a pipeline run: the DPM against the TFM on the same scene, the TFM with the
fitted KTGF closures against the TFM with the standard ones, and the speed against accuracy of
every level.

usage: levels_compare.py RUN_DIR OUT_DIR

Reads (each optional; what is missing is left out of the charts and named in levels_notes.txt):
  RUN_DIR/dpm/series.csv, RUN_DIR/dpm/averages.h5     (time series; time-averaged cell fields)
  RUN_DIR/tfm/series.csv, RUN_DIR/tfm/fields.h5       (TFM with the closures of the case)
  RUN_DIR/tfm/standard/series.csv, .../fields.h5      (the same TFM scene with standard closures)
  RUN_DIR/manifest.json                               (wall time of each stage)
Writes OUT_DIR/levels_*.png and OUT_DIR/levels_summary.csv (one row per level and quantity).

Bubble diameter: the equivalent diameter of the largest connected region of porosity above 0.8,
as both solvers report it. Time averages are taken over the samples at t >= t_avg, half the
simulated time, so the start-up transient is not averaged in.
"""
import csv
import json
import math
import os
import sys
import textwrap

import numpy as np

import mlfplot
from mlfplot import plt

try:
    import h5py
except ImportError:  # python3-h5py is in setup.sh; without it the maps are skipped, not faked
    h5py = None

G = 9.81
# The DPM's granular temperature compared with the TFM's Θ: the field of averages.h5 that
# workflows/levels.cpp dpm_theta_map() reads too (the ensemble θ_e, bin bias removed). Switch both together.
DPM_THETA_FIELD = "theta_mean"


read_series = mlfplot.read_csv_columns


def column(series, *candidates):
    """The first column whose name starts with one of the candidates (names carry units)."""
    for c in candidates:
        for key in series:
            if key == c or key.startswith(c + "_"):
                return series[key]
    return None


def field_steps(path):
    """[(time, {name: array[z][x]})] of a FieldSeriesWriter file (one cell through the depth)."""
    if h5py is None or not os.path.exists(path):
        return []
    out = []
    with h5py.File(path, "r") as f:
        x = np.array(f["grid/x"]) if "grid/x" in f else None
        z = np.array(f["grid/z"]) if "grid/z" in f else None
        for name in sorted(k for k in f.keys() if k.startswith("step_")):
            g = f[name]
            t = float(g.attrs["time"]) if "time" in g.attrs else float(len(out))
            data = {}
            for k in g.keys():
                a = np.array(g[k])
                if a.ndim >= 3:
                    a = a.mean(axis=1)  # average over y (one cell in pseudo-2D)
                data[k] = a
            out.append((t, data))
    return [(t, d, x, z) for t, d in out]


def time_average(steps, name, t_avg):
    picked = [d[name] for t, d, _, _ in steps if t >= t_avg and name in d]
    if not picked:
        return None
    return np.mean(picked, axis=0)


def grid_of(steps):
    if not steps:
        return None, None
    _, _, x, z = steps[0]
    return x, z


def wall_times(run_dir):
    path = os.path.join(run_dir, "manifest.json")
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        m = json.load(f)
    times = {}
    for s in m.get("derived", {}).get("stages", []):
        # a cached stage: the wall time of the run that computed it, from its own manifest
        own = stage_manifest(run_dir, s["stage"]).get("wall_times_s", {}).get(s["stage"])
        times[s["stage"]] = own if own else s.get("wall_s", 0.0)
    return times


# Sangani & Acrivos (1982) series for Stokes flow through simple-cubic arrays, K = F_t = sum q_s chi^s,
# chi = (phi/(pi/6))^(1/3); coefficients as listed in docs/physics/lbm.md §3 (the waLBerla drag
# tests). Within 0.1 % of Zick & Homsy up to phi = 0.216; used below phi = 0.25 only.
SANGANI_ACRIVOS_Q = [
    1.000000, 1.418649, 2.012564, 2.331523, 2.564809, 2.584787, 2.873609, 3.340163, 3.536763, 3.504092,
    3.253622, 2.689757, 2.037769, 1.809341, 1.877347, 1.534685, 0.9034708, 0.2857896, -0.5512626, -1.278724,
    1.013350, 5.492491, 4.615388, -0.5736023, -2.865924, -4.709215, -6.870076, 0.1455304, 12.51891, 9.742811,
    -5.566269]
SERIES_PHI_MAX = 0.25


def sangani_acrivos(phi):
    chi = (phi / (math.pi / 6.0)) ** (1.0 / 3.0)
    return sum(q * chi ** k for k, q in enumerate(SANGANI_ACRIVOS_Q))


def lbm_accuracy(run_dir):
    """(wall_s, relative error) of the campaign's Stokes points on simple-cubic arrays at phi < 0.25."""
    man = stage_manifest(run_dir, "lbm")
    case = man.get("case", {})
    if case.get("arrays", ["sc"]) != ["sc"]:
        return []
    name = case.get("table", "drag_table")
    s = read_series(os.path.join(run_dir, "lbm", name + ".csv"))
    if s is None or "F_t" not in s:
        return []
    out = []
    target = s.get("re_target", s["re"])  # a Stokes point's measured Re is small but not zero
    for phi, re, ft, wall in zip(s["phi"], target, s["F_t"], s["wall_s"]):
        if re == 0.0 and 0.0 < phi <= SERIES_PHI_MAX:
            out.append((float(wall), abs(ft / sangani_acrivos(phi) - 1.0), float(phi)))
    return out


def stage_manifest(run_dir, stage):
    path = os.path.join(run_dir, stage, "manifest.json")
    if os.path.exists(path):
        with open(path) as f:
            return json.load(f)
    return {}


def jet_opening(run_dir, dpm_dir=None):
    """DPM time at which the jets opened (derived.dpm.jet_opening of its manifest), 0 if unknown."""
    path = os.path.join(dpm_dir or os.path.join(run_dir, "dpm"), "manifest.json")
    if not os.path.exists(path):
        return 0.0
    with open(path) as f:
        op = json.load(f).get("derived", {}).get("dpm", {}).get("jet_opening")
    return float(op["time_s"]) if isinstance(op, dict) and op.get("time_s") is not None else 0.0


def tfm_opening(run_dir):
    """TFM time at which the jets opened: 0 when it starts from the DPM's bed, else the DPM's fixed start."""
    d = stage_manifest(run_dir, "tfm").get("derived", {}).get("tfm", {}).get("initial_state", {})
    if isinstance(d, dict) and d.get("kind", "").startswith("DPM"):
        return 0.0
    return jet_opening(run_dir)


def levels_json(run_dir):
    path = os.path.join(run_dir, "levels", "levels.json")
    if os.path.exists(path):
        with open(path) as f:
            return json.load(f)
    return {}


def shifted(series, t0):
    out = dict(series)
    t = column(series, "time", "t")
    if t is not None:
        out["time_s"] = t - t0
    return out


def nearest_step(steps, t):
    if not steps:
        return None
    return min(steps, key=lambda st: abs(st[0] - t))


def shape_chart(run_dir, levels, out_dir, notes):
    """Porosity maps at the last two DPM snapshot times, for the DPM and each TFM."""
    dpm = field_steps(os.path.join(run_dir, "dpm", "fields.h5"))
    if len(dpm) < 2:
        notes.append("bubble shape: the DPM wrote fewer than two gas snapshots ([dpm.output] snapshot_interval)")
        return
    t0, t0_tfm = jet_opening(run_dir), tfm_opening(run_dir)
    dpm = [(t - t0, d, x, z) for t, d, x, z in dpm if t >= t0 - 1e-9]
    if len(dpm) < 2:
        notes.append("bubble shape: fewer than two DPM gas snapshots after the jet opened")
        return
    wanted = levels_json(run_dir).get("times_s") or [dpm[len(dpm) // 2][0], dpm[-1][0]]
    times = sorted({nearest_step(dpm, t)[0] for t in wanted})
    columns = [("DPM", lambda t: (lambda st: None if st is None else (st[0], st[1].get("eps_g"), st[2], st[3]))(
        nearest_step(dpm, t)))]
    for name in ("TFM fitted closures", "TFM standard closures"):
        steps = [(t - t0_tfm, d, x, z) for t, d, x, z in field_steps(levels[name][1])]
        if steps:
            columns.append((name, lambda t, steps=steps: (lambda st: None if st is None else (
                st[0], None if "eps_s" not in st[1] else 1.0 - st[1]["eps_s"], st[2], st[3]))(nearest_step(steps, t))))
    fig, axes = plt.subplots(len(times), len(columns), figsize=(2.6 * len(columns) + 1.2, 4.2 * len(times)),
                             squeeze=False, sharey=True)
    im = None
    for i, t in enumerate(times):
        for j, (name, get) in enumerate(columns):
            a = axes[i][j]
            st = get(t)
            if st is None or st[1] is None:
                a.set_visible(False)
                continue
            tt, eps, x, z = st
            eps = np.squeeze(eps)
            im = a.imshow(eps, origin="lower", extent=(x[0], x[-1], z[0], z[-1]), vmin=0.35, vmax=1.0,
                          cmap="viridis")
            a.contour(np.linspace(x[0], x[-1], eps.shape[1]), np.linspace(z[0], z[-1], eps.shape[0]), eps, levels=[0.8],
                      colors="w", linewidths=0.8)
            a.set_title(f"{name}\n{tt:.3f} s after the jet opens", fontsize=8)
            a.set_xlabel("x [m]")
            a.grid(False)
        axes[i][0].set_ylabel("z [m]")
    fig.subplots_adjust(hspace=0.35, wspace=0.15, top=0.9, right=0.8)
    if im is not None:
        cax = fig.add_axes([0.85, 0.3, 0.025, 0.4])
        cax.grid(False)
        fig.colorbar(im, cax=cax, label="gas porosity ε [-] (white: ε = 0.8, the bubble contour)")
    fig.suptitle("Bubble shape: DPM against TFM at the same times after the jet opens", fontsize=10)
    path = os.path.join(out_dir, "levels_bubble_shape.png")
    tmp = os.path.join(out_dir, ".levels_bubble_shape.tmp.png")
    fig.savefig(tmp)  # no tight_layout: the shared colour bar spans the panels
    plt.close(fig)
    os.replace(tmp, path)
    print(path)


def error_grid_chart(lj, out_dir, notes):
    """Error of every metric against the DPM, per TFM grid and closure set (levels.json)."""
    metrics = lj.get("metrics", {})
    sets = [k for k in ("tfm_fitted", "tfm_standard", "tfm") if any(k in m for m in metrics.values())]
    if not metrics or not sets:
        notes.append("error against grid and closures: no levels.json (the [levels] stage)")
        return
    names = list(metrics)
    fig, axes = plt.subplots(2, (len(names) + 1) // 2, figsize=(3.0 * ((len(names) + 1) // 2), 6.2), squeeze=False)
    for a, key in zip(axes.flat, names):
        m = metrics[key]
        dpm = m["dpm"]
        ref = dpm.get("value")
        diff = key in ("eps_profile_rms", "theta_log_rms")
        scale = m.get("scale_to_unit", 1.0)
        for i, k in enumerate(sets):
            if k not in m:
                continue
            cells = [g["nx"] * g["nz"] for g in m[k]["grids"]]
            vals = [g["value"] for g in m[k]["grids"]]
            pts = [(c, v) for c, v in zip(cells, vals) if v is not None and ref is not None]
            if not pts:
                continue
            err = [(v - ref) * scale for _, v in pts]
            a.plot([c for c, _ in pts], err, marker="o", label=k.replace("tfm_", "TFM "), **mlfplot.style_for(i))
        if dpm.get("spread") is not None:
            band = dpm["spread"] * scale
            a.axhspan(-band if not diff else 0, band, color="0.85", zorder=0, label="DPM seed spread")
        a.axhline(0.0, color="0.4", lw=0.6)
        a.set_xscale("log")
        a.set_title(textwrap.fill(m["label"], 38), fontsize=7)
        a.set_xlabel("TFM cells", fontsize=7)
        a.set_ylabel(("" if diff else "TFM − DPM ") + f"[{m['unit']}]", fontsize=7)
        a.tick_params(labelsize=6)
    for a in list(axes.flat)[len(names):]:
        a.set_visible(False)
    axes.flat[0].legend(fontsize=6)
    fig.suptitle("Error against the DPM by TFM grid and closure set (grey: the DPM's own seed spread)", fontsize=9)
    mlfplot.save(fig, os.path.join(out_dir, "levels_error_grid.png"))


def main():
    run_dir, out_dir = sys.argv[1], sys.argv[2]
    os.makedirs(out_dir, exist_ok=True)
    notes = []
    levels = {
        "DPM": (os.path.join(run_dir, "dpm", "series.csv"), os.path.join(run_dir, "dpm", "averages.h5")),
        "TFM fitted closures": (os.path.join(run_dir, "tfm", "series.csv"), os.path.join(run_dir, "tfm", "fields.h5")),
        "TFM standard closures": (os.path.join(run_dir, "tfm", "standard", "series.csv"),
                                  os.path.join(run_dir, "tfm", "standard", "fields.h5")),
    }
    series = {k: read_series(v[0]) for k, v in levels.items()}
    t0_dpm, t0_tfm = jet_opening(run_dir), tfm_opening(run_dir)
    for k in series:
        if series[k] is not None:
            series[k] = shifted(series[k], t0_dpm if k == "DPM" else t0_tfm)
    # the DPM's other seeds (the levels stage)
    seeds = []
    lj = levels_json(run_dir)
    for folder in lj.get("dpm", {}).get("folders", [])[1:]:
        s_ = read_series(os.path.join(run_dir, folder, "series.csv"))
        if s_ is not None:
            seeds.append((folder, shifted(s_, jet_opening(run_dir, os.path.join(run_dir, folder)))))
    for k, s in series.items():
        if s is None:
            notes.append(f"{k}: no time series ({levels[k][0]} missing)")
    series = {k: s for k, s in series.items() if s is not None}
    if not series:
        with open(os.path.join(out_dir, "levels_notes.txt"), "w") as f:
            f.write("\n".join(notes) + "\n")
        return

    end_time = max(float(column(s, "time", "t")[-1]) for s in series.values())
    t_avg = lj.get("averaging_window_s", [0.5 * end_time])[0]
    summary = []

    # 1. bubble diameter against time, every level
    fig, ax = plt.subplots()
    for i, (name, s) in enumerate(series.items()):
        t, db = column(s, "time", "t"), column(s, "d_b", "bubble_d", "bubble_diameter")
        if t is None or db is None:
            notes.append(f"{name}: the series has no bubble diameter column")
            continue
        ax.plot(t, 1e3 * db, label=name, **mlfplot.style_for(i))
        if name == "DPM":
            for folder, s_ in seeds:
                ax.plot(column(s_, "time", "t"), 1e3 * column(s_, "d_b"), color=mlfplot.style_for(i)["color"], lw=0.8,
                        alpha=0.5, label=f"DPM {os.path.basename(folder).replace('dpm_', '').replace('_', ' ')}")
        summary.append((name, "bubble_diameter_end_m", db[-1]))
        summary.append((name, "bubble_diameter_max_m", float(np.max(db))))
    for tt in lj.get("times_s", []):
        ax.axvline(tt, color="0.6", ls=":", lw=0.8)
    ax.set_xlim(left=-0.01)
    ax.set_xlabel("time after the jet opens [s]")
    ax.set_ylabel("largest bubble: own equivalent diameter [mm]\n(jet channel cut off)")
    ax.set_title("Bubble size: DPM against TFM on the same scene")
    ax.legend()
    mlfplot.save(fig, os.path.join(out_dir, "levels_bubble_diameter.png"))

    # 2. pressure drop against time, with the bed weight per area where a level reports it
    fig, ax = plt.subplots()
    for i, (name, s) in enumerate(series.items()):
        t, dp = column(s, "time", "t"), column(s, "dp", "pressure_drop")
        if t is None or dp is None:
            continue
        ax.plot(t, dp, label=name, **mlfplot.style_for(i))
        late = dp[t >= t_avg]
        if late.size:
            summary.append((name, "pressure_drop_mean_Pa", float(np.mean(late))))
    ax.axhline(0.0, color="0.5", lw=0.6)
    ax.set_xlim(left=-0.01)
    ax.set_xlabel("time after the jet opens [s]")
    ax.set_ylabel("pressure drop over the bed [Pa]")
    ax.set_title("Pressure drop: DPM against TFM")
    ax.legend()
    mlfplot.save(fig, os.path.join(out_dir, "levels_pressure_drop.png"))

    # 3. time-averaged solids fraction and granular temperature maps side by side
    maps = {}
    dpm_steps = field_steps(levels["DPM"][1])
    if dpm_steps:
        maps["DPM"] = (time_average(dpm_steps, "eps_s_mean", -1.0), time_average(dpm_steps, DPM_THETA_FIELD, -1.0),
                       grid_of(dpm_steps))
    elif "DPM" in series:
        notes.append("DPM: no averages.h5 (time-averaged fields) to map")
    for name in ("TFM fitted closures", "TFM standard closures"):
        steps = field_steps(levels[name][1])
        if steps:
            steps = [(t - t0_tfm, d, x, z) for t, d, x, z in steps]
            maps[name] = (time_average(steps, "eps_s", t_avg), time_average(steps, "theta", t_avg), grid_of(steps))
    if maps:
        fig, axes = plt.subplots(2, len(maps), figsize=(3.2 * len(maps) + 1.0, 7.5), squeeze=False)
        for j, (name, (eps, theta, (x, z))) in enumerate(maps.items()):
            for row, (val, label, cmap) in enumerate(
                    ((eps, "solids fraction ε_s [-]", "viridis_r"),
                     (theta, "log10 granular temperature Θ [m²/s²]", "magma"))):
                a = axes[row][j]
                if val is None:
                    a.set_visible(False)
                    continue
                val = np.squeeze(val)
                shown = val
                if row == 1:  # Θ spans decades: log scale, over the cells that hold solids
                    with np.errstate(divide="ignore", invalid="ignore"):
                        shown = np.where((np.squeeze(eps) > 0.05) & (val > 0), np.log10(val), np.nan)
                finite = shown[np.isfinite(shown)]
                vmin, vmax = (float(np.min(finite)), float(np.max(finite))) if finite.size else (0.0, 1.0)
                if vmax <= vmin:
                    vmax = vmin + 1e-12 + 1e-6 * abs(vmin)
                extent = None if x is None else (x[0], x[-1], z[0], z[-1])
                im = a.imshow(shown, origin="lower", extent=extent, aspect="equal", vmin=vmin, vmax=vmax, cmap=cmap)
                a.set_title(f"{name}\n{label.split(' [')[0]}", fontsize=8)
                a.set_xlabel("x [m]")
                a.set_ylabel("z [m]")
                a.grid(False)
                fig.colorbar(im, ax=a, label=label, shrink=0.8)
                if row == 0:
                    summary.append((name, "eps_s_time_mean_max", float(np.nanmax(val))))
                else:
                    summary.append((name, "theta_time_mean_m2_s2", float(np.nanmean(val))))
        fig.suptitle(f"Time-averaged fields from {t_avg:.3g} s after the jet opens (DPM: ensemble θ_e)\n"
                     "each panel on its own colour scale", fontsize=9)
        mlfplot.save(fig, os.path.join(out_dir, "levels_time_averaged_maps.png"))

    # 3b. bubble shape: porosity of the DPM snapshots against the TFM fields at the same times
    shape_chart(run_dir, levels, out_dir, notes)
    # 3c. the verdict's metrics against grid and closure set
    error_grid_chart(lj, out_dir, notes)

    # 4. speed against accuracy across the levels: wall time against the deviation of the
    #    bubble diameter from the DPM's (the level below the TFM) and of the mean pressure drop
    #    from the bed weight per area where the stage reports it
    times = wall_times(run_dir)
    ref = dict((q, v) for n, q, v in summary if n == "DPM")
    fig, ax = plt.subplots()
    plotted = False
    for i, name in enumerate(series):
        stage = "dpm" if name == "DPM" else "tfm"
        wall = times.get(stage)
        if wall is None:
            continue
        if name == "TFM standard closures":
            wall = stage_manifest(run_dir, "tfm").get("derived", {}).get("tfm_standard", {}).get("wall_s", wall)
        elif name == "TFM fitted closures":
            wall = stage_manifest(run_dir, "tfm").get("derived", {}).get("tfm", {}).get("wall_s", wall)
        mine = dict((q, v) for n, q, v in summary if n == name)
        if name != "DPM" and "bubble_diameter_max_m" in ref and "bubble_diameter_max_m" in mine and ref["bubble_diameter_max_m"] > 0:
            dev = abs(mine["bubble_diameter_max_m"] / ref["bubble_diameter_max_m"] - 1.0)
            ax.scatter([wall], [100 * dev], s=60, label=f"{name}: bubble size vs DPM", **{"color": mlfplot.style_for(i)["color"]})
            summary.append((name, "bubble_size_deviation_from_dpm", dev))
            summary.append((name, "wall_s", wall))
            plotted = True
        elif name == "DPM":
            summary.append((name, "wall_s", wall))
    lbm_points = lbm_accuracy(run_dir)
    if lbm_points:
        ax.scatter([p[0] for p in lbm_points], [100 * p[1] for p in lbm_points], marker="s", color="0.3",
                   label="LBM point: F_t vs Sangani–Acrivos series (SC, Stokes, φ ≤ 0.25)")
        for wall, err, phi in lbm_points:
            summary.append((f"LBM SC phi={phi:.3g}", "stokes_error_vs_sangani_acrivos", err))
            summary.append((f"LBM SC phi={phi:.3g}", "wall_s", wall))
        plotted = True
    if plotted:
        if "DPM" in series and times.get("dpm"):
            ax.axvline(times["dpm"], color="0.4", linestyle=":", label="DPM wall time (the reference level)")
        ax.set_xscale("log")
        ax.set_xlabel("wall time of the level's run [s]")
        ax.set_ylabel("relative deviation from the level's reference [%]")
        ax.set_title("Speed against accuracy across levels\n(LBM: the series solution; TFM: the DPM bubble)")
        ax.legend()
        mlfplot.save(fig, os.path.join(out_dir, "levels_speed_accuracy.png"))
    else:
        plt.close(fig)
        notes.append("speed against accuracy across levels: needs both the DPM and a TFM bubble series")

    with open(os.path.join(out_dir, "levels_summary.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["level", "quantity", "value"])
        for row in summary:
            w.writerow([row[0], row[1], f"{row[2]:.6g}" if isinstance(row[2], float) and math.isfinite(row[2]) else row[2]])
    if notes:
        with open(os.path.join(out_dir, "levels_notes.txt"), "w") as f:
            f.write("\n".join(notes) + "\n")


if __name__ == "__main__":
    main()
