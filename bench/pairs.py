#!/usr/bin/env python3
"""Two strategies (or a run and its perturbed twin) compared packing by
packing, and as mean curves over the packings (docs/solver.md).

    python3 bench/pairs.py OBSERVABLES.json [--a GROUP] [--b GROUP] [--subsets]

OBSERVABLES.json is what `femxdem report DIR...` writes over the runs of
both strategies; a run's strategy is its `group` (its label without the
`-sN` packing suffix: `a`, `b` in bench/solver-seeds.sh, or e.g.
`cgm2-standard` against `cgm2-standard-eps`), its packing its `seed`.
Defaults: the two groups found, in the order of the report.

Per packing, the same definitions as `femxdem bench solver`
(headless/cmd_bench_solver.cpp): B interpolated at A's strains after the
first step, the largest |qA - qB| / max(|qA|, |qB|) over the range both
reach; the band at the end (band_at_end.elements) in common as |A∩B| / |A∪B|
and the difference of the main segments' angles, for pairs that both reach
5.5 %. Then the mean curves every 0.2 % over the packings both reach there
(a run that stopped counts up to its last step). --subsets: how the largest
gap of the mean curves falls with the number of packings averaged (over the
subsets of each size of the packings whose runs both reach 6 %: all of them
up to --max-subsets, 5000, else that many drawn with a fixed seed). Nothing is
typed in: every number comes from the report.
"""
import argparse
import itertools
import json
import math
import random

from fidelity import interp, stats  # the fidelity table's curve interpolation and sample statistics

END = 0.055  # a run that reached 5.5 % of the 6 % test has a band at the end


def mean_sd(v):
    s = stats(v)
    return s["mean"], s["std"]


def largest_difference(ca, cb):
    """(largest relative difference, its eps11) of B against A at A's strains."""
    worst, at = 0.0, None
    for e, qa in list(zip(ca["eps11"], ca["q_over_sigma3"]))[1:]:
        qb = interp(cb["eps11"], cb["q_over_sigma3"], e)
        if qb is None:
            continue
        d = abs(qa - qb) / max(abs(qa), abs(qb))
        if d > worst:
            worst, at = d, e
    return worst, at


def pairs_by_strain(by, ga, gb, seeds):
    """(eps11, [(qA, qB) of each packing both runs reach]) every 0.2 % to 6 %."""
    out = []
    for k in range(1, 31):
        e = 0.002 * k
        pairs = []
        for s in seeds:
            if (ga, s) in by and (gb, s) in by:
                qa = interp(by[(ga, s)]["curve"]["eps11"], by[(ga, s)]["curve"]["q_over_sigma3"], e)
                qb = interp(by[(gb, s)]["curve"]["eps11"], by[(gb, s)]["curve"]["q_over_sigma3"], e)
                if qa is not None and qb is not None:
                    pairs.append((qa, qb))
        if pairs:
            out.append((e, pairs))
    return out


def subset_sizes(count):
    """The subset sizes tabulated: every one up to 12 packings, then a spread."""
    if count <= 12:
        return list(range(1, count + 1))
    return sorted({n for n in (1, 2, 3, 5, 8, 10, 15, 20, 25, 30, 35, 40, 50, 60, 80, 100) if n < count} | {count})


def subset_table(by, ga, gb, seeds, max_subsets):
    """How the mean-curve gap falls with the number of packings averaged:
    for each n, the largest gap of the mean curves over the n-subsets of the
    packings whose two runs both reach 6 %, as median and range: every subset
    where there are at most max_subsets of them (nothing depends on a draw),
    else max_subsets distinct ones drawn uniformly with a fixed seed (the same
    table on every call). A gap that is packing noise falls as 1/sqrt(n); the
    last column is that law from the single packings' median."""
    full = [s for s in seeds if all((g, s) in by and by[(g, s)]["curve"]["eps11"][-1] >= 0.0595 for g in (ga, gb))]
    if len(full) < 2:
        return
    # Every run here reaches 6 %: each packing's A and B at every strain of the grid, once.
    grid = [e for e, _ in pairs_by_strain(by, ga, gb, full)]
    q = {(g, s): [interp(by[(g, s)]["curve"]["eps11"], by[(g, s)]["curve"]["q_over_sigma3"], e) for e in grid]
         for g in (ga, gb) for s in full}

    def gap(subset):
        worst = 0.0
        for k in range(len(grid)):
            ma = sum(q[(ga, s)][k] for s in subset) / len(subset)
            mb = sum(q[(gb, s)][k] for s in subset) / len(subset)
            worst = max(worst, abs(ma - mb) / (0.5 * (ma + mb)))
        return worst

    print("\n| packings averaged (n) | subsets | largest mean-curve gap: median | min – max | "
          "median of n = 1 / √n |")
    print("|---|---|---|---|---|")
    first = None
    for n in subset_sizes(len(full)):
        total = math.comb(len(full), n)
        if total <= max_subsets:
            subsets, label = itertools.combinations(full, n), str(total)
        else:
            draw, picked = random.Random(1000 + n), set()
            while len(picked) < max_subsets:
                picked.add(tuple(sorted(draw.sample(full, n))))
            subsets, label = sorted(picked), f"{max_subsets} drawn of {total:.3g}"
        gaps = sorted(gap(c) for c in subsets)
        m = len(gaps)
        med = gaps[m // 2] if m % 2 else 0.5 * (gaps[m // 2 - 1] + gaps[m // 2])
        first = med if first is None else first
        print(f"| {n} | {label} | {100 * med:.1f} % | {100 * gaps[0]:.1f} – {100 * gaps[-1]:.1f} % | "
              f"{100 * first / math.sqrt(n):.1f} % |")
    print(f"over packings {', '.join(map(str, full))} (both runs to 6 %)")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("observables")
    ap.add_argument("--a", help="group of strategy A")
    ap.add_argument("--b", help="group of strategy B")
    ap.add_argument("--subsets", action="store_true",
                    help="also the mean-curve gap over the subsets of n packings, for each n")
    ap.add_argument("--max-subsets", type=int, default=5000,
                    help="subsets of one size beyond which that many are drawn (fixed seed) instead of all")
    args = ap.parse_args()
    runs = json.load(open(args.observables))["runs"]
    groups = []
    for r in runs:
        if r["group"] not in groups:
            groups.append(r["group"])
    ga = args.a or groups[0]
    gb = args.b or next((g for g in groups if g != ga), None)
    for name, g in (("--a", ga), ("--b", gb)):
        if g not in groups or ga == gb:
            raise SystemExit(f"pairs.py: {name} = {g}: need two different groups of {groups}")
    by = {}
    for r in runs:
        if r["group"] in (ga, gb):
            by[(r["group"], int(r["seed"]))] = r
    seeds = sorted({s for (_, s) in by})
    print(f"A = {ga}, B = {gb}\n")
    print("| packing | largest difference in q/σ3 (at ε11) | band elements in common | angle difference | "
          "peak q/σ3 A / B | end (ε11 %) A / B |")
    print("|---|---|---|---|---|---|")
    for s in seeds:
        a, b = by.get((ga, s)), by.get((gb, s))
        if not a or not b:
            continue
        dq, at = largest_difference(a["curve"], b["curve"])
        ea, eb = a["curve"]["eps11"][-1], b["curve"]["eps11"][-1]
        if ea >= END and eb >= END:
            sa, sb = set(a["band_at_end"]["elements"]), set(b["band_at_end"]["elements"])
            common = f"{100 * len(sa & sb) / len(sa | sb):.0f} %" if sa | sb else "—"
            angle = f"{abs(a['observables']['band_angle'] - b['observables']['band_angle']):.1f}°"
        else:
            common, angle = "— (a run stopped)", "—"
        where = f"{100 * at:.2f} %" if at is not None else "—"
        print(f"| {s} | {100 * dq:.1f} % ({where}) | {common} | {angle} | "
              f"{a['observables']['peak']:.3f} / {b['observables']['peak']:.3f} | "
              f"{100 * ea:.2f} / {100 * eb:.2f} |")
    stopped = [f"{'A' if g == ga else 'B'} packing {s} (to {100 * r['curve']['eps11'][-1]:.2f} %)"
               for (g, s), r in sorted(by.items()) if r["curve"]["eps11"][-1] < 0.0595]
    print("\n| ε11 [%] | mean q/σ3 A (std) | mean q/σ3 B (std) | packings | |A − B| / mean | "
          "largest single-packing |A − B| / max |")
    print("|---|---|---|---|---|---|")
    worst = 0
    for e, pairs in pairs_by_strain(by, ga, gb, seeds):
        (ma, sa), (mb, sb) = mean_sd([p[0] for p in pairs]), mean_sd([p[1] for p in pairs])
        gap = abs(ma - mb) / (0.5 * (ma + mb))
        single = max(abs(x - y) / max(abs(x), abs(y)) for x, y in pairs)
        worst = max(worst, gap)
        if round(e / 0.002) % 3 == 0:
            print(f"| {100 * e:.1f} | {ma:.3f} ({sa:.3f}) | {mb:.3f} ({sb:.3f}) | {len(pairs)} | "
                  f"{100 * gap:.1f} % | {100 * single:.1f} % |")
    print(f"\nlargest gap of the mean curves (every 0.2 %, packings that both reach): {100 * worst:.1f} %")
    if stopped:
        print("stopped before 6 % (a step that cannot converge): " + ", ".join(stopped))
    if args.subsets:
        if args.max_subsets < 1:
            raise SystemExit(f"pairs.py: --max-subsets = {args.max_subsets}: must be at least 1")
        subset_table(by, ga, gb, seeds, args.max_subsets)


if __name__ == "__main__":
    main()
