"""Charts of the ktgf stage: measured KTGF groups against solids fraction with the standard and
the fitted closures, and the cooling curves with the fitted Haff law.

Usage: ktgf_closures.py STAGE_DIR   (reads ktgf_groups.csv, ktgf_cooling_fit.csv, ktgf_fit.json;
writes STAGE_DIR/plots/ktgf_groups.png and ktgf_cooling.png and prints their paths)."""
import csv
import json
import os
import sys

import mlfplot
from mlfplot import plt


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]} if rows else {}


def groups_chart(stage, fit):
    g = read_csv(os.path.join(stage, "ktgf_groups.csv"))
    panels = [("p", r"$p/(\varepsilon_s\rho_s\Theta)$", "c_p", "Lun"),
              ("mu", r"$\mu/(\rho_s d\sqrt{\Theta})$", "c_mu", "Gidaspow"),
              ("gamma", r"$\gamma d/(\rho_s\Theta^{3/2})$", "c_gamma", "Lun")]
    fig, axes = plt.subplots(1, 3, figsize=(13.0, 4.4))
    phi = g["phi"]
    order = sorted(range(len(phi)), key=lambda i: phi[i])
    xs = [phi[i] for i in order]
    for ax, (key, label, cname, model) in zip(axes, panels):
        c = fit[cname]
        ax.errorbar(xs, [g[key][i] for i in order], yerr=[2 * g[key + "_se"][i] for i in order], fmt="o",
                    color="k", capsize=3, label="DEM (Lees-Edwards shear), 2σ")
        ax.plot(xs, [g[key + "_std_input"][i] for i in order], **mlfplot.style_for(0),
                label=f"standard {model}, input e = {fit['e_input']:.3g}")
        ax.plot(xs, [g[key + "_std_eff"][i] for i in order], **mlfplot.style_for(1),
                label=f"standard {model}, e_eff = {fit['e_eff']:.4f}")
        se = c["stderr"] if c["stderr"] is not None else float("nan")
        ax.plot(xs, [g[key + "_fit"][i] for i in order], **mlfplot.style_for(2),
                label=f"fitted: {cname} = {c['c']:.3f} ± {se:.3f} (χ²_red {c['reduced_chi2']:.2g})")
        ax.set_xlabel(r"solids fraction $\varepsilon_s$")
        ax.set_ylabel(label)
        ax.legend()
    fig.suptitle("KTGF groups from DEM against the standard and fitted closures")
    mlfplot.save(fig, os.path.join(stage, "plots", "ktgf_groups.png"))


def cooling_chart(stage, fit):
    c = read_csv(os.path.join(stage, "ktgf_cooling_fit.csv"))
    fig, ax = plt.subplots()
    fractions = sorted(set(c["phi"]))
    for k, phi in enumerate(fractions):
        idx = [i for i, p in enumerate(c["phi"]) if p == phi]
        th0 = c["theta_fit"][idx[0]]
        st = mlfplot.style_for(k)
        ax.plot([c["t"][i] for i in idx], [c["theta"][i] / th0 for i in idx], "o", ms=3, color=st["color"],
                label=f"DEM, φ = {phi:g}")
        ax.plot([c["t"][i] for i in idx], [c["theta_fit"][i] / th0 for i in idx], color=st["color"],
                linestyle="-", label=f"Haff fit, φ = {phi:g}")
    se = fit["e_eff_stderr"] if fit["e_eff_stderr"] is not None else float("nan")
    ax.set_title(f"homogeneous cooling, Haff fit with one e for all curves\n"
                 f"e_eff = {fit['e_eff']:.4f} ± {se:.4f} (binary collision {fit['e_binary']:.4f}, "
                 f"input {fit['e_input']:.3g})")
    ax.set_xlabel("t [s]")
    ax.set_ylabel(r"$\Theta/\Theta_0$")
    ax.set_yscale("log")
    ax.legend()
    mlfplot.save(fig, os.path.join(stage, "plots", "ktgf_cooling.png"))


def main():
    stage = sys.argv[1]
    with open(os.path.join(stage, "ktgf_fit.json")) as f:
        fit = json.load(f)
    groups_chart(stage, fit)
    cooling_chart(stage, fit)


if __name__ == "__main__":
    main()
