"""Charts of the LBM validation sweeps (CSV from lbm_sweeps.py).

usage: /usr/bin/python3 workflows/plots/lbm_charts.py DIR   (reads DIR/lbm_error_cost.csv, DIR/lbm_stability.csv)
  lbm_error_cost.png: |F_t/K_ZH - 1| against wall time, one curve per boundary x collision, d marked
  lbm_stability.png:  (tau, Re) map for BGK and TRT: stable, diverged (exit 3), rejected by the Mach limit
"""
import csv
import os
import sys

import mlfplot
from mlfplot import plt


def read(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def error_cost(d):
    rows = read(os.path.join(d, "lbm_error_cost.csv"))
    fig, ax = plt.subplots()
    k = 0
    for coll in ["trt", "bgk"]:
        for bnd in ["bounce_back", "cli", "bouzidi"]:
            pts = [r for r in rows if r["collision"] == coll and r["boundary"] == bnd]
            if not pts:
                continue
            t = [float(r["wall_s"]) for r in pts]
            e = [abs(float(r["error"])) * 100 for r in pts]
            ax.loglog(t, e, marker="o", label=f"{coll.upper()} + {bnd}", **mlfplot.style_for(k))
            if (coll, bnd) == ("trt", "cli"):  # the d of a point: the same on every curve
                for r, x, y in zip(pts, t, e):
                    ax.annotate(f"d = {r['d']}", (x, y), fontsize=7, xytext=(3, -10), textcoords="offset points")
            k += 1
    ax.axhline(1.0, color="grey", lw=0.8)
    ax.set_xlabel("wall time per point [s] (1 thread, shared 2-core VM)")
    ax.set_ylabel("|F_t / K_ZH - 1| [%]")
    ax.set_title("SC array, phi = 0.343, Stokes flow: drag error vs cost (labels: d on TRT + CLI)")
    mlfplot.legend_right(fig, ax)
    mlfplot.save(fig, os.path.join(d, "lbm_error_cost.png"))


def stability(d):
    rows = read(os.path.join(d, "lbm_stability.csv"))
    fig, axes = plt.subplots(1, 2, sharey=True, figsize=(9, 4.2))
    marks = {"stable": ("o", "tab:green"), "diverged": ("x", "tab:red"), "rejected": ("s", "lightgrey")}
    for ax, coll in zip(axes, ["bgk", "trt"]):
        for status, (m, c) in marks.items():
            pts = [r for r in rows if r["collision"] == coll and r["status"] == status]
            ax.scatter([float(r["tau"]) - 0.5 for r in pts], [float(r["re"]) for r in pts], marker=m, color=c,
                       label=status, s=40)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("tau - 1/2")
        ax.set_title(f"{coll.upper()}: SC phi = 0.2, d = 8")
    axes[0].set_ylabel("Re")
    mlfplot.legend_right(fig, axes[1])
    mlfplot.save(fig, os.path.join(d, "lbm_stability.png"))


if __name__ == "__main__":
    d = sys.argv[1]
    if os.path.exists(os.path.join(d, "lbm_error_cost.csv")):
        error_cost(d)
    if os.path.exists(os.path.join(d, "lbm_stability.csv")):
        stability(d)
