#!/usr/bin/env python3
"""The macro relaxation table of docs/performance.md from bench/teach-relax.sh's folder.

    python3 bench/relax_table.py OUT [RULE ...]

RULE: the rules to tabulate, the first the one the others are compared with
(default: fixed400 fixed1000 rest1e-2).

Per rule (fixed400, fixed1000, rest1e-2): how many packings reach the end, DEM steps against
fixed400 on the packings both reach the end with, VE calls not at rest, and the mean q/sigma3
curve over the packings every rule completes, as the largest gap to fixed400's after the peak
(relative to fixed400's mean curve).
"""
import csv
import os
import sys

RULES = ["fixed400", "fixed1000", "rest1e-2"]


def load(path):
    rows = list(csv.DictReader(open(path)))
    # The nominal steps only (a cut sub-step's rows sit between them).
    return rows


def main(out, rules):
    global RULES
    RULES = rules
    base = RULES[0]
    runs = {}
    for name in sorted(os.listdir(out)):
        for rule in RULES:
            if name.endswith("-" + rule) and os.path.isdir(os.path.join(out, name)):
                seed = int(name[1:name.index("-")])
                done = os.path.join(out, name, "macro.csv")
                failed = os.path.join(out, name, "failed", "macro.csv")
                path = done if os.path.exists(done) else failed
                if os.path.exists(path):
                    runs[(seed, rule)] = (load(path), os.path.exists(done))
    seeds = sorted({s for s, _ in runs})
    complete = [s for s in seeds if all(runs.get((s, r), (None, False))[1] for r in RULES)]
    grid = [round(0.002 * k, 6) for k in range(1, 31)]

    def curve(rows):
        q = {round(float(r["eps11"]), 6): float(r["q_over_sigma3"]) for r in rows}
        return [q.get(e) for e in grid]

    mean = {}
    for rule in RULES:
        curves = [curve(runs[(s, rule)][0]) for s in complete]
        mean[rule] = [sum(c[i] for c in curves) / len(curves) for i in range(len(grid))]
    ref = mean[base]
    peak_at = max(range(len(grid)), key=lambda i: ref[i])
    print(f"packings {seeds[0]}-{seeds[-1]}; mean curves over the {len(complete)} that every rule "
          f"completes: {complete}")
    print(f"| rule | reached 6 % | DEM steps / {base} | Newton iterations (median) | "
          "VE calls not at rest | mean peak q/σ3 | "
          f"mean q/σ3 at 2 / 4 / 6 % | largest mean-curve gap to {base} after its peak |")
    print("|---|---|---|---|---|---|---|---|")
    for rule in RULES:
        reached = sum(1 for s in seeds if runs.get((s, rule), (None, False))[1])
        ratio = [sum(int(r["dem_steps"]) for r in runs[(s, rule)][0]) /
                 sum(int(r["dem_steps"]) for r in runs[(s, base)][0]) for s in complete]
        its = sorted(sum(int(r["newton_iterations"]) for r in runs[(s, rule)][0]) for s in complete)
        calls = sum(int(r["ve_calls"]) for s in seeds if (s, rule) in runs for r in runs[(s, rule)][0])
        capped = sum(int(r["relax_capped"]) for s in seeds if (s, rule) in runs
                     for r in runs[(s, rule)][0])
        m = mean[rule]
        gap = max(abs(m[i] - ref[i]) / ref[i] for i in range(peak_at + 1, len(grid)))
        print(f"| {rule} | {reached} of {len(seeds)} | {min(ratio):.2f}–{max(ratio):.2f} "
              f"(mean {sum(ratio) / len(ratio):.2f}) | {its[len(its) // 2]} | "
              f"{100 * capped / calls:.1f} % | {max(m):.2f} | "
              f"{m[9]:.2f} / {m[19]:.2f} / {m[29]:.2f} | {100 * gap:.1f} % |")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out/teach-relax",
         sys.argv[2:] if len(sys.argv) > 2 else RULES)
