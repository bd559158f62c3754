#!/usr/bin/env python3
"""Parameter sets side by side on the fidelity table (docs/fidelity.md
"Parameters: source or calibration").

    python3 bench/fidelity_compare.py OBSERVABLES.json [...] [--sets S1,S2,...]

The inputs are what `femxdem report` writes over ensembles; a run's set is
its fidelity as bench/fidelity.py reads it (its preset and the tag
bench/seed-runs.sh --tag gave its folder: "standard", "standard-cal", ...).
Every set with runs of all three cases is judged on its own, with
bench/fidelity.py's claims and verdict rule (bench/verdicts.py), and the table shows each
claim's measured value and verdict per set, then the verdict counts and the
claims whose verdict differs between the sets. Nothing is typed in: rerun
it on new outputs.
"""
import argparse
import sys

import fidelity as fid


def short(verdict):
    return {fid.REPRODUCED: "yes", fid.SCATTER: "scatter", fid.NOT: "**no**", fid.NA: "n/a"}.get(
        verdict.replace("one packing: ", ""), verdict)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("inputs", nargs="+", help="observables.json files of femxdem report")
    ap.add_argument("--sets", help="comma-separated sets to show, in this order (default: all complete ones)")
    a = ap.parse_args()
    runs = fid.load(a.inputs)
    have = sorted({r["fidelity"] for r in runs})
    complete = [f for f in have if all(any(r["fidelity"] == f and r["case"] == c for r in runs)
                                       for c in fid.CASES.values())]
    sets = a.sets.split(",") if a.sets else complete
    for f in sets:
        if f not in complete:
            sys.exit(f"fidelity_compare: set {f}: no runs of every case (complete sets: {', '.join(complete)})")
    if not sets:
        sys.exit("fidelity_compare: no set with runs of all three cases in " + ", ".join(a.inputs))
    rows = {f: fid.claims(fid.Table(runs, f)) for f in sets}
    n = len(rows[sets[0]])
    print("| # | the paper says (fig.) | " + " | ".join(f"{f}: measured | verdict" for f in sets) + " |")
    print("|---|---|" + "---|---|" * len(sets))
    for k in range(n):
        fig, quote = rows[sets[0]][k].fig, rows[sets[0]][k].quote
        words = quote.split()
        claim = " ".join(words[:12]) + (" …" if len(words) > 12 else "")
        cells = []
        for f in sets:
            measured, verdict = rows[f][k].measured, rows[f][k].verdict
            cells += [measured, short(verdict)]
        print(f"| {k + 1} | “{claim}” ({fig}) | " + " | ".join(cells) + " |")
    print()
    for f in sets:
        packings = sorted({int(r["seed"]) for r in runs if r["fidelity"] == f})
        held = [r for r in rows[f] if r.used_for == fid.HELD_OUT]
        print(f"{f} (packings {', '.join(map(str, packings))}): {fid.summary(rows[f])}; "
              f"held out: {len(held)} observations: {fid.summary(held)}")
    if len(sets) > 1:
        diff = [str(k + 1) for k in range(n) if len({rows[f][k].verdict for f in sets}) > 1]
        print("claims whose verdict differs: " + (", ".join(diff) if diff else "none"))


if __name__ == "__main__":
    main()
