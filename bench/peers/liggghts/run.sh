#!/bin/sh
# Times the settled full-scale bed of Deen et al. (2006) (dpm/benchmark.hpp, packed_bed) in mlf and
# in LIGGGHTS (Debian's `liggghts` package, installed here on demand) on the same bed, at 1 and 2
# threads/ranks, and prints particle-steps per second and the ratio mlf/LIGGGHTS.
# mlf settles the bed once and writes it as a LIGGGHTS data file; both codes then restart it at
# rest with e_n = 0.97, relax RELAX steps and time STEPS steps.
# Usage: bench/peers/liggghts/run.sh [path/to/mlf] [steps]
#   SKIN=... (m, LIGGGHTS neighbour skin; default 0.05 d = 1.25e-4 m)
#   FREE_FALL=1 also runs the free-fall scene (in.settle) in both codes.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
mlf=$(realpath "${1:-$here/../../../build/mlf}")
steps=${2:-4000}
relax=1000
skin=${SKIN:-0.000125}
if ! command -v liggghts >/dev/null 2>&1; then
    echo "installing Debian's liggghts package" >&2
    apt-get install -y liggghts >/dev/null
fi
# Coefficients from the same formulas as mlf (dpm/contact_model.hpp, overlap end), for k_n and e_n.
coefficients() {
    /usr/bin/python3 - "$1" "$2" <<'PY'
import math, sys
kn, e = float(sys.argv[1]), float(sys.argv[2])
d, rho = 2.5e-3, 2526.0
m = rho * math.pi * d**3 / 6
meff = m / 2
l = math.log(e)
gn = 2 * math.sqrt(kn * meff) * abs(l) / math.sqrt(math.pi**2 + l * l)
tc = math.pi / math.sqrt(kn / meff - (gn / (2 * meff))**2)
print(f"KN={kn} KT={kn*2/7} GN={gn/meff} GT={gn/2/meff} DT={tc/20}")
PY
}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
uptime
json=$("$mlf" -q bench dpm --json --packed-only --packed-steps "$steps" --packed-bed-out "$work/packed.data")
n=$(awk '/ atoms$/ {print $1; exit}' packed.data)
eval "$(coefficients 7000 0.97)"
for np in 1 2; do
    run="liggghts"
    [ "$np" = 1 ] || run="mpirun --allow-run-as-root --oversubscribe -np $np liggghts"
    $run -in "$here/in.packed" -var DATA packed.data -var SKIN "$skin" -var KN $KN -var KT $KT -var GN $GN \
        -var GT $GT -var DT $DT -var RELAX $relax -var STEPS $steps -log log.packed.$np >/dev/null
    # The last "Loop time" line is the timed run of $steps steps.
    loop=$(grep "Loop time" log.packed.$np | tail -1 | awk '{print $4}')
    contacts=$(awk '/^ *Step/ {s=1; next} s && NF==4 {c=$4} /^Loop time/ {s=0} END {print c}' log.packed.$np)
    echo "liggghts np=$np: $(/usr/bin/python3 -c "print(f'{$n*$steps/$loop:.4g}')") particle-steps/s (loop $loop s, $(/usr/bin/python3 -c "print(f'{$contacts/$n:.2f}')") pair contacts/particle)"
    eval "lig_$np=$loop"
done
/usr/bin/python3 - "$json" "$lig_1" "$lig_2" "$steps" "$n" <<'PY'
import json, sys
r = json.loads(sys.argv[1]); l1, l2, steps, n = float(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5])
lig = {1: n * steps / l1, 2: n * steps / l2}
pb = r["packed_bed"]
for e in pb["runs"]:
    t = e["threads"]
    print(f"mlf {t} thread(s): {e['particle_steps_per_s']:.4g} particle-steps/s "
          f"({e['contacts_per_particle']:.2f} pair + {e['wall_contacts_per_particle']:.2f} wall contacts/particle); "
          f"mlf/liggghts = {e['particle_steps_per_s']/lig[t]:.2f}")
print(f"mlf 2-thread efficiency {pb['two_thread_efficiency']:.2f}; liggghts 2-rank efficiency {lig[2]/(2*lig[1]):.2f}")
PY
if [ "${FREE_FALL:-0}" = 1 ]; then
    eval "$(coefficients 1e4 0.9)"
    for np in 1 2; do
        run="liggghts"
        [ "$np" = 1 ] || run="mpirun --allow-run-as-root --oversubscribe -np $np liggghts"
        $run -in "$here/in.settle" -var KN $KN -var KT $KT -var GN $GN -var GT $GT -var DT $DT -var STEPS $steps \
            -log log.settle.$np >/dev/null
        loop=$(grep "Loop time" log.settle.$np | tail -1 | awk '{print $4}')
        echo "liggghts free fall np=$np: $(/usr/bin/python3 -c "print(f'{20000*$steps/$loop:.4g}')") particle-steps/s"
    done
    "$mlf" -q bench dpm --steps "$steps" --gas-steps 4 --bubbling-particles 2000 | grep -v bubbling
fi
