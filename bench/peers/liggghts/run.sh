#!/bin/sh
# Runs the settling-bed scene in LIGGGHTS (Debian's `liggghts` package, installed here on demand)
# and in mlf (`mlf bench dpm`), at 1 and 2 threads/ranks, and prints the ratio of particle-steps
# per second. Usage: bench/peers/liggghts/run.sh [path/to/mlf] [steps]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
mlf=${1:-$here/../../../build/mlf}
steps=${2:-2000}
if ! command -v liggghts >/dev/null 2>&1; then
    echo "installing Debian's liggghts package" >&2
    apt-get install -y liggghts >/dev/null
fi
# Coefficients of the mlf scene, from the same formulas (dpm/contact_model.hpp, overlap end).
eval "$(/usr/bin/python3 - <<'PY'
import math
d, rho, kn, e = 2.5e-3, 2526.0, 1e4, 0.9
m = rho * math.pi * d**3 / 6
meff = m / 2
l = math.log(e)
gn = 2 * math.sqrt(kn * meff) * abs(l) / math.sqrt(math.pi**2 + l * l)
tc = math.pi / math.sqrt(kn / meff - (gn / (2 * meff))**2)
print(f"KN={kn} KT={kn*2/7} GN={gn/meff} GT={gn/2/meff} DT={tc/20}")
PY
)"
work=$(mktemp -d)
cd "$work"
for np in 1 2; do
    start=$(date +%s.%N)
    if [ "$np" = 1 ]; then
        liggghts -in "$here/in.settle" -var KN $KN -var KT $KT -var GN $GN -var GT $GT -var DT $DT -var STEPS $steps -log log.$np >/dev/null
    else
        mpirun --allow-run-as-root --oversubscribe -np $np liggghts -in "$here/in.settle" -var KN $KN -var KT $KT -var GN $GN -var GT $GT -var DT $DT -var STEPS $steps -log log.$np >/dev/null
    fi
    # The last "Loop time" line is the timed run of $steps steps.
    loop=$(grep "Loop time" log.$np | tail -1 | awk '{print $4}')
    echo "liggghts np=$np: $(/usr/bin/python3 -c "print(f'{20000*$steps/$loop:.4g}')") particle-steps/s (loop $loop s)"
    eval "lig_$np=$loop"
done
json=$("$mlf" bench dpm --json --steps "$steps" --gas-steps 4 --bubbling-particles 2000)
/usr/bin/python3 - "$json" "$lig_1" "$lig_2" "$steps" <<'PY'
import json, sys
r = json.loads(sys.argv[1]); l1, l2, steps = float(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4])
lig = {1: 20000 * steps / l1, 2: 20000 * steps / l2}
for e in r["settling_bed"]:
    t = e["threads"]
    print(f"mlf {t} thread(s): {e['particle_steps_per_s']:.4g} particle-steps/s; mlf/liggghts = {e['particle_steps_per_s']/lig[t]:.2f}")
print(f"mlf 2-thread efficiency {r['settling_two_thread_efficiency']:.2f}; liggghts 2-rank efficiency {lig[2]/(2*lig[1]):.2f}")
PY
rm -rf "$work"
