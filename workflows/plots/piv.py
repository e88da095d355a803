"""Charts of `mlf piv` (piv/piv_run.hpp outputs in OUT): the layout of Deen et al.'s (2006) Fig. 5
(the camera snapshot beside the PIV velocity field and the DPM's own front-layer velocity, at
TIME5), a Fig. 6-style map at TIME6 (speed maps with vectors, PIV and DPM, and the DIA solids
fraction beside the DPM's), and the comparison against time (RMS velocity error, bubble diameter
by DIA and by the DPM's bubble detector).

usage: piv.py OUT [TIME5 [TIME6]]   (defaults: the middle pair; TIME6 = TIME5 + 0.05 s)
Writes OUT/piv_fig5.png, OUT/piv_fig6.png, OUT/piv_series.png and prints their paths.
"""
import json
import os
import sys

import h5py
import numpy as np

from mlfplot import plt, read_csv_columns, save

REF_SPEED = 1.0  # m/s, the reference vector of Deen et al.'s (2006) Figs. 5 and 6


def steps(h5):
    s = sorted(k for k in h5.keys() if k.startswith("step_"))
    return s, np.array([h5[k].attrs["time"] for k in s])


def field(h5, step, name):
    return np.asarray(h5[step][name])


def grid(h5):
    xn, zn = np.asarray(h5["grid/x"]), np.asarray(h5["grid/z"])
    return 0.5 * (xn[1:] + xn[:-1]), 0.5 * (zn[1:] + zn[:-1]), xn, zn


def quiver(ax, xc, zc, u, scale, thin=2):
    """Every `thin`-th vector in each direction (areas overlapping by half: one vector per area width)."""
    X, Z = np.meshgrid(xc, zc)
    X, Z = X[::thin, ::thin], Z[::thin, ::thin]
    uu, ww = u[::thin, 0, ::thin, 0], u[::thin, 0, ::thin, 2]
    ok = np.isfinite(uu) & np.isfinite(ww)
    q = ax.quiver(X[ok], Z[ok], uu[ok], ww[ok], angles="xy", scale_units="xy", scale=scale, width=0.004,
                  color="k")
    return q


def image_at(img, time):
    frames = sorted(k for k in img.keys() if k.startswith("frame_"))
    if not frames:
        return None, None
    k = min(frames, key=lambda f: abs(img[f].attrs["time"] - time))
    return np.asarray(img[k]["image"]) / 255.0, img[k].attrs["time"]


def main():
    out = sys.argv[1]
    with open(os.path.join(out, "piv.json")) as f:
        meta = json.load(f)
    h5 = h5py.File(os.path.join(out, "piv.h5"), "r")
    img = h5py.File(os.path.join(out, "images.h5"), "r")
    names, times = steps(h5)
    t5 = float(sys.argv[2]) if len(sys.argv) > 2 else times[len(times) // 2]
    t6 = float(sys.argv[3]) if len(sys.argv) > 3 else t5 + 0.05
    xc, zc, xn, zn = grid(h5)
    pixel, x0, z0 = img.attrs["pixel_m"], img.attrs["x0_m"], img.attrs["z0_m"]
    spacing = xc[1] - xc[0] if len(xc) > 1 else 0.01
    scale = REF_SPEED / (6.0 * spacing)  # the 1 m/s vector spans three area widths (six spacings)
    extent_x, extent_z = (xn[0], xn[-1]), (zn[0], zn[-1])
    aspect_h = 6.2

    # Fig. 5 layout: snapshot | PIV velocity | DPM velocity at t5
    im, t_im = image_at(img, t5)
    s5 = names[int(np.argmin(abs(times - (t_im if t_im is not None else t5))))]
    fig, axes = plt.subplots(1, 3, figsize=(9.0, aspect_h), sharey=True)
    if im is not None:
        ny, nx = im.shape
        axes[0].imshow(im, origin="lower", cmap="gray", vmin=0, vmax=1,
                       extent=(x0, x0 + nx * pixel, z0, z0 + ny * pixel))
    axes[0].set_title(f"virtual camera, t = {h5[s5].attrs['time']:.3f} s")
    for ax, name, title in ((axes[1], "u_piv", "PIV (cross-correlation)"),
                            (axes[2], "u_dpm", "DPM front layer (area mean)")):
        if im is not None:
            ax.imshow(im, origin="lower", cmap="gray", vmin=0, vmax=1, alpha=0.25,
                      extent=(x0, x0 + nx * pixel, z0, z0 + ny * pixel))
        quiver(ax, xc, zc, field(h5, s5, name), scale)
        ax.set_title(title)
    x_ref = extent_x[0] + 0.05 * (extent_x[1] - extent_x[0])
    z_ref = extent_z[1] - 0.04 * (extent_z[1] - extent_z[0])
    for ax in axes:
        ax.set_xlim(*extent_x)
        ax.set_ylim(*extent_z)
        ax.set_aspect("equal")
        ax.set_xlabel("x [m]")
        ax.grid(False)
    axes[2].annotate("", xy=(x_ref + REF_SPEED / scale, z_ref), xytext=(x_ref, z_ref),
                     arrowprops=dict(arrowstyle="->", color="tab:red", lw=1.5))
    axes[2].text(x_ref, z_ref - 0.03 * (extent_z[1] - extent_z[0]), f"{REF_SPEED:g} m/s", color="tab:red", fontsize=8)
    axes[0].set_ylabel("z [m]")
    fig.suptitle(f"virtual PIV of the front wall: IA {meta['options']['ia_px']} px, "
                 f"pixel {meta['options']['pixel_m'] * 1e3:g} mm, overlap {meta['options']['overlap']:g}")
    fig.tight_layout()
    save(fig, os.path.join(out, "piv_fig5.png"))

    # Fig. 6 style at t6: speed maps with vectors (PIV, DPM), DIA and DPM solids fraction
    s6 = names[int(np.argmin(abs(times - t6)))]
    fig, axes = plt.subplots(1, 4, figsize=(11.0, aspect_h), sharey=True)
    u_piv, u_dpm = field(h5, s6, "u_piv"), field(h5, s6, "u_dpm")
    vmax = np.nanmax(np.hypot(u_dpm[:, 0, :, 0], u_dpm[:, 0, :, 2])) if np.isfinite(u_dpm).any() else 1.0
    for ax in axes:
        ax.grid(False)
    for ax, u, title in ((axes[0], u_piv, "PIV speed [m/s]"), (axes[1], u_dpm, "DPM speed [m/s]")):
        sp = np.hypot(u[:, 0, :, 0], u[:, 0, :, 2])
        m = ax.pcolormesh(xn, zn, np.ma.masked_invalid(sp), cmap="viridis", vmin=0, vmax=vmax, shading="flat")
        quiver(ax, xc, zc, u, scale)
        ax.set_title(title)
        fig.colorbar(m, ax=ax, orientation="horizontal", pad=0.08, fraction=0.04)
    for ax, name, title in ((axes[2], "eps_s_dia", "DIA eps_s (eq. 10-11)"), (axes[3], "eps_s_dpm", "DPM eps_s")):
        e = field(h5, s6, name)[:, 0, :]
        m = ax.pcolormesh(xn, zn, e, cmap="Greys", vmin=0, vmax=0.65, shading="flat")
        if name == "eps_s_dia":
            ax.contour(xc, zc, field(h5, s6, "bubble")[:, 0, :], levels=[0.5], colors="tab:red", linewidths=1)
        ax.set_title(title)
        fig.colorbar(m, ax=ax, orientation="horizontal", pad=0.08, fraction=0.04)
    for ax in axes:
        ax.set_xlim(*extent_x)
        ax.set_ylim(*extent_z)
        ax.set_aspect("equal")
        ax.set_xlabel("x [m]")
        ax.grid(False)
    axes[0].set_ylabel("z [m]")
    cal = meta["dia_calibration"]
    fig.suptitle(f"t = {h5[s6].attrs['time']:.3f} s; DIA calibrated on the DPM: eps_Br = {cal['eps_bright']:.2f}, "
                 f"eps_Sh = {cal['eps_shaded']:.2f} (red: DIA bubble)")
    fig.tight_layout()
    save(fig, os.path.join(out, "piv_fig6.png"))

    # the comparison against time
    c = read_csv_columns(os.path.join(out, "piv.csv"))
    if c is not None and len(c["time_s"]) > 1:
        fig, (a1, a2) = plt.subplots(2, 1, figsize=(7.0, 6.0), sharex=True)
        a1.plot(c["time_s"], c["rms_error_m_s"], label="RMS |u_PIV - u_DPM|")
        a1.plot(c["time_s"], c["rms_dpm_m_s"], "--", label="RMS |u_DPM|")
        a1.set_ylabel("velocity [m/s]")
        a1.legend()
        d_dpm = c["d_b_dpm_m"]
        ok = np.isfinite(d_dpm)
        a2.plot(c["time_s"], 1e3 * c["d_b_dia_m"], label="DIA (front wall, areas with eps > threshold)")
        a2.plot(c["time_s"][ok], 1e3 * d_dpm[ok], "o", ms=3, label="DPM bubble detector (gas cells)")
        a2.set_ylabel("bubble diameter [mm]")
        a2.set_xlabel("t [s]")
        a2.legend()
        fig.tight_layout()
        save(fig, os.path.join(out, "piv_series.png"))


if __name__ == "__main__":
    main()
