"""Regenerates example_drag_table.csv: BVK drag plus 3 % Gaussian noise (usage below).

    /usr/bin/python3 cases/data/make_example_drag_table.py build/mlf > cases/data/example_drag_table.csv

The true values come from the mlf executable itself (`mlf drag eval bvk --json`: Beetstra, van der
Hoef & Kuipers, AIChE J. 53:489 (2007), docs/physics/drag.md §2.7), so the table is exactly the law of
the library. Each F_d is multiplied by (1 + 0.03 z), z standard normal from Python's own
Mersenne Twister seeded with 20261213 (random.Random, stable across Python versions); sigma is
the stated one-standard-deviation noise 0.03 F_d,true.
"""
import json
import random
import subprocess
import sys

PHI = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]
RE = [1.0, 3.0, 10.0, 30.0, 100.0, 300.0]
NOISE = 0.03
SEED = 20261213


def main(mlf):
    rng = random.Random(SEED)
    print("# Example drag table for mlf fit drag / mlf drag compare (cases/data/README.md).")
    print(f"# F_d = BVK (Beetstra, van der Hoef & Kuipers 2007) x (1 + {NOISE} z), z ~ N(0,1), seed {SEED};")
    print(f"# sigma = {NOISE} x F_d,true. F_t = F_d/(1-phi). Made by cases/data/make_example_drag_table.py.")
    print("phi,re,F_d,F_t,sigma")
    for phi in PHI:
        for re in RE:
            out = subprocess.run([mlf, "drag", "eval", "bvk", "--phi", str(phi), "--re", str(re), "--json"],
                                 check=True, capture_output=True, text=True).stdout
            true = json.loads(out)["F_d"]
            f = true * (1.0 + NOISE * rng.gauss(0.0, 1.0))
            print(f"{phi:g},{re:g},{f:.6g},{f / (1 - phi):.6g},{NOISE * true:.6g}")


if __name__ == "__main__":
    main(sys.argv[1])
