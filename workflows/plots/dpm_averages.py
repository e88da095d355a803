"""Time-averaged fields of a CFD-DEM run (averages.h5 of dpm/scene_recorder.cpp) in the form of
Deen et al.'s (2006) Fig. 3c-d and Fig. 6: the mean solids fraction, the mean solids mass flux as
arrows, and the granular temperature per cell in both definitions (ensemble: about the
instantaneous cell mean; single-particle: about the time-mean cell velocity, which includes the
bubble-driven motion), each with the bin bias of the resolved velocity gradient removed.

usage: dpm_averages.py RUN_DIR OUT_DIR NAME [TITLE] [Z_MAX]
"""
import os
import sys

import h5py
import numpy as np

from mlfplot import plt, save


def field(h5, step, name, comps=1):
    x, z = h5["grid/x"][()], h5["grid/z"][()]
    ny = len(h5["grid/y"][()]) - 1
    a = np.asarray(h5[step][name][()])
    a = a.reshape(len(z) - 1, ny, len(x) - 1, comps) if comps > 1 else a.reshape(len(z) - 1, ny, len(x) - 1)
    return x, z, a.mean(axis=1)


def main():
    run, out, name = sys.argv[1], sys.argv[2], sys.argv[3]
    title = sys.argv[4] if len(sys.argv) > 4 else name
    zmax = float(sys.argv[5]) if len(sys.argv) > 5 else None
    with h5py.File(os.path.join(run, "averages.h5"), "r") as h5:
        step = sorted(k for k in h5.keys() if k.startswith("step_"))[-1]
        x, z, eps = field(h5, step, "eps_s_mean")
        _, _, flux = field(h5, step, "flux_s_mean", 3)
        _, _, te = field(h5, step, "theta_mean")
        _, _, ts = field(h5, step, "theta_single_mean")
    xc, zc = 0.5 * (x[1:] + x[:-1]), 0.5 * (z[1:] + z[:-1])
    zmax = zmax or z[-1]
    fig, axes = plt.subplots(1, 3, figsize=(10.5, 5.6))
    for ax in axes:
        ax.grid(False)
        ax.set_aspect("equal")
        ax.set_ylim(0, zmax)
        ax.set_xlabel("x [m]")
    axes[0].set_ylabel("z [m]")
    m = axes[0].pcolormesh(x, z, eps, vmin=0, vmax=0.62, cmap="viridis", shading="flat")
    fig.colorbar(m, ax=axes[0], label="mean solids fraction", shrink=0.8)
    fx, fz = flux[..., 0], flux[..., 2]
    scale = max(np.abs(fx).max(), np.abs(fz).max(), 1e-12)
    axes[0].quiver(xc, zc, fx, fz, color="w", scale=scale * 12, width=0.006)
    axes[0].set_title(f"solids fraction, flux arrows\n(longest {scale:.3g} kg/(m2 s))", fontsize=9)
    for ax, th, label in ((axes[1], te, "ensemble"), (axes[2], ts, "single-particle")):
        vmax = max(np.percentile(th, 99.5), 1e-12)  # own scale: the ensemble value is far smaller
        m = ax.pcolormesh(x, z, np.where(eps > 1e-3, th, np.nan), vmin=0, vmax=vmax, cmap="inferno", shading="flat")
        ax.set_title(f"granular temperature, {label}\n(bin bias removed)", fontsize=9)
        fig.colorbar(m, ax=ax, label="theta [m2/s2]", shrink=0.8)
    fig.suptitle(title, fontsize=10)
    save(fig, os.path.join(out, f"dpm_{name}_averages.png"))


if __name__ == "__main__":
    main()
