#!/usr/bin/env python3
"""The bias table of docs/solver-studies.md from bench/bias-study.sh's folder (issue 32 item 2).

    python3 bench/bias_table.py OUT REF VARIANT [VARIANT ...]

REF is the reference variant (the committed-state update at the finest load step), the others
are compared with it over the packings that every named variant completed (its run folder has
macro.csv and observables.json, which `femxdem report` writes). Per variant:

- the ensemble mean q/sigma3 curve on the grid every 0.2 % of e11 to 6 %, and its largest gap to
  REF's mean after REF's peak, relative to REF's mean (what bench/relax_table.py measures);
- DEM steps against REF, Newton iterations (median of the runs' sums);
- the band at the end, from each run's observables.json: its angle (folded to 0-90), width in
  elements (area / length of the main segment), how many bands hold the weak element, and the
  overlap of its elements with REF's band of the same packing (|A & B| / |A | B|, mean);
- the damage outside the band: intact strong bonds outside it at the peak and at the end, % of
  the initial ones.

Means are given with their standard error over the packings (n - 1 in the variance). With
"continued" and "continued-twin" both named, the gap of one's mean curve to the other's is the
two-run floor of the ensemble: a variant whose gap to REF is below it cannot be told from REF.
"""
import csv
import json
import math
import os
import sys

GRID = [round(0.002 * k, 6) for k in range(1, 31)]


def mean_se(xs):
    xs = [x for x in xs if x is not None]
    if not xs:
        return "—"
    m = sum(xs) / len(xs)
    if len(xs) < 2:
        return f"{m:.3g} (1)"
    se = math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1) / len(xs))
    return f"{m:.3g} ± {se:.2g}"


def load_run(path):
    macro = os.path.join(path, "macro.csv")
    obs = os.path.join(path, "observables.json")
    if not (os.path.exists(macro) and os.path.exists(obs)) or os.path.exists(
            os.path.join(path, "INCOMPLETE")):
        return None
    rows = list(csv.DictReader(open(macro)))
    o = json.load(open(obs))["runs"][0]
    q = {round(float(r["eps11"]), 6): float(r["q_over_sigma3"]) for r in rows}
    if any(e not in q for e in GRID):
        return None  # did not reach 6 %
    return {
        "curve": [q[e] for e in GRID],
        "dem_steps": sum(int(r["dem_steps"]) for r in rows),
        "iterations": sum(int(r["newton_iterations"]) for r in rows),
        "band": set(o.get("band_at_end", {}).get("main_segment") or []),
        "obs": o["observables"],
    }


def gap_after_peak(m, ref):
    peak_at = max(range(len(GRID)), key=lambda i: ref[i])
    return max(abs(m[i] - ref[i]) / ref[i] for i in range(peak_at + 1, len(GRID)))


def main(out, variants):
    ref = variants[0]
    runs = {}
    for name in sorted(os.listdir(out)):
        if not name.startswith("s") or "-" not in name:
            continue
        seed, variant = name[1:name.index("-")], name[name.index("-") + 1:]
        if seed.isdigit() and variant in variants and os.path.isdir(os.path.join(out, name)):
            r = load_run(os.path.join(out, name))
            if r:
                runs[(int(seed), variant)] = r
    seeds = sorted({s for s, _ in runs})
    complete = [s for s in seeds if all((s, v) in runs for v in variants)]
    if not complete:
        print(f"bias_table: no packing has every variant of {variants} finished in {out}")
        return 1
    mean = {v: [sum(runs[(s, v)]["curve"][i] for s in complete) / len(complete)
                for i in range(len(GRID))] for v in variants}
    print(f"{len(complete)} packings with every variant finished: {complete} "
          f"(finished per variant: " +
          ", ".join(f"{v} {sum(1 for s in seeds if (s, v) in runs)}" for v in variants) + ")")
    if "continued" in variants and "continued-twin" in variants:
        floor = gap_after_peak(mean["continued-twin"], mean["continued"])
        print(f"two-run floor (continued-twin against continued): {100 * floor:.1f} %")
    print()
    print(f"| variant | mean-curve gap to {ref} after its peak | DEM steps / {ref} | "
          "Newton iterations (median) | mean peak q/σ3 | mean q/σ3 at 2 / 4 / 6 % | "
          "band angle [°] | band width [elements] | bands through the weak element | "
          f"band overlap with {ref} | strong bonds intact outside the band at the peak / end [%] |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for v in variants:
        m = mean[v]
        ratio = [runs[(s, v)]["dem_steps"] / runs[(s, ref)]["dem_steps"] for s in complete]
        its = sorted(runs[(s, v)]["iterations"] for s in complete)
        ob = [runs[(s, v)]["obs"] for s in complete]
        overlap = []
        for s in complete:
            a, b = runs[(s, v)]["band"], runs[(s, ref)]["band"]
            overlap.append(len(a & b) / len(a | b) if a | b else None)
        through = sum(1 for o in ob if o.get("band_through_weak") == 1)
        gap = "—" if v == ref else f"{100 * gap_after_peak(m, mean[ref]):.1f} %"
        print(f"| {v} | {gap} | {sum(ratio) / len(ratio):.2f} | {its[len(its) // 2]} | "
              f"{max(m):.2f} | {m[9]:.2f} / {m[19]:.2f} / {m[29]:.2f} | "
              f"{mean_se([o.get('band_angle') for o in ob])} | "
              f"{mean_se([o.get('band_width_cells') for o in ob])} | {through} of {len(ob)} | "
              f"{mean_se(overlap)} | {mean_se([o.get('strong_out_peak_pct') for o in ob])} / "
              f"{mean_se([o.get('strong_out_end_pct') for o in ob])} |")
    return 0


if __name__ == "__main__":
    if len(sys.argv) < 4:
        print(__doc__)
        sys.exit(2)
    sys.exit(main(sys.argv[1], sys.argv[2:]))
