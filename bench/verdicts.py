"""The fidelity table's verdict rule (docs/fidelity.md "How a verdict is taken"),
one function for every kind of observation, so that bounds, targets and
orderings are judged alike.

An observation is judged on the ensemble mean and on each packing:

- reproduced      when the mean meets it AND at least 80 % of the packings do;
- not reproduced  when the mean misses it by more than twice its standard
                  error (sample std / sqrt(n), n = packings) OR more than half
                  of the packings miss it;
- within scatter  otherwise.

With one packing there is no standard error; the rule then reduces to the
packing itself: reproduced when it meets the observation (1 of 1 >= 80 %),
not reproduced when it misses (1 of 1 > 50 %). It never says "within
scatter" for one packing.
"""
import math

REPRODUCED, SCATTER, NOT, NA = "reproduced", "within scatter", "not reproduced", "n/a"
ORDER = [REPRODUCED, SCATTER, NOT, NA]
# Shares of packings, as integer ratios so that 4 of 5 is exactly 80 %.
REPRODUCED_SHARE = (4, 5)  # at least this share meets it
NOT_SHARE = (1, 2)  # more than this share misses it


def finite(values):
    return [x for x in values if x is not None and math.isfinite(x)]


def mean(values):
    return sum(values) / len(values)


def standard_error(values):
    """sample std / sqrt(n); nan for fewer than 2 values (no scatter to weigh by)."""
    n = len(values)
    if n < 2:
        return float("nan")
    m = mean(values)
    return math.sqrt(sum((x - m) ** 2 for x in values) / (n - 1)) / math.sqrt(n)


class Verdict:
    """A verdict and what it rests on: met in `met` of `n` packings (shown in
    the table's note)."""

    def __init__(self, verdict, met=0, n=0, what="packings", detail=None):
        self.verdict, self.met, self.n, self.what = verdict, met, n, what
        self._detail = detail

    def detail(self):
        if self._detail is not None:
            return self._detail
        return f"met in {self.met} of {self.n} {self.what}" if self.n else ""

    def text(self):
        """the verdict as the table prints it; one packing is said so."""
        return ("one packing: " + self.verdict) if self.n == 1 else self.verdict


def judge(mean_meets, mean_miss, meets, se, what="packings"):
    """mean_meets: the ensemble mean meets the observation; mean_miss: by how
    much it misses (> 0 when it does, in the observable's unit); meets: one bool
    per packing; se: the standard error of the mean (nan: none)."""
    n = len(meets)
    if n == 0:
        return Verdict(NA)
    met = sum(1 for m in meets if m)
    missed = n - met
    if mean_meets and met * REPRODUCED_SHARE[1] >= REPRODUCED_SHARE[0] * n:
        v = REPRODUCED
    elif (math.isfinite(se) and mean_miss > 2 * se) or missed * NOT_SHARE[1] > NOT_SHARE[0] * n:
        v = NOT
    else:
        v = SCATTER
    return Verdict(v, met, n, what)


def bound(values, lo=None, hi=None, strict_lo=False, strict_hi=False, what="packings"):
    """x in [lo, hi] (open at an end when strict); a missing end is no bound.
    values: one per packing; the mean is theirs."""
    v = finite(values)
    if not v:
        return Verdict(NA)

    def meets(x):
        ok_lo = lo is None or (x > lo if strict_lo else x >= lo)
        ok_hi = hi is None or (x < hi if strict_hi else x <= hi)
        return ok_lo and ok_hi

    def miss(x):
        return max(0.0, (lo - x) if lo is not None else 0.0, (x - hi) if hi is not None else 0.0)

    m = mean(v)
    return judge(meets(m), miss(m), [meets(x) for x in v], standard_error(v), what)


def at_most(mean_value, values, limit, what="packings"):
    """a statistic of the ensemble means (mean_value) and the same statistic of
    each packing (values) at most limit: the standard error is that of the
    per-packing statistic."""
    v = finite(values)
    if not v or mean_value is None or not math.isfinite(mean_value):
        return Verdict(NA)
    return judge(mean_value <= limit, mean_value - limit, [x <= limit for x in v],
                 standard_error(v), what)


def worst(parts):
    """A claim of several parts (cases, or pairs of cases), [(label, Verdict)]:
    it holds only as well as its worst part."""
    if len(parts) == 1:
        return parts[0][1]
    w = max((v for _, v in parts), key=lambda x: ORDER.index(x.verdict))
    detail = "; ".join(f"{label}: {v.met} of {v.n}" if v.n else f"{label}: n/a" for label, v in parts)
    n = min(v.n for _, v in parts)
    return Verdict(w.verdict, w.met, n, w.what, detail=f"met in {detail} {w.what}")
