#!/usr/bin/env python3
"""What became of each CTO that refresh_on_stall computed, from Newton logs
(`femxdem run --newton-log`, docs/solver.md "A dropped CTO taken back whole").

    python3 bench/refresh_outcomes.py NEWTON.csv [...]

Per log, every attempt that computed a refreshed CTO (a `cto_refresh` row)
is one of:
  converged   the attempt converged with it in use (or after it);
  dropped     its corrections diverged and it was dropped for the frozen
              operator (an `aeo` row after `cto` rows, or a `taken_back` row),
              and the attempt was then cut; "dropped, converged" if it then
              converged: printed with FNORM/RNORM at the refresh, on the first
              row after the drop, and at the attempt's end;
  diverged    the attempt was cut or failed by the divergence test with the
              refreshed CTO still in use (its last FNORM/RNORM above
              max(1, 10 x the attempt's best));
  exhausted   anything else that was cut or failed (its iterations ran out);
  stopped     (logs with a `reason` column only) cut or failed for another
              reason: a singular tangent, an inverted element, non-finite
              norms, a VE that threw (the reason is printed).
Logs of femxdem since a14c741 (2026-12-17) name why each attempt ended (the `reason`
column: diverging, max_iterations, ...): that is used where present; older
logs are judged by the norms as above.
Then the totals over all logs.
"""
import collections
import csv
import sys


KINDS = ("converged", "dropped, converged", "dropped", "diverged", "exhausted", "stopped")


def attempts(path):
    """The log's attempts in order, {(step, attempt): rows}. A resumed run
    appends to its log, numbers its attempts from 1 again and redoes the
    steps after its checkpoint: where the attempt number goes back, the
    earlier rows of this step and the later ones are dropped."""
    groups = collections.OrderedDict()
    last_attempt = 0
    for r in csv.DictReader(open(path)):
        step, attempt = int(r["step"]), int(r["attempt"])
        if attempt < last_attempt:
            for key in [k for k in groups if int(k[0]) >= step]:
                del groups[key]
        last_attempt = attempt
        groups.setdefault((r["step"], r["attempt"]), []).append(r)
    return groups


def classify(rows):
    end = rows[-1]["outcome"]
    reason = rows[-1].get("reason") or ""
    # An attempt whose last iterate was taken back ends on a row of its own
    # (no norms, the outcome): the iterates are the rows with norms.
    rows = [r for r in rows if r["force_ratio"]]
    ops = [r["operator"] for r in rows]
    if "cto_refresh" not in ops:
        return None, ""
    first = ops.index("cto_refresh")
    before = float(rows[first - 1]["force_ratio"]) if first > 0 else float("nan")
    drop = next((i for i in range(first + 1, len(rows) + 1)
                 if rows[i - 1]["outcome"] == "taken_back" or
                 (i < len(rows) and ops[i] == "aeo" and ops[i - 1] in ("cto", "cto_refresh"))),
                None)
    if drop is not None:
        kind = "dropped, converged" if end == "converged" else "dropped"
    elif end == "converged":
        kind = "converged"
    elif reason:
        kind = {"diverging": "diverged", "max_iterations": "exhausted"}.get(reason, "stopped")
    else:
        # The divergence test (newton.divergence_factor, 10 shipped): the last
        # FNORM/RNORM above max(1, 10 x the attempt's best before it).
        ratios = [float(r["force_ratio"]) for r in rows]
        best = min(ratios[:-1]) if len(ratios) > 1 else ratios[-1]
        diverged = ratios[-1] > max(1.0, 10 * best)
        kind = "diverged" if diverged and ops[-1] in ("cto", "cto_refresh") else "exhausted"
    detail = f"FNORM/RNORM {before:.3g} at the refresh"
    if drop is not None:
        detail += (f", {float(rows[drop]['force_ratio']):.3g} after the drop" if drop < len(rows)
                   else ", taken back on its last iteration")
    # Taken back on its last iteration: the attempt ended at the iterate the CTO was computed at.
    last = before if drop == len(rows) else float(rows[-1]["force_ratio"])
    detail += f", {last:.3g} at the end ({end or 'unfinished'}{': ' + reason if reason else ''})"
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
        print(f"{path}: " + ", ".join(f"{k} {counts[k]}" for k in KINDS))
        for line in lines:
            print(line)
    print("all: " + ", ".join(f"{k} {totals[k]}" for k in KINDS))


if __name__ == "__main__":
    main()
