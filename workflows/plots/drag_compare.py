"""Charts of the drag-law comparison written by `mlf drag compare` (usage: drag_compare.py RUN_DIR [BENCH_JSON]).

Reads RUN_DIR/drag_vs_phi.csv and RUN_DIR/drag_vs_re.csv; with data (RUN_DIR/drag_data.csv,
deviation_points.csv, deviation_summary.csv) it adds the data with error bars to the curves and
draws the map of each law's relative deviation over (phi, Re); with BENCH_JSON (Google Benchmark
output of bench_drag_laws) it draws the cost of one evaluation against the RMS deviation.
Writes RUN_DIR/plots/*.png and prints each path. Faint parts of a curve lie outside the law's
declared validity range (for a fitted law: outside the hull of its table's points). A fitted
law's curves are shaded with a ±1σ band from the covariance of its parameters (column F_d_sigma,
delta method).
"""
import csv
import json
import math
import os
import sys
from collections import OrderedDict

import mlfplot
from mlfplot import plt


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def group(rows, *keys):
    out = OrderedDict()
    for r in rows:
        out.setdefault(tuple(r[k] for k in keys), []).append(r)
    return out


def sigmas(rows, scale=None):
    """F_d_sigma of each row (NaN where absent), times scale(row) if given."""
    out = []
    for r in rows:
        try:
            s = float(r.get("F_d_sigma", "nan"))
        except ValueError:
            s = float("nan")
        out.append(s * scale(r) if scale else s)
    return out


def plot_curve(ax, xs, ys, extrap, label, style, sigma=None):
    """Full line inside the law's validity range, faint line outside it (extrapolated); a shaded
    ±1σ band where sigma is given and positive (a fitted law's parameter covariance)."""
    nan = float("nan")
    if sigma is not None and any(s > 0 for s in sigma if s == s):
        lo = [y - s if s == s and s > 0 else nan for y, s in zip(ys, sigma)]
        hi = [y + s if s == s and s > 0 else nan for y, s in zip(ys, sigma)]
        ax.fill_between(xs, lo, hi, color=style["color"], alpha=0.22, linewidth=0,
                        label=f"{label} ±1σ (parameter covariance)")
    inside = [y if not e else nan for y, e in zip(ys, extrap)]
    outside = [y if e else nan for y, e in zip(ys, extrap)]
    # Join the two pieces where they meet so the curve stays continuous.
    for i in range(1, len(ys)):
        if extrap[i] != extrap[i - 1]:
            outside[i] = ys[i]
            outside[i - 1] = ys[i - 1]
    ax.plot(xs, inside, label=label, color=style["color"], linestyle=style["linestyle"], linewidth=1.7)
    ax.plot(xs, outside, color=style["color"], linestyle=style["linestyle"], linewidth=1.0, alpha=0.35)


def read_data(run_dir):
    path = os.path.join(run_dir, "drag_data.csv")
    return read(path) if os.path.exists(path) else []


def plot_data(ax, rows, x_key, y_of, err_of):
    """The data points with their 1-sigma error bars (none when the table has no sigma)."""
    if not rows:
        return
    xs = [float(r[x_key]) for r in rows]
    ys = [y_of(r) for r in rows]
    errs = [err_of(r) for r in rows]
    ax.errorbar(xs, ys, yerr=errs if any(e > 0 for e in errs) else None, fmt="o", color="black", markersize=4,
                capsize=2.5, elinewidth=1.0, label="data (1σ)", zorder=5)


def same(a, b):
    return a != "nan" and b != "nan" and abs(float(a) - float(b)) <= 1e-9 * max(1.0, abs(float(b)))


def deviation_maps(run_dir, plots):
    points = read(os.path.join(run_dir, "deviation_points.csv"))
    summary = {r["law"]: r for r in read(os.path.join(run_dir, "deviation_summary.csv"))}
    laws = list(OrderedDict.fromkeys(r["law"] for r in points))
    ncol = min(4, len(laws))
    nrow = int(math.ceil(len(laws) / ncol))
    fig = plt.figure(figsize=(3.4 * ncol + 0.8, 3.0 * nrow + 0.6))
    # A grid with a narrow last column for the colour bar, so tight_layout keeps them apart.
    gs = fig.add_gridspec(nrow, ncol + 1, width_ratios=[1.0] * ncol + [0.06])
    axes = [[fig.add_subplot(gs[i, j]) for j in range(ncol)] for i in range(nrow)]
    import numpy as np  # noqa: E402 (matplotlib brings numpy)
    axes = np.array(axes)
    cax = fig.add_subplot(gs[:, ncol])
    lim = 0.5  # colour scale clipped at ±50 %
    sc = None
    for ax, law in zip(axes.flat, laws):
        rows = [r for r in points if r["law"] == law]
        dev = [max(-lim, min(lim, float(r["rel_deviation"]))) for r in rows]
        sc = ax.scatter([float(r["phi"]) for r in rows], [float(r["re"]) for r in rows], c=dev, cmap="RdBu_r",
                        vmin=-lim, vmax=lim, s=70, edgecolors="0.3", linewidths=0.4)
        ex = [r for r in rows if r["extrapolated"] == "1"]
        if ex:
            ax.scatter([float(r["phi"]) for r in ex], [float(r["re"]) for r in ex], marker="x", color="black", s=22,
                       linewidths=0.9)
        ax.set_yscale("log")
        s = summary[law]
        ax.set_title(f"{law}\nRMS {100 * float(s['rms_rel_deviation']):.1f} %, max {100 * float(s['max_rel_deviation']):.1f} %",
                     fontsize=9)
    for ax in axes.flat[len(laws):]:
        ax.axis("off")
    for ax in axes[-1]:
        ax.set_xlabel(r"$\phi$ [-]")
    for ax in axes[:, 0]:
        ax.set_ylabel("Re [-]")
    fig.suptitle(r"Relative deviation $(F_{law} - F_{data})/F_{data}$ at the data points "
                 "(colour clipped at ±50 %; × outside the law's validity range)", fontsize=10)
    cax.grid(False)
    fig.colorbar(sc, cax=cax, label="relative deviation [-]")
    mlfplot.save(fig, os.path.join(plots, "deviation_map.png"))


def speed_accuracy(run_dir, plots, bench_json):
    """Cost of one F_d evaluation (CPU time, Google Benchmark) against RMS deviation from the data."""
    with open(bench_json) as f:
        bench = json.load(f)
    cost = {}
    for b in bench.get("benchmarks", []):
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        name = b.get("run_name", b["name"]).split("/", 1)[-1]
        scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[b.get("time_unit", "ns")]
        cost[name] = b["cpu_time"] * scale
    summary = read(os.path.join(run_dir, "deviation_summary.csv"))
    fig, ax = plt.subplots()
    shown = 0
    for i, r in enumerate(summary):
        key = r["bench_key"]
        if key not in cost:
            continue
        x, y = cost[key], 100 * float(r["rms_rel_deviation"])
        # Colour and marker per law, named in the legend (labels beside close points would overlap).
        ax.scatter([x], [y], color=mlfplot.style_for(i)["color"], marker="osD^v<>ph*X"[i % 11], s=50, zorder=3,
                   edgecolors="0.2", linewidths=0.5, label=f"{r['law']} ({x:.3g} ns, {y:.3g} %)")
        shown += 1
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("CPU time of one F_d evaluation [ns] (bench_drag_laws, median)")
    ax.set_ylabel("RMS relative deviation from the data [%]")
    from matplotlib.ticker import LogLocator, ScalarFormatter  # noqa: E402
    ax.yaxis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
    ax.yaxis.set_major_formatter(ScalarFormatter())
    ax.xaxis.set_major_formatter(ScalarFormatter())
    ax.set_title(f"Speed against accuracy of the drag laws ({shown} laws)")
    ax.legend(loc="center left", bbox_to_anchor=(1.02, 0.5), fontsize=7.5)
    fig.set_size_inches(9.0, 4.8)
    mlfplot.save(fig, os.path.join(plots, "speed_accuracy.png"))


def fit_band_chart(curves_rows, data, plots, styles, x_key, panel_key, data_group, suffix):
    """Each other law and the data relative to a fitted law, against x_key ("re" or "phi") in one
    panel per panel_key value, on the fitted law's ±1σ band (parameter covariance, delta method):
    a law inside the band is one the data cannot tell from the fit. Grey background: outside the
    hull of the table's points. Drawn only where the band is not zero somewhere."""
    import numpy as np  # noqa: E402

    curves = group(curves_rows, "law", panel_key)
    fitted = OrderedDict()
    for (law, panel), rows in curves.items():
        if any(s > 0 for s in sigmas(rows) if s == s):
            fitted.setdefault(law, []).append(panel)
    for fit, panels in fitted.items():
        ncol = min(3, len(panels))
        nrow = int(math.ceil(len(panels) / ncol))
        fig, axes = plt.subplots(nrow, ncol, figsize=(max(4.4 * ncol, 6.4), 3.6 * nrow + 0.9), squeeze=False,
                                 sharey=True)
        for ax in axes.flat[len(panels):]:
            ax.axis("off")
        for ax, panel in zip(axes.flat, panels):
            ref = curves[(fit, panel)]
            x = np.array([float(r[x_key]) for r in ref])
            F = np.array([float(r["F_d"]) for r in ref])
            sig = np.nan_to_num(np.array(sigmas(ref)))
            ext = np.array([r["extrapolated"] == "1" for r in ref])
            ax.fill_between(x, -100 * sig / F, 100 * sig / F, color="0.55", alpha=0.45, linewidth=0,
                            label=f"{fit} ±1σ")
            for i in range(len(x) - 1):
                if ext[i]:
                    ax.axvspan(x[i], x[i + 1], color="0.9", zorder=0, linewidth=0)
            for (law, p_), rows in curves.items():
                if p_ != panel or law == fit:
                    continue
                y = [100 * (float(r["F_d"]) / f - 1) for r, f in zip(rows, F)]
                ax.plot(x, y, color=styles[law]["color"], linestyle=styles[law]["linestyle"], linewidth=1.3,
                        label=law)
            pts = [r for r in data if same(r[data_group], panel)]
            if pts:
                xs = np.array([float(r[x_key]) for r in pts])
                Ff = np.interp(np.log(xs), np.log(x), F) if x_key == "re" else np.interp(xs, x, F)
                ax.errorbar(xs, 100 * (np.array([float(r["F_d"]) for r in pts]) / Ff - 1),
                            yerr=100 * np.array([float(r["sigma_F_d"]) for r in pts]) / Ff, fmt="o", color="black",
                            markersize=3.5, capsize=2, elinewidth=0.9, label="data (1σ)", zorder=5)
            ax.axhline(0.0, color="black", linewidth=0.8)
            if x_key == "re":
                ax.set_xscale("log")
                ax.set_xlabel("Re = ρ d U_s / μ [-]")
                ax.set_title(f"φ = {panel}")
            else:
                ax.set_xlabel(r"solid fraction $\phi$ [-]")
                ax.set_title(f"Re = {panel}")
            ax.set_ylim(-40, 40)
        for ax in axes[:, 0]:
            ax.set_ylabel(f"F_d / F_d({fit}) − 1 [%]")
        mlfplot.legend_right(fig, axes[0][0], fontsize=7)
        fig.suptitle(f"Laws and data relative to {fit}, on its ±1σ band from the parameter covariance\n"
                     "(grey background: outside its table's hull)", fontsize=10)
        name = "fit_band_" + "".join(c if c.isalnum() else "_" for c in fit) + suffix + ".png"
        mlfplot.save(fig, os.path.join(plots, name))


def main(run_dir, bench_json=None):
    by_phi = read(os.path.join(run_dir, "drag_vs_phi.csv"))
    by_re = read(os.path.join(run_dir, "drag_vs_re.csv"))
    plots = os.path.join(run_dir, "plots")
    laws = list(OrderedDict.fromkeys(r["law"] for r in by_phi))
    styles = {law: mlfplot.style_for(i) for i, law in enumerate(laws)}
    data = read_data(run_dir)
    eps2 = lambda r: (1 - float(r["phi"])) ** 2  # noqa: E731

    # Deen et al.'s (2006) Fig. 2 form: F_d (1-phi)^2 against phi at Re = 1.
    fig, ax = plt.subplots()
    for (law, re), rows in group(by_phi, "law", "re").items():
        if float(re) != 1.0:
            continue
        phi = [float(r["phi"]) for r in rows]
        plot_curve(ax, phi, [float(r["F_d_eps2"]) for r in rows], [r["extrapolated"] == "1" for r in rows], law,
                   styles[law], sigmas(rows, eps2))
    ax.set_xlabel(r"solid fraction $\phi$ [-]")
    plot_data(ax, [r for r in data if same(r["re_group"], "1")], "phi", lambda r: float(r["F_d"]) * eps2(r),
              lambda r: float(r["sigma_F_d"]) * eps2(r))
    ax.set_ylabel(r"$F_d\,(1-\phi)^2$ [-]")
    ax.set_title(r"Normalised drag times porosity squared, Re = 1 (Deen et al. 2006, Fig. 2 form)")
    mlfplot.legend_right(fig, ax, title="faint: outside the\nlaw's validity range", title_fontsize=7, fontsize=7)
    mlfplot.save(fig, os.path.join(plots, "fig2_drag_eps2_re1.png"))

    # F_d against phi, one chart per Re.
    for re in OrderedDict.fromkeys(r["re"] for r in by_phi):
        fig, ax = plt.subplots()
        for (law, r_), rows in group(by_phi, "law", "re").items():
            if r_ != re:
                continue
            phi = [float(r["phi"]) for r in rows]
            plot_curve(ax, phi, [float(r["F_d"]) for r in rows], [r["extrapolated"] == "1" for r in rows], law,
                       styles[law], sigmas(rows))
        plot_data(ax, [r for r in data if same(r["re_group"], re)], "phi", lambda r: float(r["F_d"]),
                  lambda r: float(r["sigma_F_d"]))
        ax.set_yscale("log")
        ax.set_xlabel(r"solid fraction $\phi$ [-]")
        ax.set_ylabel(r"$F_d = f_d/(3\pi\mu d U_s)$ [-]")
        ax.set_title(f"Drag-only normalised force against solid fraction, Re = {re}")
        mlfplot.legend_right(fig, ax, title="faint: outside the\nlaw's validity range", title_fontsize=7,
                             fontsize=7)
        mlfplot.save(fig, os.path.join(plots, f"drag_vs_phi_re{re}.png"))

    # F_d against Re at fixed phi: one panel per phi.
    phis = list(OrderedDict.fromkeys(r["phi"] for r in by_re))
    ncol = min(3, len(phis))
    nrow = int(math.ceil(len(phis) / ncol))
    fig, axes = plt.subplots(nrow, ncol, figsize=(4.4 * ncol, 3.9 * nrow + 0.5), squeeze=False)
    for ax in axes.flat[len(phis):]:
        ax.axis("off")
    for ax, phi in zip(axes.flat, phis):
        for (law, p_), rows in group(by_re, "law", "phi").items():
            if p_ != phi:
                continue
            re = [float(r["re"]) for r in rows]
            plot_curve(ax, re, [float(r["F_d"]) for r in rows], [r["extrapolated"] == "1" for r in rows], law,
                       styles[law], sigmas(rows))
        plot_data(ax, [r for r in data if same(r["phi_group"], phi)], "re", lambda r: float(r["F_d"]),
                  lambda r: float(r["sigma_F_d"]))
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("Re = ρ d U_s / μ [-]")
        ax.set_ylabel(r"$F_d$ [-]")
        ax.set_title(f"φ = {phi}")
    mlfplot.legend_right(fig, axes[0][0], title="faint: outside the\nlaw's validity range", title_fontsize=7,
                         fontsize=7)
    fig.suptitle("Drag-only normalised force against Reynolds number")
    mlfplot.save(fig, os.path.join(plots, "drag_vs_re.png"))

    fit_band_chart(by_re, data, plots, styles, "re", "phi", "phi_group", "_vs_re")
    fit_band_chart(by_phi, data, plots, styles, "phi", "re", "re_group", "_vs_phi")
    if data:
        deviation_maps(run_dir, plots)
        if bench_json:
            speed_accuracy(run_dir, plots, bench_json)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else None)
