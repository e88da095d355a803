"""Charts of one DPM (CFD-DEM) scene run, for the pipeline report.

usage: stage_dpm.py DPM_OUTPUT_DIR

Reads series.csv (time series), averages.h5 (time-averaged cell fields) and, when the scene wrote
snapshots, fields.h5 (gas porosity) and particles.h5 (positions). Writes into DPM_OUTPUT_DIR/plots/:
  dpm_series.png          pressure drop against the bed weight per area, bed height, bubble size
  dpm_bubble_snapshots.png  porosity at up to four snapshot times with the particles drawn on top
  dpm_time_averaged.png   time-averaged solids fraction, granular temperature (ensemble and
                          single-particle definitions) and solids flux
  dpm_drag_coverage.png   the drag impulse |F_drag| dt binned in (phi, log10 Re) with the region
                          the drag law was built on (a fitted law's table points and hull, or a
                          named law's validity box) and the covered fraction in the title
"""
import json
import os
import sys

import numpy as np

import mlfplot
from mlfplot import plt

try:
    import h5py
except ImportError:
    h5py = None


def steps_of(f):
    return sorted(k for k in f.keys() if k.startswith("step_"))


def xz(values):
    """A [z][y][x] cell array averaged over y (one cell in pseudo-2D)."""
    a = np.asarray(values)
    return a.mean(axis=1) if a.ndim >= 3 else a


def jet_opening(out):
    """The DPM time at which the jets opened (derived.dpm.jet_opening of the stage manifest), or None."""
    path = os.path.join(out, "manifest.json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        op = json.load(f).get("derived", {}).get("dpm", {}).get("jet_opening")
    return float(op["time_s"]) if isinstance(op, dict) and op.get("time_s") is not None else None


def series_chart(out, s):
    t = s["time_s"]
    fig, axes = plt.subplots(3, 1, figsize=(7.0, 7.5), sharex=True)
    axes[0].plot(t, s["dp_Pa"], label="pressure drop over the bed")
    axes[0].plot(t, s["bed_weight_Pa"], "--", label="buoyant bed weight / area")
    axes[0].set_ylabel("ΔP [Pa]")
    axes[0].legend()
    axes[1].plot(t, 1e3 * s["bed_height_m"])
    axes[1].set_ylabel("bed height [mm]\n(2 × mean particle height)")
    axes[2].plot(t, 1e3 * s["d_b_m"], label="largest bubble: its own equivalent diameter (ε > threshold)")
    if "channel_height_m" in s:
        axes[2].plot(t, 1e3 * s["channel_height_m"], ":", label="jet channel height (cut off below the bubble)")
    axes[2].set_ylabel("bubble diameter,\nchannel height [mm]")
    axes[2].set_xlabel("time t [s]")
    opening = jet_opening(out)
    if opening is not None:
        for a in axes:
            a.axvline(opening, color="0.5", ls="--", lw=0.8)
        axes[0].text(opening, axes[0].get_ylim()[1], " jet opens", va="top", fontsize=7, color="0.3")
    axes[2].legend(fontsize=7)
    axes[0].set_title("DPM scene: time series")
    mlfplot.save(fig, os.path.join(out, "plots", "dpm_series.png"))


def snapshot_chart(out):
    fpath, ppath = os.path.join(out, "fields.h5"), os.path.join(out, "particles.h5")
    if h5py is None or not os.path.exists(fpath):
        return
    with h5py.File(fpath, "r") as f:
        names = steps_of(f)
        if not names:
            return
        pick = [names[int(round(i))] for i in np.linspace(0, len(names) - 1, min(4, len(names)))]
        x, z = np.array(f["grid/x"]), np.array(f["grid/z"])
        frames = [(float(f[n].attrs.get("time", 0.0)), xz(f[n]["eps_g"])) for n in pick]
    parts = {}
    if os.path.exists(ppath):
        with h5py.File(ppath, "r") as p:
            for n in steps_of(p):
                t = float(p[n].attrs.get("time", 0.0))
                if "x" in p[n]:
                    parts[round(t, 9)] = np.array(p[n]["x"])
    fig, axes = plt.subplots(1, len(frames), figsize=(2.4 * len(frames) + 1.2, 5.2), squeeze=False, sharey=True)
    for a, (t, eps) in zip(axes[0], frames):
        im = a.imshow(eps, origin="lower", extent=(x[0], x[-1], z[0], z[-1]), vmin=0.35, vmax=1.0, cmap="viridis")
        pos = parts.get(round(t, 9))
        if pos is not None and len(pos):
            a.scatter(pos[:, 0], pos[:, 2], s=0.3, c="white", alpha=0.35, linewidths=0)
        a.set_title(f"t = {t:.3f} s", fontsize=9)
        a.set_xlabel("x [m]")
        a.grid(False)
    axes[0][0].set_ylabel("z [m]")
    fig.colorbar(im, ax=axes[0].tolist(), label="gas porosity ε [-]", shrink=0.8)
    fig.suptitle("DPM: porosity (colour) and particles (dots) at the snapshot times", fontsize=10)
    path = os.path.join(out, "plots", "dpm_bubble_snapshots.png")
    os.makedirs(os.path.dirname(path), exist_ok=True)
    tmp = os.path.join(os.path.dirname(path), ".dpm_bubble_snapshots.tmp.png")
    fig.savefig(tmp)  # no tight_layout: the shared colour bar spans the panels
    plt.close(fig)
    os.replace(tmp, path)
    print(path)


def averages_chart(out):
    path = os.path.join(out, "averages.h5")
    if h5py is None or not os.path.exists(path):
        return
    with h5py.File(path, "r") as f:
        names = steps_of(f)
        if not names:
            return
        g = f[names[-1]]
        x, z = np.array(f["grid/x"]), np.array(f["grid/z"])
        fields = {k: np.array(g[k]) for k in g.keys()}
    panels = [("eps_s_mean", "solids fraction ε_s [-]", "viridis_r", None),
              ("theta_mean", "Θ, ensemble [m²/s²]", "magma", None),
              ("theta_single_mean", "Θ, single-particle [m²/s²]", "magma", None),
              ("flux_s_mean", "|solids flux| [kg/(m² s)]", "cividis", "norm")]
    panels = [p for p in panels if p[0] in fields]
    fig, axes = plt.subplots(1, len(panels), figsize=(2.6 * len(panels) + 1.0, 5.2), squeeze=False)
    theta_max = max((float(np.nanmax(xz(fields[k]))) for k in ("theta_mean", "theta_single_mean") if k in fields),
                    default=1.0)
    for a, (key, label, cmap, mode) in zip(axes[0], panels):
        v = fields[key]
        if mode == "norm":
            v = np.sqrt((xz(v) ** 2).sum(axis=-1))
        else:
            v = xz(v)
        vmax = theta_max if key.startswith("theta") else None
        im = a.imshow(v, origin="lower", extent=(x[0], x[-1], z[0], z[-1]), cmap=cmap, vmin=0.0, vmax=vmax)
        a.set_title(label.split(" [")[0], fontsize=9)
        a.set_xlabel("x [m]")
        a.grid(False)
        fig.colorbar(im, ax=a, label=label, shrink=0.8)
    axes[0][0].set_ylabel("z [m]")
    fig.suptitle("DPM: time-averaged fields (velocity-gradient bias removed from Θ)", fontsize=10)
    mlfplot.save(fig, os.path.join(out, "plots", "dpm_time_averaged.png"))


def coverage_chart(out):
    import csv

    c = mlfplot.read_csv_columns(os.path.join(out, "drag_coverage.csv"))
    if c is None or c["impulse"].sum() <= 0:
        return
    total = c["impulse"].sum()
    fraction = c["covered_impulse"].sum() / total
    phi_edges = np.unique(np.concatenate([c["phi_lo"], c["phi_hi"]]))
    y_edges = np.unique(np.concatenate([c["log10re_lo"], c["log10re_hi"]]))
    grid = np.zeros((len(y_edges) - 1, len(phi_edges) - 1))
    for pl, yl, v in zip(c["phi_lo"], c["log10re_lo"], c["impulse"]):
        grid[np.searchsorted(y_edges, yl + 1e-9) - 1, np.searchsorted(phi_edges, pl + 1e-9) - 1] += v / total
    shown = np.where(grid > 0, grid, np.nan)
    fig, ax = plt.subplots(figsize=(7.4, 5.0))
    from matplotlib.colors import LogNorm  # noqa: E402

    positive = grid[grid > 0]
    im = ax.pcolormesh(phi_edges, y_edges, shown, cmap="viridis",
                       norm=LogNorm(vmin=max(positive.min(), 1e-5 * positive.max()), vmax=positive.max()))
    fig.colorbar(im, ax=ax, label="share of the drag impulse per bin [-]")
    region = os.path.join(out, "drag_coverage_region.csv")
    label = "region of the law"
    if os.path.exists(region):
        with open(region) as f:
            rows = list(csv.DictReader(f))
        verts = [(float(r["phi"]), float(r["log10re"])) for r in rows if r["kind"] == "vertex"]
        pts = [(float(r["phi"]), float(r["log10re"])) for r in rows if r["kind"] == "point"]
        label = "hull of the table points" if pts else "validity range of the law"
        if verts:
            vx, vy = zip(*(verts + verts[:1]))
            ax.plot(vx, vy, color="tab:red", linewidth=1.8, label=label)
        if pts:
            px, py = zip(*pts)
            ax.scatter(px, py, marker="o", facecolors="white", edgecolors="black", s=28, zorder=5,
                       label=f"table points ({len(pts)})")
    ax.set_xlim(phi_edges[0], phi_edges[-1])
    ax.set_ylim(y_edges[0], y_edges[-1])
    ax.set_xlabel(r"solid fraction at the particle $\phi$ [-]")
    ax.set_ylabel(r"$\log_{10}$ Re,  Re = $\rho_g d (1-\phi)|u-v|/\mu_g$")
    ax.grid(False)
    ax.legend(loc="upper right", fontsize=8)
    ax.set_title(f"DPM drag coverage = {fraction:.3g}: share of the drag impulse inside the {label}\n"
                 "(Re below 1e-3 in the lowest row)", fontsize=9.5)
    mlfplot.save(fig, os.path.join(out, "plots", "dpm_drag_coverage.png"))


def main():
    out = sys.argv[1]
    s = mlfplot.read_csv_columns(os.path.join(out, "series.csv"))
    if s is not None and len(s["time_s"]) > 1:
        series_chart(out, s)
    snapshot_chart(out)
    averages_chart(out)
    coverage_chart(out)


if __name__ == "__main__":
    main()
