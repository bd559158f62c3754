#!/usr/bin/env python3
"""The fidelity table: every observation of the paper's §3-4, measured over
packings, with a verdict (docs/fidelity.md).

    python3 bench/fidelity.py OBSERVABLES.json [...] [--out docs/fidelity.md]

Each OBSERVABLES.json is what `femxdem report DIR...` writes (one entry per
run: its bonds layout, preset, seed, the observables of
engine/include/femxdem/analysis/observables.hpp and its response curve). A
run's case is its bonds layout (uniform-weak: CGM1, meso-grains: CGM2,
uniform-strong: CGM3); its fidelity is its preset ("" is the paper-fidelity
scene itself). Verdicts are taken on the ensemble preset (the one with the
most packings per case; --preset to choose); the paper-fidelity runs are
shown beside it.

Verdicts (bench/verdicts.py; defined in docs/fidelity.md "How a verdict is
taken"): an observation is reproduced when the ensemble mean meets it and at
least 80 % of the packings do; not reproduced when the mean misses it by more
than twice its standard error (sample std / sqrt(n)) or more than half of the
packings miss it; within scatter otherwise. An ordering "A > B" pairs the
packings of the same seed (the cases of one seed share their discs) and
judges the differences A_k - B_k > 0; a claim on several cases is its worst
case. One packing: reproduced when it meets the observation, not reproduced
when it misses ("one packing: " in front). Each row is used for the
identification of the parameters or held out (docs/calibration.md).
End-of-test observables (plateau, band, bonds left, ...) are taken only from
runs that reached 5.5 % of the 6 % test: a run that stopped after the peak
(a step that cannot converge) has none.
Nothing here is typed from a run: rerun the script on new outputs.
"""
import argparse
import collections
import datetime
import json
import math
import re
import sys

import verdicts as vd
from docs_section import write_section

CASES = {"uniform-weak": "CGM1", "meso-grains": "CGM2", "uniform-strong": "CGM3"}
REPRODUCED, SCATTER, NOT, NA = vd.REPRODUCED, vd.SCATTER, vd.NOT, vd.NA
# What a row is for: fitting the parameters the paper does not give
# (docs/calibration.md "Identification and validation"), or judging them.
IDENTIFICATION, HELD_OUT = "identification", "held out"
Row = collections.namedtuple("Row", "sec fig quote what measured paper verdict note used_for")
BEGIN, END = "<!-- fidelity table: begin (bench/fidelity.py) -->", "<!-- fidelity table: end -->"


def load(paths):
    runs = []
    for p in paths:
        with open(p) as f:
            doc = json.load(f)
        for r in doc["runs"]:
            case = CASES.get(r.get("layout", ""))
            if case is None:
                continue
            r["case"] = case
            r["fidelity"] = fidelity_of(r)
            r["source"] = p
            runs.append(r)
    return runs


def fidelity_of(run):
    """The run's preset, and the tag bench/seed-runs.sh --tag put in its folder names
    (an ensemble `cgm2-standard-cal` of runs with changed parameters is "standard-cal");
    a scene run without a preset is the paper-fidelity scene itself."""
    preset = run.get("preset") or "paper"
    g = re.sub(r"^cgm[123]-?", "", run.get("group", ""))
    g = re.sub(r"-?s\d+( \(failed\))?$", "", g)
    tag = g[len(preset):].strip("-") if g.startswith(preset) else ""
    return preset + ("-" + tag if tag else "")


# What a run measures at its end (the plateau, the band, the bonds left): taken
# only from runs that reached the end of the test (a run that stopped after
# the peak, unable to converge, has no plateau).
END_KEYS = {"plateau", "softening", "eps_v_end", "band_angle", "band_width_cells", "band_elements",
            "band_segments", "band_centre_x", "band_centre_y", "band_through_weak",
            "band_contrast_end", "localisation_6", "void_band_end", "void_out_end",
            "void_band_rise_by_4", "contacts_band_end_pct", "contacts_out_end_pct",
            "bonds_band_end_pct", "strong_out_end_pct", "released_band_end", "released_out_end",
            "fabric_band_end", "fabric_out_end", "beta_band_post_min", "beta_band_post_max",
            "beta_bandmean_post_absmax", "beta_out_post_absmedian", "beta_axes_out_post_absmedian"}
END_REACHED = 5.5  # [%] of the 6 % test


def value(run, key):
    """run's observable, None when it is an end-of-test one and the run stopped early."""
    o = run["observables"]
    if key in END_KEYS and not ((o.get("eps11_end") or 0) >= END_REACHED):
        return None
    return o.get(key)


def stats(values):
    v = [x for x in values if x is not None and math.isfinite(x)]
    n = len(v)
    if n == 0:
        return {"n": 0, "mean": float("nan"), "std": float("nan"), "values": []}
    m = sum(v) / n
    s = math.sqrt(sum((x - m) ** 2 for x in v) / (n - 1)) if n > 1 else float("nan")
    return {"n": n, "mean": m, "std": s, "values": v}


def fmt(x, digits=3):
    if x is None or not math.isfinite(x):
        return "n/a"
    return f"{x:.{digits}g}"


def fmt_stat(s, unit=""):
    if s["n"] == 0:
        return "n/a"
    u = f" {unit}" if unit and unit not in ("", "elements") else ""
    if s["n"] == 1:
        return f"{fmt(s['mean'])}{u} (1)"
    return f"{fmt(s['mean'])} ± {fmt(s['std'], 2)}{u} ({s['n']})"


def interp(xs, ys, x0):
    for k in range(len(xs) - 1):
        if xs[k] is None or xs[k + 1] is None:
            continue
        if xs[k] <= x0 <= xs[k + 1] and ys[k] is not None and ys[k + 1] is not None:
            d = xs[k + 1] - xs[k]
            t = (x0 - xs[k]) / d if d > 0 else 0
            return ys[k] + t * (ys[k + 1] - ys[k])
    return None


class Table:
    def __init__(self, runs, preset):
        self.runs = runs
        self.preset = preset

    def group(self, case, fidelity=None):
        f = fidelity or self.preset
        return [r for r in self.runs if r["case"] == case and r["fidelity"] == f]

    def stat(self, case, key, fidelity=None):
        return stats([value(r, key) for r in self.group(case, fidelity)])

    def cell(self, cases, key, unit="", fidelity=None):
        return "; ".join(f"{c} {fmt_stat(self.stat(c, key, fidelity), unit)}" for c in cases)

    def paper_cell(self, cases, key, unit=""):
        if self.preset == "paper":
            return "(the ensemble is the paper preset)"
        return "; ".join(
            f"{c} {fmt(self.stat(c, key, 'paper')['mean'])}" for c in cases if self.group(c, "paper")
        ) or "not run"

    # Verdict helpers (the rule: bench/verdicts.py) ---------------------
    def by_seed(self, case, get):
        """{packing seed: get(run)} over the case's runs. The three cases of one
        seed share their packing (same seed, same discs), so packing k of
        one case is paired with packing k of another."""
        out = {}
        for r in self.group(case):
            if r["seed"] in out:
                sys.exit(f"fidelity: {case} at {self.preset} has two runs of seed {fmt(r['seed'])} "
                         f"({r['label']}): packings cannot be paired")
            out[r["seed"]] = get(r)
        return out

    def paired(self, key, a, b):
        """a - b, packing by packing, over the seeds both have a value for."""
        va = self.by_seed(a, lambda r: value(r, key))
        vb = self.by_seed(b, lambda r: value(r, key))
        return [va[s] - vb[s] for s in sorted(set(va) & set(vb))
                if va[s] is not None and vb[s] is not None]

    def greater(self, key, a, bs):
        """a > every b, paired by packing: each packing's a - b > 0."""
        if self.stat(a, key)["n"] == 0 or any(self.stat(b, key)["n"] == 0 for b in bs):
            return vd.Verdict(NA)
        return vd.worst([(f"{a} > {b}", vd.bound(self.paired(key, a, b), lo=0, strict_lo=True))
                         for b in bs])

    def less(self, key, a, bs):
        """a < every b, paired by packing."""
        if self.stat(a, key)["n"] == 0 or any(self.stat(b, key)["n"] == 0 for b in bs):
            return vd.Verdict(NA)
        return vd.worst([(f"{a} < {b}", vd.bound(self.paired(key, b, a), lo=0, strict_lo=True))
                         for b in bs])

    def within(self, key, cases, lo, hi):
        """every case in [lo, hi]: each case judged on its own packings."""
        parts = [(c, vd.bound(self.stat(c, key)["values"], lo, hi)) for c in cases]
        if any(v.verdict == NA for _, v in parts):
            return vd.Verdict(NA)
        return vd.worst(parts)

    def similar(self, key, cases, rel):
        """the cases within rel of each other: the spread (max - min) / mean of the
        case means, and the same spread packing by packing."""
        ss = [self.stat(c, key) for c in cases]
        if any(s["n"] == 0 for s in ss):
            return vd.Verdict(NA), float("nan")
        spread_of_means = _spread([s["mean"] for s in ss])
        per = [self.by_seed(c, lambda r: value(r, key)) for c in cases]
        seeds = sorted(set.intersection(*(set(p) for p in per)))
        spreads = [_spread([p[s] for p in per]) for s in seeds
                   if all(p[s] is not None for p in per)]
        return vd.at_most(spread_of_means, spreads, rel), spread_of_means

    def curve_gap(self, a, b, from_eps, key="q_over_sigma3"):
        """largest relative gap of the mean curves of a and b for eps11 >= from_eps
        (fraction), the same gap packing by packing (a's and b's runs of one seed),
        and the largest std of either mean curve there."""
        grid = [from_eps + 0.0005 * k for k in range(200)]

        def on_grid(run):
            return [interp(run["curve"]["eps11"], run["curve"][key], g) for g in grid]

        def mean_curve(case):
            curves = [on_grid(r) for r in self.group(case)]
            return [stats([c[k] for c in curves]) if any(c[k] is not None for c in curves) else None
                    for k in range(len(grid))]

        def largest_gap(ca, cb):
            gap = None
            for ya, yb in zip(ca, cb):
                if ya is None or yb is None:
                    continue
                g = abs(ya - yb) / abs(0.5 * (ya + yb))
                gap = g if gap is None else max(gap, g)
            return gap

        ma, mb = mean_curve(a), mean_curve(b)
        gap = largest_gap([s["mean"] if s else None for s in ma], [s["mean"] if s else None for s in mb])
        scatter = 0.0
        for sa, sb in zip(ma, mb):
            if sa is None or sb is None:
                continue
            mid = 0.5 * (sa["mean"] + sb["mean"])
            for s in (sa, sb):
                if s["n"] > 1:
                    scatter = max(scatter, s["std"] / abs(mid))
        ra, rb = self.by_seed(a, on_grid), self.by_seed(b, on_grid)
        per = [largest_gap(ra[s], rb[s]) for s in sorted(set(ra) & set(rb))]
        return gap, [g for g in per if g is not None], scatter


def _spread(means):
    """(max - min) / mean of the values: how far apart the cases are."""
    mid = sum(means) / len(means)
    return (max(means) - min(means)) / abs(mid) if mid else float("inf")


def _note(verdict, note=""):
    return "; ".join(x for x in (verdict.detail(), note) if x)


def claims(t):
    """The table's rows (Row: section, figure, quote, what is measured, measured,
    paper-fidelity value, verdict, note, used_for)."""
    all3 = ["CGM1", "CGM2", "CGM3"]
    rows = []

    def row(sec, fig, quote, what, key, cases, verdict, note="", unit="", used_for=HELD_OUT):
        rows.append(Row(sec, fig, quote, what, t.cell(cases, key, unit), t.paper_cell(cases, key, unit),
                        verdict.text(), _note(verdict, note), used_for))

    def other(sec, fig, quote, what, measured, verdict, used_for=HELD_OUT):
        rows.append(Row(sec, fig, quote, what, measured, "", verdict.text(), _note(verdict), used_for))

    v, spread = t.similar("q_0.3", all3, 0.10)
    row("3.2.1 (i)", "Fig. 5", "up to 0.3% of axial strain ... all curves are similar to each other",
        "q/σ3 at ε11 = 0.3 %; verdict: the three means within 10 % of each other",
        "q_0.3", all3, v, f"spread of the means {fmt(100 * spread)} %", used_for=IDENTIFICATION)
    row("3.2.1 (i)", "Fig. 5", "quasi-linear phase: at the early loading stage up to 0.3%",
        "q(0.3 %) / (2 q(0.15 %)): 1 for a straight line; verdict: 0.9-1.1",
        "linearity_0.3", all3, t.within("linearity_0.3", all3, 0.9, 1.1))
    row("3.2.1", "Fig. 5", "the peak stress of CGM2 is not only higher, but also much \"sharper\"",
        "smoothed peak q/σ3 (mean over ε11 ± 0.1 %); verdict: CGM2 > CGM1 and CGM2 > CGM3",
        "peak", all3, t.greater("peak", "CGM2", ["CGM1", "CGM3"]))
    row("3.2.1", "Fig. 5", "much \"sharper\" [peak] ... more \"fragile\" behaviour with meso-grains",
        "strain interval where the smoothed q/σ3 stays ≥ 95 % of its peak; verdict: CGM2 the "
        "narrowest", "peak_width", all3,
        t.less("peak_width", "CGM2", ["CGM1", "CGM3"]), unit="%")
    row("3.2.1", "Fig. 5", "The peak stress of the CGM2 and CGM3 tests are obtained at almost the "
        "same axial strain ε11 = 1.15%", "ε11 at the smoothed peak; verdict: 0.95-1.35 %",
        "eps_peak", ["CGM2", "CGM3"], t.within("eps_peak", ["CGM2", "CGM3"], 0.95, 1.35), unit="%",
        used_for=IDENTIFICATION)
    gap, gaps, scatter = t.curve_gap("CGM2", "CGM3", 0.035)
    vv = vd.Verdict(NA) if not t.group("CGM2") or not t.group("CGM3") else vd.at_most(gap, gaps, 0.10)
    other("3.2.1", "Fig. 5", "from ε11 > 3.5%, their behaviours [CGM2, CGM3] are very similar",
          "largest gap of the mean q/σ3 curves of CGM2 and CGM3 for ε11 ≥ 3.5 %, relative (per "
          "packing: the gap of its two curves); verdict: ≤ 10 %",
          f"gap {fmt(100 * gap if gap is not None else None)} % (per packing "
          f"{', '.join(fmt(100 * g) for g in gaps) or 'n/a'} %; largest std of a mean curve there "
          f"{fmt(100 * scatter)} %)", vv)
    v, spread = t.similar("plateau", all3, 0.10)
    row("3.2.1 (iii)", "Fig. 5", "the stress-strain curve reaches the same plateau",
        "mean q/σ3 over the last 20 % of the loading; verdict: the three within 10 %",
        "plateau", all3, v, f"spread of the means {fmt(100 * spread)} %")
    row("3.2.1", "Fig. 5", "the softening is most pronounced in the case of CGM2 (with meso-grains) "
        "and less significant in the case of strong cohesion CGM3",
        "1 - plateau/peak; verdict: CGM2 > CGM3 and CGM2 > CGM1", "softening", all3,
        t.greater("softening", "CGM2", ["CGM3", "CGM1"]))
    row("3.2.1", "Fig. 5", "a typical dilatant behaviour is obtained",
        "εv at the end (contraction > 0); verdict: < 0 in every case", "eps_v_end", all3,
        t.within("eps_v_end", all3, -100, 0), unit="%")
    row("3.2.1", "Fig. 5", "the maximum value of dilatancy angle is found in the case of CGM2 VE",
        "largest ψ (sin ψ = -dεv/dγ); verdict: CGM2 > CGM1 and CGM2 > CGM3", "psi_max", all3,
        t.greater("psi_max", "CGM2", ["CGM1", "CGM3"]), unit="deg")
    row("3.2.2", "Fig. 6", "strain localisation is present in the whole three simulations",
        "largest element strain invariant over the median at 6 %; verdict: ≥ 2 in every case",
        "localisation_6", all3, t.within("localisation_6", all3, 2, 1e9))
    row("3.2.2", "Fig. 6", "shear bands orientations approximately equal to 45°-46°",
        "main band segment's angle from the horizontal (folded to 0-90°); verdict: 40-51°",
        "band_angle", all3, t.within("band_angle", all3, 40, 51), unit="deg")
    row("3.2.2", "Fig. 6", "At ε11 = 3.0%, sample CGM1 is slightly localised, while in samples CGM2 "
        "and CGM3 shear band formation is already very visible",
        "localisation (max / median strain invariant) at 3 %; verdict: CGM2 and CGM3 > CGM1",
        "localisation_3", all3,
        vd.worst([("CGM2 > CGM1", t.greater("localisation_3", "CGM2", ["CGM1"])),
                  ("CGM3 > CGM1", t.greater("localisation_3", "CGM3", ["CGM1"]))]))
    row("3.2.2", "Fig. 6", "at ε11 = 6.0%, a larger localised zone is found for the case of weak "
        "cohesion (CGM1)", "band width in element sizes at the end; verdict: CGM1 > CGM2, CGM3",
        "band_width_cells", all3, t.greater("band_width_cells", "CGM1", ["CGM2", "CGM3"]))
    row("3.2.2", "Fig. 6", "the intensity of the deformation concentrated in the band is lower than "
        "two other cases", "mean strain invariant in the band / outside at the end; verdict: "
        "CGM1 < CGM2, CGM3", "band_contrast_end", all3,
        t.less("band_contrast_end", "CGM1", ["CGM2", "CGM3"]))
    row("3.2.3", "Fig. 7", "[at 0.3 %] the VE of the CGM1 test (with p* = 0.5) has more broken-bond "
        "links than in the other cases", "bonds broken over the specimen at 0.3 %, % of the "
        "initial; verdict: CGM1 > CGM2, CGM3", "broken_0.3_pct", all3,
        t.greater("broken_0.3_pct", "CGM1", ["CGM2", "CGM3"]), unit="%")
    row("3.2.3", "Fig. 7", "cohesion links are completely destroyed in VEs located inside shear "
        "bands in CGM1 and CGM3 cases; only two remain for the VE located in the shear band of CGM2",
        "intact bonds in the band at the end, % of its initial; verdict: < 1 %",
        "bonds_band_end_pct", all3, t.within("bonds_band_end_pct", all3, 0, 1), unit="%")
    row("4.1", "Fig. 10", "[outside the band] β is close 0 degrees at the Gauss points",
        "median |β| of the points outside the band after the peak, β between major directions "
        "(gauss.csv); verdict: < 3°", "beta_out_post_absmedian", ["CGM2"],
        t.within("beta_out_post_absmedian", ["CGM2"], 0, 3), unit="deg")
    row("4.1", "Fig. 10", "(the same, β read as the angle between principal axes, eqs. 17-18 with "
        "tan 2θ)", "median |β| outside after the peak, folded to ±45°; verdict: < 3°",
        "beta_axes_out_post_absmedian", ["CGM2"],
        t.within("beta_axes_out_post_absmedian", ["CGM2"], 0, 3), unit="deg")
    row("4.1", "Fig. 11", "β remains smaller than 2 degrees (in absolute value) for ε11 smaller than "
        "1.15%", "largest |element β| in the band before the peak; verdict: < 2°",
        "beta_band_pre_absmax", ["CGM2"], t.within("beta_band_pre_absmax", ["CGM2"], 0, 2),
        unit="deg")
    row("4.1", "Fig. 11F", "Considering the maximum value of the average non-coaxiality angle over "
        "the shear band, the range of variation is reduced to ±5°",
        "largest |band-mean β| after the peak; verdict: ≤ 5°", "beta_bandmean_post_absmax",
        ["CGM2"], t.within("beta_bandmean_post_absmax", ["CGM2"], 0, 5), unit="deg")
    pre = [(r["observables"].get("void_band_peak"), r["observables"].get("void_band_0"))
           for r in t.group("CGM2")]
    rel = stats([abs(a - b) / b for a, b in pre if a is not None and b])
    other("4.2", "Fig. 12", "the void ratio does not change significantly before ε11 = 1.15%",
          "relative change of the band's void ratio from the start to the peak (CGM2); "
          "verdict: < 2 %", f"CGM2 {fmt_stat({**rel, 'mean': 100 * rel['mean'], 'std': 100 * rel['std']}, '%')}",
          vd.bound(rel["values"], hi=0.02, strict_hi=True))
    ratio = stats([
        (value(r, "void_band_end") - value(r, "void_band_peak")) /
        max(1e-12, value(r, "void_out_end") - value(r, "void_out_peak"))
        for r in t.group("CGM2")
        if all(value(r, k) is not None for k in
               ("void_band_end", "void_band_peak", "void_out_end", "void_out_peak"))])
    other("4.2", "Fig. 12", "the curve corresponding to the element outside the shear band "
          "remaining essentially flat while the one inside the shear band shows a fast increase",
          "void-ratio rise after the peak, band over outside (CGM2); verdict: ≥ 3",
          f"CGM2 {fmt_stat(ratio)}", vd.bound(ratio["values"], lo=3))
    row("4.2", "Fig. 12", "[inside the band a fast increase] shortly stopping to reach a plateau "
        "around ε11 = 4.0%", "share of the band's void-ratio rise after the peak done by 4 %; "
        "verdict: ≥ 0.7", "void_band_rise_by_4", ["CGM2"],
        t.within("void_band_rise_by_4", ["CGM2"], 0.7, 1.5))
    row("4.2", "Fig. 13", "the anisotropy in normal contact direction is much more significant in "
        "EL 24, that is, within the shear zone", "contact-normal anisotropy a = 2(λ1 - λ2) in the "
        "band minus outside at the end (CGM2); verdict: band > outside", "fabric_band_end",
        ["CGM2"], _pair(t, "CGM2", "fabric_band_end", "fabric_out_end"),
        f"outside: {t.cell(['CGM2'], 'fabric_out_end')}")
    row("4.3", "Fig. 14", "in EL24, passing ε11 = 3.0%, the number of unbounded and total contacts "
        "shows up to be equal: in other words, all the contacts are broken",
        "intact bonds in the band at 3 %, % of its initial (CGM2); verdict: < 2 %",
        "bonds_band_3_pct", ["CGM2"], t.within("bonds_band_3_pct", ["CGM2"], 0, 2), unit="%")
    row("4.3", "Fig. 14", "in both elements but significantly more in EL24, the contact "
        "coordination number has decreased", "contacts at the end, % of initial, band (this "
        "column) against outside (note); verdict: band < outside", "contacts_band_end_pct",
        ["CGM2"], _pair(t, "CGM2", "contacts_out_end_pct", "contacts_band_end_pct"),
        f"outside: {t.cell(['CGM2'], 'contacts_out_end_pct', '%')}", unit="%")
    row("4.3", "Fig. 14", "bonded contacts with p* = 2.0 (strong bond) rapidly decreases from the "
        "beginning of the simulation till ε11 = 1.15%, then stop evolving [outside the band]",
        "intact strong bonds outside the band at the end, % of initial (peak value in the note); "
        "verdict: end ≥ 90 % of the peak value", "strong_out_end_pct", ["CGM2"],
        _ratio(t, "CGM2", "strong_out_end_pct", "strong_out_peak_pct", 0.9),
        f"at the peak: {t.cell(['CGM2'], 'strong_out_peak_pct', '%')}", unit="%")
    row("4.3", "Fig. 14", "most of the contacts with low cohesion (p* = 0.5) in EL12 are broken as "
        "soon as ε11 = 1.15%", "intact weak bonds outside the band at the peak, % of initial; "
        "verdict: < 50 %", "weak_out_peak_pct", ["CGM2"],
        t.within("weak_out_peak_pct", ["CGM2"], 0, 50), unit="%", used_for=IDENTIFICATION)
    row("4.3", "Fig. 16-17", "Micro-damage process consists of the development inter-granular "
        "cracking first, followed by intra-granular cracking",
        "ε11 when 10 % of the weak bonds are broken (this column) against 10 % of the strong ones "
        "(note); verdict: weak first", "eps_inter_10", ["CGM2"],
        _pair(t, "CGM2", "eps_intra_10", "eps_inter_10"),
        f"strong: {t.cell(['CGM2'], 'eps_intra_10', '%')}", unit="%", used_for=IDENTIFICATION)
    row("4.3", "Fig. 17", "far from the band, the meso-grains (particle clusters) remain essentially "
        "intact or little damaged throughout the test", "intact strong bonds outside the band at "
        "the end, % of initial (CGM2); verdict: ≥ 50 %", "strong_out_end_pct", ["CGM2"],
        t.within("strong_out_end_pct", ["CGM2"], 50, 100), unit="%")
    row("4.3", "Fig. 17", "the fragmentation is more intense inside the shear band",
        "released grains per VE, band (this column) against outside (note), at the end (CGM2); "
        "verdict: band > outside", "released_band_end", ["CGM2"],
        _pair(t, "CGM2", "released_band_end", "released_out_end"),
        f"outside: {t.cell(['CGM2'], 'released_out_end')}")
    return rows


def _pair(t, case, big, small):
    """per run big - small > 0, over the runs of one case (both measured in the
    same run, so each packing is its own pair)."""
    d = [value(r, big) - value(r, small) for r in t.group(case)
         if value(r, big) is not None and value(r, small) is not None]
    return vd.bound(d, lo=0, strict_lo=True)


def _ratio(t, case, num, den, at_least):
    d = [value(r, num) / value(r, den) for r in t.group(case)
         if value(r, num) is not None and value(r, den)]
    return vd.bound(d, lo=at_least)


def counts(rows):
    """{verdict: rows with it}, one packing or not."""
    return {v: sum(1 for r in rows if r.verdict.replace("one packing: ", "") == v)
            for v in (REPRODUCED, SCATTER, NOT)}


def summary(rows):
    c = counts(rows)
    return f"{c[REPRODUCED]} reproduced, {c[SCATTER]} within scatter, {c[NOT]} not reproduced"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("inputs", nargs="+", help="observables.json files of femxdem report")
    ap.add_argument("--preset", help="the ensemble's preset (default: most runs per case)")
    ap.add_argument("--out", help="write here (default stdout)")
    ap.add_argument("--command", default="", help="the command line to print in the header")
    a = ap.parse_args()
    runs = load(a.inputs)
    if not runs:
        sys.exit("fidelity: no CGM runs (bonds layout uniform-weak, meso-grains or uniform-strong) "
                 "in " + ", ".join(a.inputs))
    presets = sorted({r["fidelity"] for r in runs})
    preset = a.preset or max(presets, key=lambda p: (min(
        sum(1 for r in runs if r["fidelity"] == p and r["case"] == c) for c in CASES.values()),
        p != "paper"))
    if preset not in presets:
        sys.exit(f"fidelity: --preset {preset}: no runs at it (have {', '.join(presets)})")
    t = Table(runs, preset)
    rows = claims(t)
    out = []
    w = out.append
    w("<!-- Generated by bench/fidelity.py from run outputs; do not edit by hand: rerun it. -->\n")
    w(f"Generated {datetime.date.today().isoformat()} by `python3 bench/fidelity.py "
      f"{a.command or ' '.join(a.inputs)}`.\n")
    w("## The runs\n")
    w("| case | fidelity | runs (seed) | steps flagged | reached ε11 [%] |")
    w("|---|---|---|---|---|")
    for f in [preset] + [p for p in presets if p != preset]:
        for c in CASES.values():
            g = t.group(c, f)
            if not g:
                continue
            seeds = ", ".join(f"{r['label']} ({fmt(r['seed'])})" for r in g)
            flagged = sum(r["observables"].get("flagged_steps") or 0 for r in g)
            ends = ", ".join(fmt(r["observables"].get("eps11_end")) for r in g)
            w(f"| {c} | {f} | {seeds} | {int(flagged)} | {ends} |")
    paper_n = sorted({len(t.group(c, "paper")) for c in CASES.values()} - {0})
    if not paper_n:
        paper_text = "no paper-fidelity runs"
    elif paper_n == [1]:
        paper_text = "the paper-fidelity column is one packing per case, not judged"
    else:
        paper_text = ("the paper-fidelity column is the mean of " + " / ".join(map(str, paper_n))
                      + " packings per case, not judged")
    held = [r for r in rows if r.used_for == HELD_OUT]
    ident = [r for r in rows if r.used_for == IDENTIFICATION]
    w(f"\n## The table\n\nVerdicts on the `{preset}` ensemble (mean ± sample std over packings, "
      f"the number of runs in brackets); {paper_text}. "
      f"Of {len(rows)} observations: {summary(rows)}. "
      f"Used for identification: {len(ident)} observations ({summary(ident)}). "
      f"**Held out: {len(held)} observations: {summary(held)}.** "
      "How each verdict is taken: the section \"How a verdict is taken\" of docs/fidelity.md "
      "(bench/verdicts.py); the note says in how many packings (or pairs of packings of the same "
      "seed) each observation is met; what each observable measures: engine/include/femxdem/"
      "analysis/observables.hpp and the `definitions` of observables.json.\n")
    w("| # | § | fig. | the paper says | measured as | measured | paper fidelity | verdict | used for "
      "| note |")
    w("|---|---|---|---|---|---|---|---|---|---|")
    for k, r in enumerate(rows, 1):
        cells = [str(k), r.sec, r.fig, f"“{r.quote}”", r.what, r.measured, r.paper or "-",
                 f"**{r.verdict}**", r.used_for, r.note]
        w("| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |")
    # Only the generated part between the markers is replaced; the
    # hand-written sections around it (parameters, triggers) stay.
    write_section(a.out, BEGIN, END, "\n".join(out) + "\n", whole_file_if_unmarked=True)


if __name__ == "__main__":
    main()
