#!/usr/bin/env python3
"""The meso-grain map (issue 33 item 4): single-VE strength, peak strain and bond-breaking onset
over the share of discs in meso-grains and the ratio of strong to weak bond strength, and where
CGM2 > CGM3 (the paper's claim that the mixed material is stronger than the uniformly strong one).

    python3 bench/ve-calibration/mesomap.py OUT                 # after mesomap.sh OUT, analyze.py OUT
    python3 bench/ve-calibration/mesomap.py [RUNS.csv] [--shares SHARES.csv] [--out PAGE]
                                            [--svg FIG.svg] [--data DIR]

OUT: the folder mesomap.sh and analyze.py ran in; its results.csv (analyze.py's rows, those of
group `mesomap` are read) and shares.csv (mesomap.sh stage share); writes OUT/mesomap.md (the
section), OUT/mesomap.svg (the figure) and OUT/runs.csv (the per-run observables, the format
committed in docs/data/mesomap/). RUNS.csv: rows in either format (default: the committed
docs/data/mesomap/runs.csv; its shares: shares.csv next to it). --out replaces the section
between the markers of PAGE (docs/fidelity.md) and writes the figure next to the data
(docs/data/mesomap/mesomap.svg) unless --svg says where; --data DIR writes runs.csv and
shares.csv into DIR. Deterministic: the same rows give the same text and figure, byte for byte.

Per run (analyze.py): peak = the smoothed maximum of q/sigma3, eps_peak its eps11 (%), onset =
the first eps11 (%) at which 10 % of the bonds of a kind are broken (the earlier of eps_weak10 and
eps_strong10; beyond the run's 3 % when neither kind gets there), the broken weak / strong bonds at
the peak (% of that kind). A cell is (grains G of 10 discs, ratio R = strong / weak p*). CGM1 is
the cell G = 0 of every ratio and every cell of ratio 1 (every bond at p* 0.5: mesomap.sh's check
stage runs both and shows the same response); CGM3 of ratio R is every bond at p* = R * 0.5.

Verdict on CGM2 > CGM3 per cell (bench/verdicts.py, strict): d_k = peak CGM2 - peak CGM3 of
packing k; reproduced when mean d > 0 and d_k > 0 in >= 80 % of the packings; not reproduced when
the mean misses by more than 2 standard errors or more than half of the packings miss; within
scatter otherwise. Failed runs (rc != 0) are left out and listed.
"""
import argparse
import csv
import math
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))
import verdicts as V  # noqa: E402
from docs_section import write_section  # noqa: E402

BEGIN = "<!-- meso-grain map: begin (bench/ve-calibration/mesomap.py) -->"
END = "<!-- meso-grain map: end -->"
DATA = os.path.normpath(os.path.join(HERE, "..", "..", "docs", "data", "mesomap"))
EPS_END = 3.0          # mesomap.sh runs to eps11 = 3 %
WEAK_PSTAR = 0.5       # as shipped
DISCS = 200            # the standard preset's ve.discs
SIZE = 10              # mesomap.sh's bonds.cluster_size
COLS = ["case", "seed", "grains", "ratio", "peak", "eps_peak", "eps_weak10", "eps_strong10",
        "broken_weak_pct_peak", "broken_strong_pct_peak", "broken_pct_peak", "n_weak0",
        "n_strong0", "relax_capped", "rc"]
SHARE_COLS = ["seed", "grains_asked", "cluster_size", "discs", "discs_in_grains", "grains"]
SYMBOL = {V.REPRODUCED: "✓", V.SCATTER: "~", V.NOT: "✗", V.NA: ""}


def num(x):
    if x is None or str(x).strip() == "":
        return None
    v = float(x)
    return v if math.isfinite(v) else None


def parse_tag(case, value):
    """(grains, ratio) of a mesomap.sh run from its tag value: weak, strong_rR, gG_rR."""
    if value == "weak":
        return 0, 1
    m = re.fullmatch(r"strong_r(\d+)", value)
    if m:
        return None, int(m.group(1))
    m = re.fullmatch(r"g(\d+)_r(\d+)", value)
    if m:
        return int(m.group(1)), int(m.group(2))
    sys.exit(f"mesomap: run tag value '{value}' ({case}) is none of weak, strong_rR, gG_rR")


def load_runs(path):
    """rows of runs.csv (COLS) or of analyze.py's results.csv (group mesomap), as COLS dicts."""
    out = []
    with open(path) as fh:
        for r in csv.DictReader(fh):
            if "group" in r:
                if r["group"] != "mesomap":
                    continue
                g, ratio = parse_tag(r["case"], r["value"])
                r = dict(r, grains="" if g is None else g, ratio=ratio,
                         eps_weak10=r["eps_weak10"], eps_strong10=r["eps_strong10"])
            missing = [c for c in COLS if c not in r]
            if missing:
                sys.exit(f"mesomap: {path}: columns missing: {', '.join(missing)}")
            out.append({c: str(r[c]) for c in COLS})
    key = lambda r: (r["case"], int(r["ratio"]), -1 if r["grains"] == "" else int(r["grains"]),
                     int(r["seed"]))
    out.sort(key=key)
    seen = {}
    for r in out:
        k = key(r)
        if k in seen and seen[k] != r:
            sys.exit(f"mesomap: {path}: the same run twice with different numbers: {r['case']} "
                     f"grains {r['grains']} ratio {r['ratio']} seed {r['seed']}")
        seen[k] = r
    return [seen[k] for k in sorted(seen)]


def load_shares(path):
    if not path or not os.path.exists(path):
        return []
    with open(path) as fh:
        return [{c: r[c] for c in SHARE_COLS} for r in csv.DictReader(fh)]


def onset(r):
    v = [x for x in (num(r["eps_weak10"]), num(r["eps_strong10"])) if x is not None]
    return min(v) if v else None


class Map:
    """The runs by case and cell: cgm1[seed], cgm3[ratio][seed], cgm2[(grains, ratio)][seed]."""

    def __init__(self, runs, shares):
        self.failed = [r for r in runs if r["rc"] not in ("0", "")]
        ok = [r for r in runs if r["rc"] in ("0", "")]
        self.n_runs = len(runs)
        self.cgm1, self.cgm3, self.cgm2, self.checks = {}, {}, {}, []
        for r in ok:
            s = int(r["seed"])
            if r["case"] == "cgm1":
                self.cgm1[s] = r
            elif r["case"] == "cgm3":
                self.cgm3.setdefault(int(r["ratio"]), {})[s] = r
            elif r["case"] == "cgm2" and (int(r["grains"]) == 0 or int(r["ratio"]) == 1):
                self.checks.append(r)           # CGM1 by construction: the check stage
            elif r["case"] == "cgm2":
                self.cgm2.setdefault((int(r["grains"]), int(r["ratio"])), {})[s] = r
        self.grains = sorted({g for g, _ in self.cgm2})
        self.ratios = sorted({1} | set(self.cgm3) | {r for _, r in self.cgm2})
        self.seeds = sorted({int(r["seed"]) for r in runs})
        self.shares = {}
        for sh in shares:
            self.shares.setdefault(int(sh["grains_asked"]), []).append(
                (int(sh["discs_in_grains"]) / int(sh["discs"]), int(sh["grains"])))

    def case2(self, g, ratio):
        """CGM2 runs of a cell by seed; CGM1's where the cell is CGM1 (G = 0 or ratio 1)."""
        if g == 0 or ratio == 1:
            return self.cgm1
        return self.cgm2.get((g, ratio), {})

    def case3(self, ratio):
        return self.cgm1 if ratio == 1 else self.cgm3.get(ratio, {})

    def delta(self, g, ratio):
        """paired peak CGM2 - CGM3 by seed."""
        a, b = self.case2(g, ratio), self.case3(ratio)
        return [num(a[s]["peak"]) - num(b[s]["peak"]) for s in sorted(a) if s in b]

    def verdict(self, g, ratio):
        return V.bound(self.delta(g, ratio), lo=0.0, strict_lo=True)

    def verdict1(self, g, ratio):
        """CGM2 > CGM1 (the meso-grains strengthen the weak cement), paired by seed."""
        a = self.case2(g, ratio)
        return V.bound([num(a[s]["peak"]) - num(self.cgm1[s]["peak"]) for s in sorted(a)
                        if s in self.cgm1], lo=0.0, strict_lo=True)


def mean_se(values):
    v = V.finite(values)
    if not v:
        return None, None, 0
    return V.mean(v), V.standard_error(v), len(v)


def fmt(values, d=2, pct=False):
    m, se, n = mean_se(values)
    if m is None:
        return "–"
    unit = " %" if pct else ""
    if n == 1 or not math.isfinite(se):
        return f"{m:.{d}f}{unit}"
    return f"{m:.{d}f} ± {se:.{d}f}{unit}"


def col(runs, key):
    return [num(r[key]) for r in runs.values()]


def onsets(runs):
    return [onset(r) for r in runs.values()]


def share_label(g):
    return f"{100 * g * SIZE // DISCS} %"


def strong_fraction(runs):
    return [100.0 * int(r["n_strong0"]) / (int(r["n_strong0"]) + int(r["n_weak0"]))
            for r in runs.values() if int(r["n_strong0"]) + int(r["n_weak0"]) > 0]


def section(m, source, figure):
    g_all = [0] + m.grains
    ratios = m.ratios
    out = [f"<!-- Generated by bench/ve-calibration/mesomap.py from {source}; do not edit by hand: "
           "rerun it. -->", ""]
    out.append(f"Generated by `python3 bench/ve-calibration/mesomap.py --out docs/fidelity.md` "
               f"from `{source}` ({m.n_runs} single-VE runs of `bench/ve-calibration/mesomap.sh`, "
               f"`standard` preset, {DISCS} discs, packings (seeds) "
               f"{', '.join(str(s) for s in m.seeds)}; grains of {SIZE} discs, weak p* "
               f"{WEAK_PSTAR:g}). Mean ± standard error over the packings; strains in %.")
    out.append("")
    if m.failed:
        out.append("Failed runs, left out: " + "; ".join(
            f"{r['case']} grains {r['grains'] or '–'} ratio {r['ratio']} seed {r['seed']} (rc {r['rc']})"
            for r in m.failed) + ".")
        out.append("")
    if m.checks:
        same = [r for r in m.checks if int(r["seed"]) in m.cgm1 and all(
            r[k] == m.cgm1[int(r["seed"])][k] for k in ("peak", "eps_peak", "broken_pct_peak"))]
        out.append("Check (mesomap.sh stage check): " + "; ".join(
            f"CGM2 of {r['grains']} grains at ratio {r['ratio']}, seed {r['seed']}" for r in m.checks)
            + (f": {'the same' if len(same) == len(m.checks) else 'NOT the same'} peak, peak strain "
               "and broken bonds at the peak as CGM1 of the seed, so 0 % and ratio 1 are CGM1's runs."))
        out.append("")
    # verdict summary
    cells = [(g, r) for r in ratios if r > 1 for g in m.grains]
    vs = {c: m.verdict(*c) for c in cells}
    count = {k: sum(1 for c in cells if vs[c].verdict == k) for k in V.ORDER}
    held = [c for c in cells if vs[c].verdict == V.REPRODUCED]
    out.append(f"**CGM2 > CGM3 over {len(cells)} cells (share > 0, ratio > 1): "
               f"{count[V.REPRODUCED]} reproduced, {count[V.SCATTER]} within scatter, "
               f"{count[V.NOT]} not reproduced"
               + (f", {count[V.NA]} without runs" if count[V.NA] else "") + ".** "
               + ("Reproduced at: " + "; ".join(
                   f"share {share_label(g)}, ratio {r} (met in {vs[(g, r)].met} of {vs[(g, r)].n})"
                   for g, r in held) + "." if held else "Reproduced nowhere."))
    v1 = {c: m.verdict1(*c) for c in cells}
    count1 = {k: sum(1 for c in cells if v1[c].verdict == k) for k in V.ORDER}
    out.append(f"For comparison, CGM2 > CGM1 (paired likewise): {count1[V.REPRODUCED]} reproduced, "
               f"{count1[V.SCATTER]} within scatter, {count1[V.NOT]} not reproduced.")
    out.append("")
    out.append(f"![The meso-grain map: mean peak q/σ3 (left) and CGM2 − CGM3 (right)]({figure})")
    out.append("")
    head = "| ratio | " + " | ".join(f"{share_label(g)}" for g in g_all) + " | CGM3 |"
    sep = "|---" * (len(g_all) + 2) + "|"
    # peak
    out += ["Peak q/σ3 (smoothed) of the CGM2 VE by share of discs asked for in meso-grains (0 % is "
            "CGM1, as is every cell of ratio 1) and of the CGM3 VE of the ratio:", "", head, sep]
    for r in ratios:
        out.append(f"| {r} | " + " | ".join(fmt(col(m.case2(g, r), "peak")) for g in g_all)
                   + f" | {fmt(col(m.case3(r), 'peak'))} |")
    out.append("")
    out += ["CGM2 − CGM3, peak q/σ3 paired by packing (packings where CGM2 > CGM3), and the strict "
            "verdict on CGM2 > CGM3 (✓ reproduced, ~ within scatter, ✗ not reproduced):", "",
            "| ratio | " + " | ".join(f"{share_label(g)}" for g in m.grains) + " |",
            "|---" * (len(m.grains) + 1) + "|"]
    for r in ratios:
        if r == 1:
            continue
        cells_r = []
        for g in m.grains:
            d = m.delta(g, r)
            if not d:
                cells_r.append("–")
                continue
            v = vs[(g, r)]
            pos = sum(1 for x in d if x > 0)
            cells_r.append(f"{fmt(d)} ({pos}/{len(d)}) {SYMBOL[v.verdict]}")
        out.append(f"| {r} | " + " | ".join(cells_r) + " |")
    out.append("")
    out += ["ε11 at the peak (%):", "", head, sep]
    for r in ratios:
        out.append(f"| {r} | " + " | ".join(fmt(col(m.case2(g, r), "eps_peak")) for g in g_all)
                   + f" | {fmt(col(m.case3(r), 'eps_peak'))} |")
    out.append("")
    out += ["Bond-breaking onset, the first ε11 (%) at which 10 % of the bonds of a kind are broken "
            f"(a run where neither kind gets there counts at its end, {EPS_END:g} %):", "", head, sep]
    for r in ratios:
        fill = lambda runs: [x if x is not None else EPS_END for x in onsets(runs)]
        out.append(f"| {r} | " + " | ".join(fmt(fill(m.case2(g, r))) for g in g_all)
                   + f" | {fmt(fill(m.case3(r)))} |")
    out.append("")
    # the geometry reached
    out += ["The geometry reached (`femxdem prepare`, mesomap.sh stage share; strong bonds from the "
            "runs of ratio > 1): a grain stops growing when its neighbours are taken and a rattler "
            "joins none, so the share reached is below the share asked for at high shares.", "",
            "| grains × 10 discs | share asked | discs in grains (share reached) | grains formed | "
            "strong bonds, % of the bonds |", "|---|---|---|---|---|"]
    for g in m.grains:
        sh = m.shares.get(g, [])
        reach = fmt([100 * a for a, _ in sh], 1, pct=True) if sh else "–"
        formed = fmt([b for _, b in sh], 1) if sh else "–"
        by_seed = {}                    # the same packing at every ratio: one value per seed
        for r in ratios:
            for seed, run in m.cgm2.get((g, r), {}).items():
                by_seed.setdefault(seed, strong_fraction({seed: run}))
        sf = [x for seed in sorted(by_seed) for x in by_seed[seed]]
        out.append(f"| {g} | {share_label(g)} | {reach} | {formed} | {fmt(sf, 1, pct=True)} |")
    out.append("")
    # the micro-analysis
    out += ["Bonds broken at the peak, % of their kind: CGM2 weak / strong, and CGM3 (all strong):",
            "", "| ratio | " + " | ".join(f"{share_label(g)}" for g in m.grains) + " | CGM3 |",
            "|---" * (len(m.grains) + 2) + "|"]
    for r in ratios:
        if r == 1:
            continue
        row = []
        for g in m.grains:
            runs = m.case2(g, r)
            row.append(f"{fmt(col(runs, 'broken_weak_pct_peak'), 0)} / "
                       f"{fmt(col(runs, 'broken_strong_pct_peak'), 0)}" if runs else "–")
        out.append(f"| {r} | " + " | ".join(row)
                   + f" | {fmt(col(m.case3(r), 'broken_strong_pct_peak'), 0)} |")
    out.append("")
    return "\n".join(out)


# ---- the figure: two heat maps, hand-written SVG (no plotting library on this machine) ----------
def lerp(c0, c1, t):
    return tuple(round(a + (b - a) * t) for a, b in zip(c0, c1))


def hexc(c):
    return "#%02x%02x%02x" % c


def svg(m):
    g_all = [0] + m.grains
    ratios = sorted(m.ratios, reverse=True)          # strongest ratio on top
    cw, ch, x0, y0, gap = 44, 26, 58, 40, 70
    w1 = cw * (len(g_all) + 1)                        # + the CGM3 column
    w2 = cw * len(m.grains)
    width = x0 + w1 + gap + w2 + 20
    height = y0 + ch * len(ratios) + 76
    peaks = [mean_se(col(m.case2(g, r), "peak"))[0] for r in ratios for g in g_all]
    peaks += [mean_se(col(m.case3(r), "peak"))[0] for r in ratios]
    peaks = [p for p in peaks if p is not None]
    lo, hi = (min(peaks), max(peaks)) if peaks and min(peaks) > 0 else (1.0, 1.0)
    deltas = [mean_se(m.delta(g, r))[0] for r in ratios if r > 1 for g in m.grains]
    dmax = max([abs(d) for d in deltas if d is not None] + [1e-9])
    s = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
         f'font-family="sans-serif" font-size="10">',
         f'<rect width="{width}" height="{height}" fill="white"/>',
         f'<text x="{x0}" y="14" font-size="11">mean peak q/σ3 ({lo:.2f} white … {hi:.2f} dark, log)</text>',
         f'<text x="{x0 + w1 + gap}" y="14" font-size="11">CGM2 − CGM3 (red &gt; 0, blue &lt; 0; ±{dmax:.2f} darkest)</text>']

    def cell(x, y, fill, label, border=""):
        edge = {"": 'stroke="#888" stroke-width="0.5"', V.REPRODUCED: 'stroke="#000" stroke-width="2.5"',
                V.SCATTER: 'stroke="#000" stroke-width="1.5" stroke-dasharray="3,2"'}.get(
                    border, 'stroke="#888" stroke-width="0.5"')
        s.append(f'<rect x="{x}" y="{y}" width="{cw}" height="{ch}" fill="{fill}" {edge}/>')
        rgb = [int(fill[i:i + 2], 16) for i in (1, 3, 5)]
        ink = ' fill="white"' if 0.299 * rgb[0] + 0.587 * rgb[1] + 0.114 * rgb[2] < 120 else ""
        s.append(f'<text x="{x + cw / 2:g}" y="{y + ch / 2 + 3.5:g}" text-anchor="middle"{ink}>{label}</text>')

    def shade(p):                     # log scale: the strongest CGM3 would wash the rest out
        t = 0.0 if hi <= lo else math.log(p / lo) / math.log(hi / lo)
        return hexc(lerp((255, 255, 255), (40, 90, 160), t))

    for i, r in enumerate(ratios):
        y = y0 + i * ch
        s.append(f'<text x="{x0 - 6}" y="{y + ch / 2 + 3.5:g}" text-anchor="end">{r}</text>')
        for j, g in enumerate(g_all + ["cgm3"]):
            runs = m.case3(r) if g == "cgm3" else m.case2(g, r)
            p = mean_se(col(runs, "peak"))[0]
            if p is None:
                cell(x0 + j * cw, y, "#eeeeee", "")
                continue
            cell(x0 + j * cw, y, shade(p), f"{p:.2f}")
        if r == 1:
            continue
        for j, g in enumerate(m.grains):
            x = x0 + w1 + gap + j * cw
            d = mean_se(m.delta(g, r))[0]
            if d is None:
                cell(x, y, "#eeeeee", "")
                continue
            t = math.sqrt(min(1.0, abs(d) / dmax))    # sqrt: small differences stay visible
            fill = hexc(lerp((255, 255, 255), (200, 40, 40) if d > 0 else (40, 90, 200), t))
            v = m.verdict(g, r).verdict
            cell(x, y, fill, f"{d:+.2f}{SYMBOL[v]}", v)
    yb = y0 + ch * len(ratios)
    for j, g in enumerate(g_all + ["cgm3"]):
        lab = "CGM3" if g == "cgm3" else share_label(g)
        s.append(f'<text x="{x0 + j * cw + cw / 2:g}" y="{yb + 13}" text-anchor="middle">{lab}</text>')
    for j, g in enumerate(m.grains):
        s.append(f'<text x="{x0 + w1 + gap + j * cw + cw / 2:g}" y="{yb + 13}" '
                 f'text-anchor="middle">{share_label(g)}</text>')
    s.append(f'<text x="{x0 + w1 / 2:g}" y="{yb + 28}" text-anchor="middle">share of discs in '
             'meso-grains (asked for)</text>')
    s.append(f'<text x="{x0 + w1 + gap + w2 / 2:g}" y="{yb + 28}" text-anchor="middle">share (asked for)'
             '</text>')
    s.append(f'<text x="{x0}" y="{yb + 44}">CGM2 &gt; CGM3 (strict rule): ✓ reproduced (bold edge), '
             '~ within scatter (dashed), ✗ not reproduced</text>')
    s.append(f'<text x="14" y="{y0 + ch * len(ratios) / 2:g}" text-anchor="middle" '
             f'transform="rotate(-90 14 {y0 + ch * len(ratios) / 2:g})">strong / weak p*</text>')
    s.append(f'<text x="{x0}" y="{yb + 60}" fill="#555">{len(m.seeds)} packings, single VEs of '
             f'{DISCS} discs (standard preset); 0 % and ratio 1 are CGM1</text>')
    s.append("</svg>")
    return "\n".join(s) + "\n"


def write_csv(path, cols, rows):
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(cols)
        for r in rows:
            w.writerow([r[c] for c in cols])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("input", nargs="?", help="OUT folder of mesomap.sh, or a runs CSV "
                    "(default: docs/data/mesomap/runs.csv)")
    ap.add_argument("--shares", help="shares.csv of mesomap.sh stage share (default: next to the input)")
    ap.add_argument("--out", help="docs page to write the section into (default: print it)")
    ap.add_argument("--svg", help="where to write the figure")
    ap.add_argument("--data", help="folder to write runs.csv and shares.csv into")
    a = ap.parse_args()
    folder = a.input if a.input and os.path.isdir(a.input) else None
    if folder:
        runs_path = os.path.join(folder, "results.csv")
        if not os.path.exists(runs_path):
            sys.exit(f"mesomap: {runs_path} missing: run python3 bench/ve-calibration/analyze.py {folder}")
    else:
        runs_path = a.input or os.path.join(DATA, "runs.csv")
    shares_path = a.shares or os.path.join(os.path.dirname(os.path.abspath(runs_path)), "shares.csv")
    runs, shares = load_runs(runs_path), load_shares(shares_path)
    if not runs:
        sys.exit(f"mesomap: {runs_path} has no mesomap runs")
    m = Map(runs, shares)
    root = os.path.normpath(os.path.join(HERE, "..", ".."))
    source = os.path.relpath(os.path.abspath(runs_path), root)
    if source.startswith(".."):
        source = runs_path
    # The figure: next to the section's data (docs/data/mesomap/) when a page is written, linked
    # from docs/fidelity.md whatever --svg says (so a regeneration elsewhere gives the same page).
    if folder and not a.out:
        svg_path, figure = a.svg or os.path.join(folder, "mesomap.svg"), "mesomap.svg"
    else:
        svg_path = a.svg or (os.path.join(DATA, "mesomap.svg") if a.out else None)
        figure = "data/mesomap/mesomap.svg"
    text = section(m, source, figure) + "\n"
    if folder and not a.out:
        with open(os.path.join(folder, "mesomap.md"), "w") as fh:
            fh.write(text)
        write_csv(os.path.join(folder, "runs.csv"), COLS, runs)
        print(f"{len(runs)} runs -> {folder}/mesomap.md, {folder}/runs.csv, {svg_path}")
    else:
        write_section(a.out, BEGIN, END, text)
    if svg_path:
        with open(svg_path, "w") as fh:
            fh.write(svg(m))
    if a.data:
        os.makedirs(a.data, exist_ok=True)
        write_csv(os.path.join(a.data, "runs.csv"), COLS, runs)
        write_csv(os.path.join(a.data, "shares.csv"), SHARE_COLS, shares)


if __name__ == "__main__":
    main()
