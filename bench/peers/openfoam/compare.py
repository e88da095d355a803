"""The same answer from OpenFOAM's twoPhaseEulerFoam fluidisedBed tutorial and mlf's twin: the
time-averaged (T0..T1) bed height, pressure drop and width-averaged solids-fraction profile of both
runs, written as a CSV of both profiles and a PNG chart, and printed as one JSON line.

usage: compare.py OPENFOAM_CASE MLF_TFM_DIR T0 T1 OUT_CSV OUT_PNG

OPENFOAM_CASE: the run's case folder (the time folder T1 holds fieldAverage's alpha.particlesMean
and pMean, averaged from T0 on); MLF_TFM_DIR: the folder of `mlf run` that holds the twin's
series.csv and fields.h5 (samples with T0 < t <= T1 are averaged).

Definitions (the same for both codes): the profile is ε_s averaged over the width (all cells of a
row), then over time; the bed height is the lowest height where that profile falls below 0.1
(linear between row centres); ΔP is the inlet-face pressure (linear extrapolation of the two bottom
rows' width means) minus the outlet pressure minus the gas head ρ_g g H, divided by the bed weight
W = ε_bed H_bed (ρ_s − ρ_g) g of the initial bed; the solids centroid is ∫ z ε_s dz / ∫ ε_s dz of
the profile (a bed-height measure that does not depend on a threshold).
"""
import csv
import json
import os
import re
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../../workflows/plots"))
from mlfplot import plt, save  # noqa: E402

NX, NZ, HEIGHT = 30, 200, 1.0
RHO_S, EPS_BED, BED = 2500.0, 0.55, 0.5
G = 9.81
BED_EDGE = 0.1


def foam_field(path):
    """The internalField of an ASCII OpenFOAM volScalarField (uniform or a list)."""
    text = open(path).read()
    m = re.search(r"internalField\s+uniform\s+([-+0-9.eE]+)", text)
    if m:
        return np.full(NX * NZ, float(m.group(1)))
    m = re.search(r"internalField\s+nonuniform\s+List<scalar>\s*(\d+)\s*\(", text)
    n = int(m.group(1))
    values = np.array(text[m.end():].split(")", 1)[0].split(), dtype=float)
    assert values.size == n == NX * NZ, path
    return values


def foam_time_dir(case, t):
    names = [d for d in os.listdir(case) if re.fullmatch(r"[0-9.eE+-]+", d)]
    return os.path.join(case, min(names, key=lambda d: abs(float(d) - t)))


def bed_height(z, profile):
    for k in range(1, len(profile)):
        if profile[k] < BED_EDGE <= profile[k - 1]:
            return z[k - 1] + (profile[k - 1] - BED_EDGE) / (profile[k - 1] - profile[k]) * (z[k] - z[k - 1])
    return float("nan")


def centroid(z, profile):
    return float((z * profile).sum() / profile.sum())


def inlet_pressure(rows):
    return 1.5 * rows[0] - 0.5 * rows[1]


def main():
    case, mlf_dir, t0, t1, out_csv, out_png = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4]), sys.argv[5], sys.argv[6]
    dz = HEIGHT / NZ
    z = (np.arange(NZ) + 0.5) * dz

    # OpenFOAM: fieldAverage means over [t0, t1]; the gas density from the final T.air and p.
    tdir = foam_time_dir(case, t1)
    of_eps = foam_field(os.path.join(tdir, "alpha.particlesMean")).reshape(NZ, NX).mean(axis=1)
    of_p = foam_field(os.path.join(tdir, "pMean")).reshape(NZ, NX).mean(axis=1)
    t_air = foam_field(os.path.join(tdir, "T.air")).reshape(NZ, NX)
    p_now = foam_field(os.path.join(tdir, "p")).reshape(NZ, NX)
    rho_air = p_now / (8314.47 / 28.9 * t_air)  # perfect gas, molWeight 28.9 (thermophysicalProperties.air)
    p_out = 1e5
    of_head = G * dz * rho_air.mean(axis=1).sum()

    # mlf: the fields of every sample in (t0, t1], ΔP from series.csv.
    with open(os.path.join(mlf_dir, "series.csv")) as f:
        rows = [r for r in csv.DictReader(f) if t0 < float(r["time_s"]) <= t1 + 1e-9]
    mlf_dp = np.array([float(r["dp_Pa"]) for r in rows])
    with h5py.File(os.path.join(mlf_dir, "fields.h5"), "r") as h5:
        steps = [k for k in h5.keys() if k.startswith("step_") and t0 < float(h5[k].attrs["time"]) <= t1 + 1e-9]
        mlf_eps = np.mean([np.asarray(h5[k]["eps_s"][()]).reshape(NZ, NX).mean(axis=1) for k in steps], axis=0)
    W = EPS_BED * BED * (RHO_S - rho_air.mean()) * G
    of_dp = inlet_pressure(of_p) - p_out - of_head

    result = {
        "window_s": [t0, t1],
        "mlf_samples": len(steps),
        "bed_height_m": {"openfoam": bed_height(z, of_eps), "mlf": bed_height(z, mlf_eps)},
        "dp_over_weight": {"openfoam": of_dp / W, "mlf": float(mlf_dp.mean()) / W},
        "solids_centroid_m": {"openfoam": centroid(z, of_eps), "mlf": centroid(z, mlf_eps)},
        "mlf_dp_std_over_weight": float(mlf_dp.std()) / W,
        # The window's two halves: how much the time mean of a slugging bed moves over half a window.
        "mlf_dp_half_window_means_over_weight": [float(h.mean()) / W for h in np.array_split(mlf_dp, 2)],
        "eps_profile_rms_difference": float(np.sqrt(np.mean((mlf_eps - of_eps) ** 2))),
        "weight_Pa": W,
        "openfoam_gas_temperature_in_bed_K": float(t_air[: int(BED / dz)].mean()),
        "openfoam_gas_density_in_bed_kg_m3": float(rho_air[: int(BED / dz)].mean()),
    }
    bh = result["bed_height_m"]
    result["bed_height_difference"] = bh["mlf"] / bh["openfoam"] - 1.0
    dpw = result["dp_over_weight"]
    result["dp_difference"] = dpw["mlf"] / dpw["openfoam"] - 1.0

    os.makedirs(os.path.dirname(out_csv) or ".", exist_ok=True)
    tmp = out_csv + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["z_m", "eps_s_openfoam", "eps_s_mlf"])
        for k in range(NZ):
            w.writerow([f"{z[k]:.4f}", f"{of_eps[k]:.5f}", f"{mlf_eps[k]:.5f}"])
    os.replace(tmp, out_csv)

    fig, ax = plt.subplots(figsize=(6.0, 6.5))
    ax.plot(of_eps, z, label=f"OpenFOAM twoPhaseEulerFoam (bed {bh['openfoam']:.3f} m, ΔP/W {dpw['openfoam']:.3f})",
            color="tab:blue")
    ax.plot(mlf_eps, z, "--", label=f"mlf tfm twin (bed {bh['mlf']:.3f} m, ΔP/W {dpw['mlf']:.3f})", color="tab:red")
    ax.axvline(BED_EDGE, color="grey", linewidth=0.8, linestyle=":")
    ax.set_xlabel(f"solids fraction, width- and time-averaged over {t0:g}–{t1:g} s")
    ax.set_ylabel("height z [m]")
    ax.set_xlim(0, 0.65)
    ax.set_ylim(0, HEIGHT)
    ax.set_title("fluidisedBed tutorial: OpenFOAM against the mlf twin", fontsize=10)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.11))
    save(fig, out_png)
    print(json.dumps(result))


if __name__ == "__main__":
    main()
