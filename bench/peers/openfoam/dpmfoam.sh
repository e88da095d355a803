#!/bin/sh
# Coupled CFD-DEM against OpenFOAM: runs DPMFoam's "Goldschmidt" tutorial (Debian's `openfoam` and
# `openfoam-examples` packages, installed here on demand: 24 750 soft spheres of 2.5 mm in a
# 150 x 15 x 450 mm bed, air at 1.875 m/s) to END seconds on one process, and mlf's twin of it
# (cases/dpm_openfoam_goldschmidt.toml, same particles, contacts, drag, gas and mesh) to the same
# time on one thread. Prints, every WRITE seconds, both codes' pressure drop and bed height
# (2 x the mean particle height, as mlf's series.csv defines it), and the wall and CPU time per
# simulated second of each with their ratio; writes the table to OUT/dpmfoam_compare.csv.
# Usage: bench/peers/openfoam/dpmfoam.sh [path/to/mlf] [END s, default 0.05] [WRITE s, default 0.01] [OUT]
# Time it alone on the machine: flock /tmp/mlf-timing.lock bench/peers/openfoam/dpmfoam.sh ...
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
mlf=${1:-$root/build/mlf}
end=${2:-0.05}
write=${3:-0.01}
out=${4:-$(mktemp -d)}
mkdir -p "$out"
. "$here/tutorial.sh"
openfoam_tutorial DPMFoam lagrangian/DPMFoam/Goldschmidt
cp -r "$tutorial"/. "$work"/
cd "$work"
find . -name '*.gz' -exec gunzip -f {} +
# Shortened to END, fields in ascii every WRITE seconds (read back below).
sed -i -e "s/^endTime .*/endTime         $end;/" -e "s/^writeInterval .*/writeInterval   $write;/" \
    -e "s/^writeFormat .*/writeFormat     ascii;/" system/controlDict
blockMesh > log.blockMesh 2>&1
start=$(date +%s.%N)
DPMFoam > log.DPMFoam 2>&1
stop=$(date +%s.%N)
of_cpu=$(grep "^ExecutionTime" log.DPMFoam | tail -1 | awk '{print $3}')
# mlf's twin, to the same time, series every WRITE seconds.
sed -e "s/^end_time = .*/end_time = $end/" -e "s/^output_interval = .*/output_interval = $write/" \
    "$root/cases/dpm_openfoam_goldschmidt.toml" > "$out/mlf_twin.toml"
mstart=$(date +%s.%N)
(cd "$root" && /usr/bin/time -f "%U %S" -o "$out/mlf_cpu.txt" "$mlf" run "$out/mlf_twin.toml" --out "$out/mlf" \
    > "$out/mlf.log" 2>&1)
mstop=$(date +%s.%N)
/usr/bin/python3 - "$work" "$out" "$start" "$stop" "$of_cpu" "$mstart" "$mstop" "$end" <<'PY'
import csv, glob, os, re, sys
work, out = sys.argv[1], sys.argv[2]
of_wall = float(sys.argv[4]) - float(sys.argv[3])
of_cpu = float(sys.argv[5])
m_wall = float(sys.argv[7]) - float(sys.argv[6])
m_cpu = sum(float(x) for x in open(os.path.join(out, "mlf_cpu.txt")).read().split())
end = float(sys.argv[8])
RHO, G, H = 1.2, 9.81, 0.45   # air density, gravity, bed column height: the gas head is removed
NX, NY, NZ = 2, 30, 90          # the tutorial's mesh (x depth, y width, z height)

def internal_field(path):
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<scalar>\s*(\d+)\s*\(", text)
    if not m:
        m2 = re.search(r"internalField\s+uniform\s+([-0-9.eE+]+)", text)
        return [float(m2.group(1))] * (NX * NY * NZ)
    n = int(m.group(1))
    vals = text[m.end():].split(")", 1)[0].split()
    assert len(vals) == n
    return [float(v) for v in vals]

def of_state(tdir):
    p = internal_field(os.path.join(tdir, "p"))  # kinematic pressure, m^2/s^2
    row = lambda k: sum(p[k * NX * NY:(k + 1) * NX * NY]) / (NX * NY)
    p0 = row(0) + 0.5 * (row(0) - row(1))      # extrapolated to the bottom face, as mlf does
    dp = RHO * p0 - RHO * G * H
    z = []
    with open(os.path.join(tdir, "lagrangian", "kinematicCloud", "positions")) as f:
        for line in f:
            if line.startswith("(") and line.count(" ") >= 2 and line.strip() != "(":
                z.append(float(line.split(")")[0].split()[2]))
    return dp, 2.0 * sum(z) / len(z), len(z)

of = {}
for tdir in glob.glob(os.path.join(work, "[0-9]*")):
    t = float(os.path.basename(tdir))
    if t > 0 and os.path.exists(os.path.join(tdir, "lagrangian", "kinematicCloud", "positions")):
        of[round(t, 6)] = of_state(tdir)
mlf = {}
with open(os.path.join(out, "mlf", "series.csv")) as f:
    for r in csv.DictReader(f):
        mlf[round(float(r["time_s"]), 6)] = (float(r["dp_Pa"]), float(r["bed_height_m"]), float(r["bed_weight_Pa"]))
rows = []
print(f"{'t [s]':>7} {'dP OpenFOAM':>12} {'dP mlf':>9} {'bed h OpenFOAM':>15} {'bed h mlf':>10}")
for t in sorted(of):
    if t in mlf:
        o, m = of[t], mlf[t]
        rows.append({"time_s": t, "dp_openfoam_Pa": o[0], "dp_mlf_Pa": m[0], "bed_height_openfoam_m": o[1],
                     "bed_height_mlf_m": m[1], "bed_weight_Pa": m[2], "parcels_openfoam": o[2]})
        print(f"{t:7.3f} {o[0]:12.1f} {m[0]:9.1f} {o[1]:15.4f} {m[1]:10.4f}")
with open(os.path.join(out, "dpmfoam_compare.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
    w.writeheader()
    w.writerows(rows)
print(f"bed weight per area {rows[-1]['bed_weight_Pa']:.1f} Pa")
print(f"DPMFoam (1 process): wall {of_wall:.1f} s, cpu {of_cpu:.1f} s for {end} s -> "
      f"{of_wall / end:.4g} s wall and {of_cpu / end:.4g} s cpu per simulated second")
print(f"mlf (1 thread):      wall {m_wall:.1f} s, cpu {m_cpu:.1f} s for {end} s -> "
      f"{m_wall / end:.4g} s wall and {m_cpu / end:.4g} s cpu per simulated second")
print(f"ratio DPMFoam/mlf: wall {of_wall / m_wall:.3g}, cpu {of_cpu / m_cpu:.3g}")
PY
echo "OpenFOAM case and logs: $work; mlf run and the table: $out"
