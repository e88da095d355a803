"""Chart of the mu sweep of docs/validation/ktgf.md: fitted e_eff of frictional spheres (DEM
homogeneous cooling) against Jenkins & Zhang (2002) and Chialvo & Sundaresan (2013).

    /usr/bin/python3 workflows/plots/ktgf_friction_sweep.py docs/validation/ktgf_friction_sweep.csv \
        docs/validation/img/ktgf_friction_sweep.png
"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(src, out):
    with open(src, newline="") as f:
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    es = sorted({r["e_input"] for r in rows})
    fig, axes = plt.subplots(1, len(es), figsize=(5.2 * len(es), 4.4), squeeze=False)
    for ax, e in zip(axes[0], es):
        sel = sorted((r for r in rows if r["e_input"] == e), key=lambda r: r["mu"])
        e_b = sel[0]["e_binary"]
        mu_line = [0.5 * i / 200 for i in range(201)]
        ax.plot(mu_line, [e_b - 1.5 * m * math.exp(-3 * m) for m in mu_line], "k-",
                label="Chialvo & Sundaresan 2013: $e-\\frac{3}{2}\\mu e^{-3\\mu}$")
        jz = [m for m in mu_line if m <= 0.2]
        ax.plot(jz, [e_b - 0.5 * math.pi * m + 4.5 * m * m for m in jz], "k--",
                label="Jenkins & Zhang 2002: $e-\\frac{\\pi}{2}\\mu+\\frac{9}{2}\\mu^2$ ($\\mu\\leq0.2$)")
        mu = [r["mu"] for r in sel]
        ax.errorbar(mu, [r["e_eff"] for r in sel], yerr=[2 * r["e_eff_se"] for r in sel], fmt="o", color="C0",
                    capsize=3, label="DEM cooling, Haff fit (the ktgf stage), $\\pm 2\\sigma$")
        drv = [r for r in sel if r["mu"] > 0]
        ax.errorbar([r["mu"] for r in drv], [r["e_driven"] for r in drv],
                    yerr=[2 * r["e_driven_se"] for r in drv], fmt="s", mfc="none", color="C3", capsize=3,
                    label="DEM, translation held at $\\Theta_0$ (energy balance), $\\pm 2\\sigma$")
        ax.set_xlabel("Coulomb friction $\\mu$")
        ax.set_ylabel("effective restitution $e_{eff}$")
        ax.set_title(f"input e = {e:g} (head-on e of the integrator {e_b:.4f})")
        lo = min(min(r["e_eff"] for r in sel), min(r["e_driven"] for r in drv)) - 0.03
        ax.set_ylim(lo, e_b + 0.02)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper right")
    n = int(rows[0]["particles"])
    s = int(rows[0]["seeds"])
    fig.suptitle(f"Effective restitution of frictional spheres: {n} particles, {s} seeds",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=130)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: ktgf_friction_sweep.py SWEEP.csv OUT.png")
    main(sys.argv[1], sys.argv[2])
