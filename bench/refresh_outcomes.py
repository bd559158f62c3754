#!/usr/bin/env python3
"""What became of each CTO that refresh_on_stall computed, from Newton logs
(`femxdem run --newton-log`, docs/solver.md "A dropped CTO taken back whole").

    python3 bench/refresh_outcomes.py NEWTON.csv [...]

Per log, every attempt that computed a refreshed CTO (a `cto_refresh` row)
is one of:
  converged   the attempt converged with it in use (or after it);
  dropped     its corrections raised FNORM/RNORM fifty-fold and it was
              dropped for the frozen operator (an `aeo` row after `cto` rows,
              or a `taken_back` row): printed with FNORM/RNORM at the refresh,
              on the first row after the drop, and at the attempt's end;
  diverged    the attempt was cut or failed with the refreshed CTO still in
              use (the divergence test came first);
  exhausted   anything else that was cut or failed.
Then the totals over all logs.
"""
import collections
import csv
import sys


def attempts(path):
    groups = collections.OrderedDict()
    for r in csv.DictReader(open(path)):
        groups.setdefault((r["step"], r["attempt"]), []).append(r)
    return groups


def classify(rows):
    ops = [r["operator"] for r in rows]
    if "cto_refresh" not in ops:
        return None, ""
    first = ops.index("cto_refresh")
    before = float(rows[first - 1]["force_ratio"]) if first > 0 else float("nan")
    end = rows[-1]["outcome"]
    drop = next((i for i in range(first + 1, len(rows))
                 if rows[i - 1]["outcome"] == "taken_back" or (ops[i] == "aeo" and ops[i - 1] in ("cto", "cto_refresh"))),
                None)
    if end == "converged":
        kind = "converged"
    elif drop is not None:
        kind = "dropped"
    elif ops[-1] in ("cto", "cto_refresh"):
        kind = "diverged"
    else:
        kind = "exhausted"
    detail = f"FNORM/RNORM {before:.3g} at the refresh"
    if drop is not None:
        detail += f", {float(rows[drop]['force_ratio']):.3g} after the drop"
    detail += f", {float(rows[-1]['force_ratio']):.3g} at the end ({end or 'unfinished'})"
    return kind, detail


def main():
    if len(sys.argv) < 2:
        raise SystemExit(__doc__)
    totals = collections.Counter()
    for path in sys.argv[1:]:
        counts = collections.Counter()
        lines = []
        for (step, attempt), rows in attempts(path).items():
            kind, detail = classify(rows)
            if kind is None:
                continue
            counts[kind] += 1
            if kind != "converged":
                lines.append(f"    step {step} (fraction {rows[0]['fraction']}): {kind}: {detail}")
        totals.update(counts)
        print(f"{path}: " + ", ".join(f"{k} {counts[k]}" for k in ("converged", "dropped", "diverged", "exhausted")))
        for line in lines:
            print(line)
    print("all: " + ", ".join(f"{k} {totals[k]}" for k in ("converged", "dropped", "diverged", "exhausted")))


if __name__ == "__main__":
    main()
