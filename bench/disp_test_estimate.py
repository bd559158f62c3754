#!/usr/bin/env python3
"""What `macro.newton.disp_test: "estimated_error"` would cost a committed run, from its Newton log.

    python3 bench/disp_test_estimate.py RUN_DIR [RUN_DIR ...]

For every step whose committed attempt converged on the frozen operator (AEO) in three or more
iterations, the contraction rate of its last corrections, rho = sqrt(c[n] / c[n-2]) with c the
UNORM/DNORM of each iteration (as estimated_disp_error in engine/src/fem/newton_criteria.cpp takes
it from UNORM), and the estimated distance to the solution rho / (1 - rho) * UNORM/DNORM. Where
that exceeds tol_disp (read from the run's scene.json, default 0.05), the iterations the test
would add if the corrections kept contracting at rho: ceil(log(tol (1 - rho) / (rho c[n])) /
log(rho)); and whether the attempt would then pass its iteration budget (macro.newton
.max_iterations, default 30), i.e. end in a cut instead. An extrapolation from the log, not a run
with the test on: the iterates after the last are not known.
"""
import csv
import json
import math
import os
import sys


def settings(run):
    try:
        scene = json.load(open(os.path.join(run, "scene.json")))
    except (OSError, ValueError):
        scene = {}
    newton = scene.get("macro", {}).get("newton", {})
    return newton.get("tol_disp", 0.05), newton.get("max_iterations", 30)


def estimate(run):
    tol, budget = settings(run)
    attempts = {}
    for r in csv.DictReader(open(os.path.join(run, "newton.csv"))):
        attempts.setdefault((int(r["step"]), int(r["attempt"])), []).append(r)
    steps = exceed = beyond = 0
    extra = []
    for rows in attempts.values():
        last = rows[-1]
        if last["outcome"] != "converged" or last["operator"] != "aeo":
            continue
        c = [float(x["disp_ratio"]) for x in rows if x["disp_ratio"] not in ("", "nan")]
        if len(c) < 3:
            continue
        steps += 1
        rho = math.sqrt(c[-1] / c[-3]) if c[-3] > 0 else math.inf
        if rho >= 1:
            exceed += 1
            beyond += 1
            continue
        est = rho / (1 - rho) * c[-1]
        if est <= tol:
            continue
        exceed += 1
        more = math.ceil(math.log(tol * (1 - rho) / (rho * c[-1])) / math.log(rho))
        extra.append(more)
        if len(rows) + more > budget:
            beyond += 1
    extra.sort()
    med = extra[len(extra) // 2] if extra else 0
    return steps, exceed, med, beyond, tol, budget


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__.split("\n\n")[1])
    print("| run | AEO-converged steps (≥ 3 iterations) | estimated error > tol_disp | "
          "more iterations needed (median) | past the iteration budget |")
    print("|---|---|---|---|---|")
    for run in sys.argv[1:]:
        steps, exceed, med, beyond, tol, budget = estimate(run)
        print(f"| {os.path.basename(os.path.normpath(run))} | {steps} | {exceed} (tol {tol:g}) | "
              f"{med} | {beyond} (budget {budget}) |")


if __name__ == "__main__":
    main()
