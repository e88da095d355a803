#!/bin/sh
# Runs OpenFOAM's twoPhaseEulerFoam/laminar/fluidisedBed tutorial (Debian's `openfoam` and
# `openfoam-examples` packages, installed here on demand) to END seconds on one process, and mlf's
# twin scene (cases/tfm_openfoam_fluidised_bed.toml, same grid and simulated time) with `mlf run`;
# prints each one's wall and CPU time, time steps, cell-steps/s and the ratios, then compares the
# answers averaged over END/2..END (bed height, ΔP/W, width-averaged ε_s profile; compare.py),
# writing openfoam_twin_profile.csv and .png into OUT_DIR.
# Usage: bench/peers/openfoam/run.sh [path/to/mlf] [END seconds, default 2] [OUT_DIR, default the work folder]
# Time it under the shared lock: flock /tmp/mlf-timing.lock bench/peers/openfoam/run.sh
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
mlf=$(cd "$(dirname "${1:-$root/build/mlf}")" && pwd)/$(basename "${1:-$root/build/mlf}")
end=${2:-2}
. "$here/tutorial.sh"
openfoam_tutorial twoPhaseEulerFoam twoPhaseEulerFoam/laminar/fluidisedBed
out=${3:-$work}
mkdir -p "$out"
out=$(cd "$out" && pwd)
t0=$(/usr/bin/python3 -c "print($end / 2)")
cp -r "$tutorial"/. "$work"/of
cd "$work"/of
find . -name '*.gz' -exec gunzip -f {} +
[ -f 0/alpha.particles.orig ] && cp 0/alpha.particles.orig 0/alpha.particles
[ -f 0/alpha.air.orig ] && cp 0/alpha.air.orig 0/alpha.air
# END seconds, one write at the end; the tutorial's fieldAverage (alpha.particles, p, U) from END/2.
sed -i -e "s/^endTime .*/endTime         $end;/" -e "s/^writeInterval .*/writeInterval   $end;/" \
    -e "s/^\(\s*\)writeControl    writeTime;/\1writeControl    writeTime;\n\1timeStart       $t0;/" system/controlDict
blockMesh > log.blockMesh 2>&1
setFields > log.setFields 2>&1
cells=$(grep -m1 "nCells" log.blockMesh | awk '{print $2}')
uptime | sed 's/^/load before openfoam: /'
/usr/bin/time -f "%e %U" -o time.txt twoPhaseEulerFoam > log.twoPhaseEulerFoam 2>&1
steps=$(grep -c "^Time = " log.twoPhaseEulerFoam)
# mlf's twin to the same time, fields every 10 ms (the averages read them).
cd "$work"
sed -e "s/^end_time = .*/end_time = $end/" -e "s/^fields = .*//" "$root/cases/tfm_openfoam_fluidised_bed.toml" > twin.toml
uptime | sed 's/^/load before mlf: /'
/usr/bin/time -f "%e %U" -o mlf_time.txt "$mlf" run twin.toml --out "$work/mlf" > mlf.log 2>&1 || { cat mlf.log >&2; exit 1; }
uptime | sed 's/^/load after: /'
/usr/bin/python3 - "$work" "$steps" "$cells" "$end" <<'PY'
import json, sys
work, steps, cells, end = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4])
of_wall, of_cpu = map(float, open(f"{work}/of/time.txt").read().split()[-2:])
mlf_wall, mlf_cpu = map(float, open(f"{work}/mlf_time.txt").read().split()[-2:])
d = json.load(open(f"{work}/mlf/manifest.json"))["derived"]["tfm"]
of_rate = cells * steps / of_wall
print(f"openfoam twoPhaseEulerFoam (1 process): {cells} cells, {steps} steps to {end} s, wall {of_wall:.1f} s, "
      f"cpu {of_cpu:.1f} s, {of_rate:.4g} cell-steps/s")
print(f"mlf run (twin): {d['cells']} cells, {d['steps']} steps to {end} s (mean dt {d['dt_mean_s']:.3g} s, "
      f"smallest {d['dt_min_s']:.3g} s), wall {mlf_wall:.1f} s (solver {d['wall_s']:.1f} s), cpu {mlf_cpu:.1f} s, "
      f"{d['cell_steps_per_s']:.4g} cell-steps/s; steps set by {d['dt_limited_by']}")
print(f"openfoam / mlf: wall {of_wall / mlf_wall:.3g}x, cpu {of_cpu / mlf_cpu:.3g}x")
PY
/usr/bin/python3 "$here/compare.py" "$work/of" "$work/mlf" "$t0" "$end" "$out/openfoam_twin_profile.csv" "$out/openfoam_twin_profile.png"
echo "OpenFOAM case and logs: $work/of; mlf run: $work/mlf"
