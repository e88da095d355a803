"""Charts of the drag-law comparison written by `mlf drag compare` (usage: drag_compare.py RUN_DIR).

Reads RUN_DIR/drag_vs_phi.csv and RUN_DIR/drag_vs_re.csv; writes RUN_DIR/plots/*.png and prints
each path. Faint parts of a curve lie outside the law's declared validity range.
"""
import csv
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


def plot_curve(ax, xs, ys, extrap, label, style):
    """Full line inside the law's validity range, faint line outside it (extrapolated)."""
    nan = float("nan")
    inside = [y if not e else nan for y, e in zip(ys, extrap)]
    outside = [y if e else nan for y, e in zip(ys, extrap)]
    # Join the two pieces where they meet so the curve stays continuous.
    for i in range(1, len(ys)):
        if extrap[i] != extrap[i - 1]:
            outside[i] = ys[i]
            outside[i - 1] = ys[i - 1]
    ax.plot(xs, inside, label=label, color=style["color"], linestyle=style["linestyle"], linewidth=1.7)
    ax.plot(xs, outside, color=style["color"], linestyle=style["linestyle"], linewidth=1.0, alpha=0.35)


def main(run_dir):
    by_phi = read(os.path.join(run_dir, "drag_vs_phi.csv"))
    by_re = read(os.path.join(run_dir, "drag_vs_re.csv"))
    plots = os.path.join(run_dir, "plots")
    laws = list(OrderedDict.fromkeys(r["law"] for r in by_phi))
    styles = {law: mlfplot.style_for(i) for i, law in enumerate(laws)}

    # The seed paper's Fig. 2 form: F_d (1-phi)^2 against phi at Re = 1.
    fig, ax = plt.subplots()
    for (law, re), rows in group(by_phi, "law", "re").items():
        if float(re) != 1.0:
            continue
        phi = [float(r["phi"]) for r in rows]
        plot_curve(ax, phi, [float(r["F_d_eps2"]) for r in rows], [r["extrapolated"] == "1" for r in rows], law,
                   styles[law])
    ax.set_xlabel(r"solid fraction $\phi$ [-]")
    ax.set_ylabel(r"$F_d\,(1-\phi)^2$ [-]")
    ax.set_title(r"Normalised drag times porosity squared, Re = 1 (seed paper Fig. 2 form)")
    ax.legend(ncol=2, title="faint: outside the law's validity range", title_fontsize=7)
    mlfplot.save(fig, os.path.join(plots, "fig2_drag_eps2_re1.png"))

    # F_d against phi, one chart per Re.
    for re in OrderedDict.fromkeys(r["re"] for r in by_phi):
        fig, ax = plt.subplots()
        for (law, r_), rows in group(by_phi, "law", "re").items():
            if r_ != re:
                continue
            phi = [float(r["phi"]) for r in rows]
            plot_curve(ax, phi, [float(r["F_d"]) for r in rows], [r["extrapolated"] == "1" for r in rows], law,
                       styles[law])
        ax.set_yscale("log")
        ax.set_xlabel(r"solid fraction $\phi$ [-]")
        ax.set_ylabel(r"$F_d = f_d/(3\pi\mu d U_s)$ [-]")
        ax.set_title(f"Drag-only normalised force against solid fraction, Re = {re}")
        ax.legend(ncol=2, title="faint: outside the law's validity range", title_fontsize=7)
        mlfplot.save(fig, os.path.join(plots, f"drag_vs_phi_re{re}.png"))

    # F_d against Re at fixed phi: one panel per phi.
    phis = list(OrderedDict.fromkeys(r["phi"] for r in by_re))
    fig, axes = plt.subplots(1, len(phis), figsize=(4.2 * len(phis), 4.6), squeeze=False)
    for ax, phi in zip(axes[0], phis):
        for (law, p_), rows in group(by_re, "law", "phi").items():
            if p_ != phi:
                continue
            re = [float(r["re"]) for r in rows]
            plot_curve(ax, re, [float(r["F_d"]) for r in rows], [r["extrapolated"] == "1" for r in rows], law,
                       styles[law])
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("Re = ρ d U_s / μ [-]")
        ax.set_ylabel(r"$F_d$ [-]")
        ax.set_title(f"φ = {phi}")
    axes[0][0].legend(ncol=1, fontsize=7)
    fig.suptitle("Drag-only normalised force against Reynolds number")
    mlfplot.save(fig, os.path.join(plots, "drag_vs_re.png"))


if __name__ == "__main__":
    main(sys.argv[1])
