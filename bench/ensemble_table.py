#!/usr/bin/env python3
"""Variants of a scene compared as ensembles over packings, from a folder of runs named
sK-VARIANT (packing K): the bias table of docs/solver-studies.md (bench/bias-study.sh) and the
speed levers' ablation table of docs/speed-accuracy.md (bench/speed-ablation.sh).

    python3 bench/ensemble_table.py [--upto-stop] OUT REF VARIANT [VARIANT ...]

REF is the reference variant (the bias study: the committed-state update at the finest load
step; the ablation: the most accurate configuration), the others are compared with it over the packings that every named variant completed (its run folder has
macro.csv and observables.json, which `femxdem report` writes; a run that stopped, its outputs in
failed/, is listed as such and left out). Per variant:

- the ensemble mean q/sigma3 curve on the strains every run has a committed row at (all of a
  load step's, the coarser one's where two load steps are compared), and its largest gap to REF's
  mean after REF's peak, relative to REF's mean (what bench/relax_table.py measures); a run that
  did not reach the largest final strain of the runs is not finished;
- DEM steps and wall time (macro.csv's wall_s summed) against REF, as the mean of the packings'
  ratios, and Newton iterations (median of the runs' sums); wall times are only comparable
  between runs made side by side on a quiet machine;
- the band at the end, from each run's observables.json: its angle (folded to 0-90), width in
  elements (area / length of the main segment), how many bands hold the weak element, and the
  overlap of its elements with REF's band of the same packing (|A & B| / |A | B|, mean);
- the damage outside the band: intact strong bonds outside it at the peak and at the end, % of
  the initial ones.

Means are given with their standard error over the packings (n - 1 in the variance). For every
named X whose twin X-twin (the same runs perturbed by a solver detail far below any physical
scale, e.g. tol_force 0.0499 for 0.05) is named too, the gap of the twin's mean curve to X's is
printed: the two-run floor of that ensemble. A variant whose gap to REF is below REF's floor
cannot be told from REF at this many packings.

--upto-stop: a run that stopped (failed/macro.csv) counts too, with the rows it committed, and
every figure (costs included) is taken on the strains every run reached: the comparison with a reference that
cannot be solved past some strain (the committed-state update after the peak,
docs/solver-studies.md), up to that strain. A stopped run has no report, so its band columns
are empty.
"""
import csv
import json
import math
import os
import sys

GRID = []  # the strains every finished run has a row at (main sets it)


def mean_se(xs):
    xs = [x for x in xs if x is not None]
    if not xs:
        return "—"
    m = sum(xs) / len(xs)
    if len(xs) < 2:
        return f"{m:.3g} (1)"
    se = math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1) / len(xs))
    return f"{m:.3g} ± {se:.2g}"


def load_run(path, upto_stop=False):
    macro = os.path.join(path, "macro.csv")
    obs = os.path.join(path, "observables.json")
    if upto_stop and os.path.exists(os.path.join(path, "failed", "FAILED")):
        macro = os.path.join(path, "failed", "macro.csv")
        if not os.path.exists(macro):
            return None
        rows = list(csv.DictReader(open(macro)))
        o = {"observables": {}}  # no report: no band
    else:
        if not (os.path.exists(macro) and os.path.exists(obs)) or os.path.exists(
                os.path.join(path, "INCOMPLETE")):
            return None
        rows = list(csv.DictReader(open(macro)))
        o = json.load(open(obs))["runs"][0]
    q = {round(float(r["eps11"]), 6): float(r["q_over_sigma3"]) for r in rows}
    return {
        "q": q,
        "rows": rows,
        "band": set(o.get("band_at_end", {}).get("main_segment") or []),
        "obs": o["observables"],  # {} for a stopped run
    }


def gap_after_peak(m, ref):
    peak_at = max(range(len(GRID)), key=lambda i: ref[i])
    after = range(peak_at + 1, len(GRID))
    return max(abs(m[i] - ref[i]) / ref[i] for i in after) if after else None


def pct(x):
    return "— (no strain after the peak)" if x is None else f"{100 * x:.1f} %"


def main(out, variants, upto_stop=False):
    ref = variants[0]
    runs = {}
    stopped = {}  # variant -> packings whose run stopped (failed/FAILED: a step that cannot converge)
    for name in sorted(os.listdir(out)):
        if not name.startswith("s") or "-" not in name:
            continue
        seed, variant = name[1:name.index("-")], name[name.index("-") + 1:]
        if seed.isdigit() and variant in variants and os.path.isdir(os.path.join(out, name)):
            if os.path.exists(os.path.join(out, name, "failed", "FAILED")):
                stopped.setdefault(variant, []).append(int(seed))
            r = load_run(os.path.join(out, name), upto_stop)
            if r:
                runs[(int(seed), variant)] = r
    if stopped and upto_stop:
        print("stopped before the end (in the table up to the strain every run reached): " +
              ", ".join(f"{v} on packings {sorted(p)}" for v, p in sorted(stopped.items())))
    elif stopped:
        print("stopped before the end (a step that did not converge; not in the table): " +
              ", ".join(f"{v} on packings {sorted(p)}" for v, p in sorted(stopped.items())))
    if not runs:
        print(f"ensemble_table: no finished run of {variants} in {out}")
        return 1
    end = max(max(r["q"]) for r in runs.values())
    if not upto_stop:
        runs = {k: r for k, r in runs.items() if max(r["q"]) >= end - 1e-9}  # reached the end
    seeds = sorted({s for s, _ in runs})
    complete = [s for s in seeds if all((s, v) in runs for v in variants)]
    if not complete:
        print(f"ensemble_table: no packing has every variant of {variants} finished in {out}")
        return 1
    GRID[:] = sorted(set.intersection(*(set(runs[(s, v)]["q"]) for s in complete
                                         for v in variants)) - {0.0})
    for r in runs.values():
        r["curve"] = [r["q"][e] for e in GRID]
        # the cost of the rows in the table's window (--upto-stop: up to the common strain)
        rows = [x for x in r["rows"] if not upto_stop or float(x["eps11"]) <= GRID[-1] + 1e-9]
        r["dem_steps"] = sum(int(x["dem_steps"]) for x in rows)
        r["wall_s"] = sum(float(x.get("wall_s") or 0) for x in rows)
        r["iterations"] = sum(int(x["newton_iterations"]) for x in rows)
    mean = {v: [sum(runs[(s, v)]["curve"][i] for s in complete) / len(complete)
                for i in range(len(GRID))] for v in variants}
    if upto_stop:
        print(f"up to eps11 = {100 * GRID[-1]:.4g} % (the largest strain every run reached)")
    print(f"{len(complete)} packings with every variant finished: {complete} "
          f"(finished per variant: " +
          ", ".join(f"{v} {sum(1 for s in seeds if (s, v) in runs)}" for v in variants) + ")")
    for v in variants:
        if v + "-twin" in variants:
            floor = gap_after_peak(mean[v + "-twin"], mean[v])
            print(f"two-run floor of {v} ({v}-twin against {v}): {pct(floor)}")
    print()
    at = [min(range(len(GRID)), key=lambda i: abs(GRID[i] - f * GRID[-1])) for f in (1 / 3, 2 / 3, 1)]
    at_text = " / ".join(f"{100 * GRID[i]:.3g}" for i in at) + " %"
    print(f"| variant | mean-curve gap to {ref} after its peak | DEM steps / {ref} | wall time / {ref} | "
          f"Newton iterations (median) | mean peak q/σ3 | mean q/σ3 at {at_text} | "
          "band angle [°] | band width [elements] | bands through the weak element | "
          f"band overlap with {ref} | strong bonds intact outside the band at the peak / end [%] |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for v in variants:
        m = mean[v]
        ratio = [runs[(s, v)]["dem_steps"] / runs[(s, ref)]["dem_steps"] for s in complete]
        wall = [runs[(s, v)]["wall_s"] / runs[(s, ref)]["wall_s"] for s in complete
                if runs[(s, ref)]["wall_s"] > 0]
        wall_text = f"{sum(wall) / len(wall):.2f}" if wall else "—"
        its = sorted(runs[(s, v)]["iterations"] for s in complete)
        ob = [runs[(s, v)]["obs"] for s in complete if runs[(s, v)]["obs"]]  # a stopped run has none
        overlap = []
        for s in complete:
            if not (runs[(s, v)]["obs"] and runs[(s, ref)]["obs"]):
                continue
            a, b = runs[(s, v)]["band"], runs[(s, ref)]["band"]
            overlap.append(len(a & b) / len(a | b) if a | b else None)
        through = sum(1 for o in ob if o.get("band_through_weak") == 1)
        gap = "—" if v == ref else pct(gap_after_peak(m, mean[ref]))
        print(f"| {v} | {gap} | {sum(ratio) / len(ratio):.2f} | {wall_text} | {its[len(its) // 2]} | "
              f"{max(m):.2f} | {' / '.join(f'{m[i]:.2f}' for i in at)} | "
              f"{mean_se([o.get('band_angle') for o in ob])} | "
              f"{mean_se([o.get('band_width_cells') for o in ob])} | {through} of {len(ob)} | "
              f"{mean_se(overlap)} | {mean_se([o.get('strong_out_peak_pct') for o in ob])} / "
              f"{mean_se([o.get('strong_out_end_pct') for o in ob])} |")
    return 0


if __name__ == "__main__":
    args = sys.argv[1:]
    upto = "--upto-stop" in args
    args = [a for a in args if a != "--upto-stop"]
    if len(args) < 3:
        print(__doc__)
        sys.exit(2)
    sys.exit(main(args[0], args[1:], upto))
