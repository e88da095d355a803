"""Runs the LBM accuracy-cost and stability sweeps through `mlf lbm drag --json` and writes CSVs.

usage: /usr/bin/python3 workflows/plots/lbm_sweeps.py MLF_EXE OUT_DIR [cost|stability|all]
  cost:      SC phi = 0.343, d in {8,12,16,24,32} x {bounce_back, cli, bouzidi} x {bgk, trt}, Stokes flow;
             error against Zick & Homsy 1982 (K = 15.4) and wall time -> lbm_error_cost.csv
  stability: SC phi = 0.2, d = 8, (tau, Re) grid for bgk and trt; exit status 0 = stable,
             3 = diverged (SolverError), 2 = rejected by the sizing (Mach limit) -> lbm_stability.csv
"""
import csv
import json
import os
import subprocess
import sys

ZH_0343 = 15.4


def run(exe, args):
    p = subprocess.run([exe, "-q", "lbm", "drag", "--json"] + args, capture_output=True, text=True)
    out = json.loads(p.stdout) if p.returncode == 0 and p.stdout.strip() else None
    return p.returncode, out


def cost(exe, out_dir):
    rows = []
    for coll in ["trt", "bgk"]:
        for bnd in ["bounce_back", "cli", "bouzidi"]:
            for d in [8, 12, 16, 24, 32]:
                rc, r = run(exe, ["--array", "sc", "--phi", "0.343", "--re", "0", "--d", str(d),
                                  "--collision", coll, "--boundary", bnd])
                if r is None:
                    print(f"{coll} {bnd} d={d}: exit {rc}", file=sys.stderr)
                    continue
                err = r["F_t"] / ZH_0343 - 1
                rows.append({"collision": coll, "boundary": bnd, "d": d, "d_lattice": r["d_lattice"],
                             "box": r["box"], "tau": r["tau"], "F_t": r["F_t"], "error": err,
                             "steps": r["steps"], "wall_s": r["wall_s"]})
                print(f"{coll} {bnd} d={d}: F_t={r['F_t']:.4f} err={100*err:+.2f}% {r['wall_s']:.2f}s", file=sys.stderr)
    write(os.path.join(out_dir, "lbm_error_cost.csv"), rows)


def stability(exe, out_dir):
    rows = []
    for coll in ["bgk", "trt"]:
        for tau in [0.5005, 0.501, 0.502, 0.505, 0.51, 0.52, 0.55, 0.6]:
            for re in [1, 10, 30, 100, 300]:
                rc, r = run(exe, ["--array", "sc", "--phi", "0.2", "--d", "8", "--re", str(re), "--tau", str(tau),
                                  "--collision", coll, "--max-steps", "100000", "--allow-unconverged",
                                  "--mach-max", "0.3"])
                status = {0: "stable", 3: "diverged", 2: "rejected"}.get(rc, f"exit{rc}")
                rows.append({"collision": coll, "tau": tau, "re": re, "status": status,
                             "F_t": r["F_t"] if r else "", "converged": r["converged"] if r else ""})
                print(f"{coll} tau={tau} Re={re}: {status}", file=sys.stderr)
    write(os.path.join(out_dir, "lbm_stability.csv"), rows)


def write(path, rows):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path + ".tmp", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    os.replace(path + ".tmp", path)
    print(path)


if __name__ == "__main__":
    exe, out_dir = sys.argv[1], sys.argv[2]
    what = sys.argv[3] if len(sys.argv) > 3 else "all"
    if what in ("cost", "all"):
        cost(exe, out_dir)
    if what in ("stability", "all"):
        stability(exe, out_dir)
