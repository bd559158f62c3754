#!/usr/bin/env python3
"""Stage 1 of the identification (issue 33 item 2): the parameter point that best meets the four
identification rows of docs/fidelity.md (1, 5, 29, 30), on single Volume Elements over packings.

    python3 bench/ve-calibration/identify.py [RESULTS.csv ...] [--out docs/calibration.md]

RESULTS.csv: rows of bench/ve-calibration/analyze.py (default: the committed
docs/data/calibration/results.csv, the one-at-a-time sweeps and combinations, and
docs/data/calibration/identify.csv, the runs of calibrate.sh stage identify).
--out replaces the section between the markers of docs/calibration.md; without it the section is
printed. Deterministic: the same rows give the same text, byte for byte.

A candidate point is a contact-law set (kappa, alpha, lambda, mu, rolling length factor f; the
scene keys of each run's tag, see contact_point) and a meso-grain geometry (bonds.clusters,
bonds.cluster_size, bonds.max_weak_in_cluster; the standard preset's 6 / 15 / 2 unless the run was
made by stage identify). The geometry changes only CGM2's bonds (CGM1 bonds every contact weak,
CGM3 strong), so a geometry point takes CGM1 and CGM3 from its contact set's runs of the same
seed: same seed, same packing, for every case and geometry.

Per packing k (seed; only the seeds 1-4 every candidate has, so that candidates are compared on
the same packings) the four rows' single-VE proxies and their normalised misfits, each 0 when the
paper's bound or target is met and otherwise the miss relative to the paper's number:
  row 1   s_k = (max - min) / mean of the three cases' q/sigma3 at eps11 = 0.3 %; bound s <= 10 %:
          d1 = max(0, s_k - 0.10) / 0.10
  row 5   eps11 at the smoothed peak of CGM2 and of CGM3; target 1.15 %, met in [0.95, 1.35] %:
          d5 = mean over the two cases of (distance to [0.95, 1.35]) / 1.15
  row 29  intact weak bonds of the CGM2 VE at its peak, % of the initial; bound < 50 %:
          d29 = max(0, w_k - 50) / 50
  row 30  CGM2: eps_weak10 (10 % of the weak bonds broken) before eps_strong10 (10 % of the strong);
          a kind that never reaches 10 % counts at the run's end (3 %): d30 = max(0, ew - es) / max(es, 0.01 %)
          (0.01 %: one strain increment, so a strong kind broken at once divides by no zero)
misfit M_k = d1 + d5 + d29 + d30; a candidate's misfit M = mean_k M_k, its scatter the standard
error sd(M_k)/sqrt(n) (the packings' spread carried into the ranking), and against the winner the
paired difference M_k - M_k(winner) with its standard error: a runner-up within two of them is
not told apart from the winner by these packings. The winner is the smallest M (ties: the order
of the table, by M then the point's text).
"""
import argparse
import csv
import math
import os
import re
import statistics as st
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from docs_section import write_section  # noqa: E402

BEGIN = "<!-- identification table: begin (bench/ve-calibration/identify.py) -->"
END = "<!-- identification table: end -->"
HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.normpath(os.path.join(HERE, "..", "..", "docs", "data", "calibration"))
DEFAULT_INPUTS = [os.path.join(DATA, "results.csv"), os.path.join(DATA, "identify.csv")]

# The scenes' values (docs/scenes.md) and the standard preset's geometry: a run's tag names only
# what it changed.
DEFAULTS = dict(kappa=1000.0, alpha=1.0, lam=2.0, mu=0.5, f=0.1)
SHIPPED_GEOMETRY = (6, 15, 2)           # standard preset: bonds.clusters / cluster_size / max_weak
SEEDS = (1, 2, 3, 4)                    # the packings every candidate has
EPS_END = 3.0                           # calibrate.sh runs to eps11 = 3 %
# what the numbers of a combination's name set (combos.sh): k500_lam1_a0.7, k600_l0.05, ...
COMBO_TOKENS = [("lam", "lam"), ("mu", "mu"), ("k", "kappa"), ("a", "alpha"), ("l", "f")]
SWEEPS = {("alpha", "alpha"): "alpha", ("kappa", "kappa"): "kappa", ("lambda", "lambda"): "lam",
          ("mu", "mu"): "mu", ("rolling", "rolling_length_factor"): "f"}
# the runs that vary a knob that is not an identification parameter: kept out of the candidates
NOT_CANDIDATES = {("damping", "local_damping"), ("kt", "kt_over_kn")}


def combo_point(name):
    """k500_lam1_a0.7 -> {kappa: 500, lam: 1, alpha: 0.7}; 'default' -> {}."""
    p = {}
    if name == "default":
        return p
    for tok in name.split("_"):
        for prefix, key in COMBO_TOKENS:
            m = re.fullmatch(prefix + r"([0-9.]+)", tok)
            if m:
                p[key] = float(m.group(1))
                break
        else:
            sys.exit(f"identify: combination name {name!r}: token {tok!r} is not one of "
                     f"{[t for t, _ in COMBO_TOKENS]} followed by a number")
    return p


def contact_point(row):
    """(contact set as a sorted tuple, geometry) of one results row, or None when the run varies
    a knob that is not identified here (numerical damping, kt/kn)."""
    g, param, value = row["group"], row["param"], row["value"]
    p = dict(DEFAULTS)
    geom = SHIPPED_GEOMETRY
    if (g, param) in NOT_CANDIDATES:
        return None
    if g == "base":
        pass
    elif (g, param) in SWEEPS:
        p[SWEEPS[(g, param)]] = float(value)
    elif (g, param) == ("rolling", "rolling"):
        p["f"] = 0.0                                     # contact.rolling=false: no rolling resistance
    elif g == "combo":
        p.update(combo_point(param))
    elif g == "geom":                                    # geom__CONTACT=cCsSwW: stage identify
        p.update(combo_point(param))
        m = re.fullmatch(r"c(\d+)s(\d+)w(\d+)", value)
        if not m:
            sys.exit(f"identify: geometry {value!r} of run {row['run']} is not cCsSwW")
        geom = tuple(int(x) for x in m.groups())
    else:
        sys.exit(f"identify: run {row['run']}: group {g!r} / {param!r} is not known here")
    return tuple(sorted(p.items())), geom


def num(x):
    return None if x in ("", None) else float(x)


FAILED = {}  # {(contact, geometry): ["case seed N (rc R)", ...]}: runs that did not finish (load)


def load(paths):
    """{(contact, geometry): {case: {seed: row}}}; the same run twice must be the same numbers.
    A run that did not finish (rc not 0) is no row, and is recorded in FAILED so that the table
    names the points it leaves unranked."""
    runs = {}
    FAILED.clear()
    for path in paths:
        with open(path, newline="") as fh:
            for r in csv.DictReader(fh):
                if r["preset"] != "standard":
                    continue
                key = contact_point(r)
                if key is None:
                    continue
                if r["rc"] not in ("0", ""):
                    FAILED.setdefault(key, []).append(f"{r['case']} seed {r['seed']} (rc {r['rc']})")
                    continue
                seed = int(r["seed"])
                cell = runs.setdefault(key, {}).setdefault(r["case"], {})
                if seed in cell:
                    a, b = cell[seed], r
                    same = all(a[c] == b[c] for c in ("q_0.3", "eps_peak", "broken_weak_pct_peak",
                                                        "eps_weak10", "eps_strong10"))
                    if not same:
                        sys.exit(f"identify: runs {a['run']} and {b['run']} are the same point and "
                                 f"seed with different results")
                    continue
                cell[seed] = r
    return runs


def band_distance(x, lo, hi):
    return lo - x if x < lo else (x - hi if x > hi else 0.0)


# The misfit as defined above, and the alternatives the winner is checked against (robustness of
# the choice to the normalisation, which the paper does not give): row 5 over its tolerance 0.2 %
# instead of over 1.15 %, and the worse of CGM2 and CGM3 instead of their mean.
MAIN = dict(scale5=1.15, agg5="mean")
ALTERNATIVES = [("row 5 normalised by its tolerance 0.2 % (a 5.75 times heavier row 5)",
                 dict(scale5=0.2, agg5="mean")),
                ("row 5 the worse of CGM2 and CGM3 instead of their mean",
                 dict(scale5=1.15, agg5="max"))]


def proxies(r1, r2, r3, scale5=1.15, agg5="mean"):
    """The four rows' values and misfits for one packing (rows of CGM1, CGM2, CGM3)."""
    q = [float(r["q_0.3"]) for r in (r1, r2, r3)]
    s = (max(q) - min(q)) / st.mean(q)
    e2, e3 = float(r2["eps_peak"]), float(r3["eps_peak"])
    w = 100.0 - float(r2["broken_weak_pct_peak"])
    ew, es = num(r2["eps_weak10"]), num(r2["eps_strong10"])
    ew = EPS_END if ew is None else ew                  # never reached 10 %: the run's end
    es = EPS_END if es is None else es
    d = dict(d1=max(0.0, s - 0.10) / 0.10,
             d5=(max if agg5 == "max" else st.mean)(
                 (band_distance(e2, 0.95, 1.35), band_distance(e3, 0.95, 1.35))) / scale5,
             d29=max(0.0, w - 50.0) / 50.0,
             d30=max(0.0, ew - es) / max(es, 0.01))        # 0.01 %: one strain increment
    nw, ns = float(r2["n_weak0"]), float(r2["n_strong0"])
    v = dict(s=100 * s, e2=e2, e3=e3, w=w, ew=ew, es=es, strong=100 * ns / (nw + ns))
    return v, d


def se(x):
    return st.stdev(x) / math.sqrt(len(x)) if len(x) > 1 else float("nan")


def missing_runs(runs, contact, geom):
    """The case/seed runs a point lacks to be ranked (CGM1 and CGM3 from its contact set's
    shipped geometry, CGM2 its own), for the table's "not ranked" line."""
    cases = runs.get((contact, geom), {})
    base = runs.get((contact, SHIPPED_GEOMETRY), {})
    need = [("cgm1", base.get("cgm1", {})), ("cgm2", cases.get("cgm2", {})),
            ("cgm3", base.get("cgm3", {}))]
    return [f"{c} seed {k}" for c, have in need for k in SEEDS if k not in have]


def unranked(runs):
    """[(label, why)] of every point with a CGM2 run or a failed run that evaluate leaves out."""
    out = []
    for key in sorted(set(runs) | set(FAILED), key=lambda k: label(dict(contact=dict(k[0]), geom=k[1]))):
        contact, geom = key
        if "cgm2" not in runs.get(key, {}) and key not in FAILED:
            continue                  # a CGM1/CGM3-only contact set: its CGM2 is another geometry's
        miss = missing_runs(runs, contact, geom)
        if not miss:
            continue
        why = "missing " + ", ".join(miss)
        if key in FAILED:
            why += "; failed: " + ", ".join(FAILED[key])
        out.append((label(dict(contact=dict(contact), geom=geom)), why))
    return out


def evaluate(runs, how=MAIN):
    cands = []
    for (contact, geom), cases in runs.items():
        if "cgm2" not in cases or missing_runs(runs, contact, geom):
            continue
        base = runs[(contact, SHIPPED_GEOMETRY)]
        c1, c3 = base["cgm1"], base["cgm3"]
        per = [proxies(c1[k], cases["cgm2"][k], c3[k], **how) for k in SEEDS]
        M = [sum(d.values()) for _, d in per]
        cands.append(dict(contact=dict(contact), geom=geom, per=per, M=M, mean=st.mean(M), se=se(M)))
    if not cands:
        sys.exit("identify: no candidate has CGM1, CGM2 and CGM3 runs for seeds " + str(SEEDS))
    cands.sort(key=lambda c: (c["mean"], label(c)))
    win = cands[0]
    for c in cands:
        dd = [a - b for a, b in zip(c["M"], win["M"])]
        c["dM"], c["dse"] = st.mean(dd), se(dd)
    return cands


def g(x):
    return f"{x:g}"


def label(c):
    p = c["contact"]
    f = "off" if p["f"] == 0 else g(p["f"])
    cl, sz, mw = c["geom"]
    return (f"κ {g(p['kappa'])}, α {g(p['alpha'])}, λ {g(p['lam'])}, μ {g(p['mu'])}, f {f}; "
            f"{cl} × {sz} / w {mw}")


def share(c):
    cl, sz, _ = c["geom"]
    return 100.0 * cl * sz / 200.0                      # standard preset: 200 discs


def table(runs, sources):
    cands = evaluate(runs)
    win = cands[0]
    out = ["Generated by `python3 bench/ve-calibration/identify.py --out docs/calibration.md` from "
           + ", ".join(f"`{s}`" for s in sources) + f"; {len(cands)} candidate points, "
           f"packings (seeds) {', '.join(map(str, SEEDS))} at the `standard` preset (200 discs).", ""]
    n_zero = {r: sum(1 for c in cands if all(d[r] == 0 for _, d in c["per"])) for r in
              ("d1", "d5", "d29", "d30")}
    w = win["contact"]
    out += [f"**Winner: {label(win)}** (meso-grains: {share(win):.0f} % of the discs asked for), "
            f"misfit M = {win['mean']:.3f} ± {win['se']:.3f}. "
            f"Points meeting a row in all {len(SEEDS)} packings: row 1 {n_zero['d1']}, row 5 {n_zero['d5']}, "
            f"row 29 {n_zero['d29']}, row 30 {n_zero['d30']} of {len(cands)}.", ""]
    for text, how in ALTERNATIVES:
        alt = evaluate(runs, how)
        rank = next(i for i, c in enumerate(alt, 1) if label(c) == label(win))
        out += [f"With {text}: winner {label(alt[0])} (M = {alt[0]['mean']:.3f} ± {alt[0]['se']:.3f}); "
                f"this winner ranks {rank} (M = {alt[rank - 1]['mean']:.3f}).", ""]
    tied = [c for c in cands[1:] if c["dM"] <= 2 * c["dse"]]
    out += [f"Not told apart from the winner by these packings (paired ΔM ≤ 2 standard errors): "
            f"{len(tied)} point{'s' if len(tied) != 1 else ''}"
            + (": " + "; ".join(f"{label(c)} (ΔM {c['dM']:+.3f} ± {c['dse']:.3f})" for c in tied[:6])
               + (" …" if len(tied) > 6 else "") if tied else "") + ".", ""]
    left = unranked(runs)
    out += [f"Not ranked (a run missing or failed for seeds {', '.join(map(str, SEEDS))}): "
            + (f"{len(left)} point{'s' if len(left) != 1 else ''}: "
               + "; ".join(f"{lab} ({why})" for lab, why in left) if left else "none") + ".", ""]
    out += ["| rank | point: κ, α, λ, μ, f (rolling length factor); clusters × size / max weak | "
            "share % (strong bonds %) | row 1 spread % (d1) | row 5 ε_peak CGM2 / CGM3 % (d5) | "
            "row 29 intact weak % (d29) | row 30 ε_w10 / ε_s10 % (d30) | M ± SE | ΔM vs winner (paired) |",
            "|---|---|---|---|---|---|---|---|---|"]

    def col(c, v1, v2, dkey):
        vals = [v for v, _ in c["per"]]
        ds = [d[dkey] for _, d in c["per"]]
        met = sum(1 for x in ds if x == 0)
        a = st.mean(v[v1] for v in vals)
        txt = f"{a:.1f}" if v2 is None else f"{a:.2f} / {st.mean(v[v2] for v in vals):.2f}"
        return f"{txt} ({st.mean(ds):.2f}; {met}/{len(ds)})"

    for i, c in enumerate(cands, 1):
        mark = " (shipped)" if c["contact"] == DEFAULTS and c["geom"] == SHIPPED_GEOMETRY else ""
        dm = "–" if i == 1 else f"{c['dM']:+.3f} ± {c['dse']:.3f}"
        strong = st.mean(v["strong"] for v, _ in c["per"])
        out.append(f"| {i} | {label(c)}{mark} | {share(c):.0f} ({strong:.0f}) | {col(c, 's', None, 'd1')} | "
                   f"{col(c, 'e2', 'e3', 'd5')} | {col(c, 'w', None, 'd29')} | "
                   f"{col(c, 'ew', 'es', 'd30')} | {c['mean']:.3f} ± {c['se']:.3f} | {dm} |")
    out += ["", "Share: discs asked for in meso-grains, clusters × size / 200; in brackets the "
            "strong bonds of the CGM2 VE, % of its bonds at the start (measured). Each row cell: "
            "the mean over the packings of the proxy, then (the mean misfit of the row; the "
            "packings that meet it). M = d1 + d5 + d29 + d30 averaged over the packings; SE its "
            "standard error over them.", ""]
    return "\n".join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("results", nargs="*", help="analyze.py results CSVs (default: the committed ones)")
    ap.add_argument("--out", help="docs page to write the section into (default: print it)")
    a = ap.parse_args()
    paths = a.results or [p for p in DEFAULT_INPUTS if os.path.exists(p)]
    root = os.path.normpath(os.path.join(HERE, "..", ".."))
    sources = [os.path.relpath(os.path.abspath(p), root) for p in paths]
    write_section(a.out, BEGIN, END, table(load(paths), sources) + "\n")


if __name__ == "__main__":
    main()
