#!/usr/bin/env python3
"""The mesh study's tables (issue 32 item 6, issue 34 item 4) from run folders.

    python3 bench/mesh_study.py RUN_DIR [RUN_DIR ...]

Each RUN_DIR is a finished `femxdem run` (macro.csv, band.csv, scene.json) on which `femxdem
report` has run (it writes band.csv's width_fwhm). Per run: the mesh, the regularisation and its
modulus D, the packing (seed), the committed steps and whether every one converged, the peak q/σ3
and its ε11, q/σ3 at the end, the post-peak slope (the mean d(q/σ3)/dε11 over the 1 % of ε11
after the peak), the work put in after the peak per unit initial area, W = σ3 ∫ (q/σ3) dε11 +
σ3 Δε_v from the peak to the end [kPa] (the deviatoric and the confining pressure's work; with
softening most of it is dissipated in the band), and the band at the end (angle of its main
segment, its width area/length in metres and in elements, width_fwhm in metres and in elements
of that mesh, "none" where fewer than 2 lines normal to the band reach half its maximum).
Then per (regularisation, D, mesh): means ± standard errors over the packings, and the ratio of
the mean width_fwhm of each mesh to the coarsest one's.
"""
import csv
import json
import math
import os
import statistics as st
import sys


def load(run):
    scene = json.load(open(os.path.join(run, "scene.json")))
    m = scene.get("macro", {})
    nx, ny = m.get("nx", 5), m.get("ny", 10)
    width, height = m.get("width", 1.0), m.get("height", 2.0)
    reg = m.get("regularisation", "none")
    D = m.get("second_gradient", {}).get("modulus") if reg == "second_gradient" else None
    rows = list(csv.DictReader(open(os.path.join(run, "macro.csv"))))[1:]
    sigma3 = scene.get("sigma3", 1e5)
    e = [float(r["eps11"]) for r in rows]
    q = [float(r["q_over_sigma3"]) for r in rows]
    ev = [float(r["eps_v"]) for r in rows]
    converged = all(r["converged"] == "1" for r in rows)
    k = max(range(len(q)), key=lambda i: q[i])
    # post-peak slope: over the 1 % of eps11 after the peak (or to the end)
    j = next((i for i in range(k, len(e)) if e[i] >= e[k] + 0.01), len(e) - 1)
    slope = (q[j] - q[k]) / (e[j] - e[k]) if j > k else float("nan")
    W = sum(0.5 * (q[i] + q[i - 1]) * (e[i] - e[i - 1]) for i in range(k + 1, len(e))) * sigma3
    W += sigma3 * (ev[-1] - ev[k])
    band = list(csv.DictReader(open(os.path.join(run, "band.csv"))))[-1]
    h = math.sqrt(width / nx * height / ny)
    fw = band.get("width_fwhm", "nan")
    fw = float(fw) if fw not in ("", "nan") else float("nan")
    return dict(run=os.path.basename(os.path.normpath(run)), mesh=f"{nx}×{ny}", nx=nx, h=h,
                reg=reg, D=D, seed=scene.get("seed", 1), steps=len(rows), converged=converged,
                peak=q[k], e_peak=100 * e[k], q_end=q[-1], slope=slope, W=W / 1e3,
                angle=float(band["angle_deg"]), width=float(band["width"]), fwhm=fw)


def f(x, fmt="{:.3g}"):
    return "none" if x is None or (isinstance(x, float) and math.isnan(x)) else fmt.format(x)


def mean_se(xs):
    xs = [x for x in xs if not math.isnan(x)]
    if not xs:
        return "none"
    if len(xs) == 1:
        return f"{xs[0]:.3g} (1)"
    return f"{st.mean(xs):.3g} ± {st.stdev(xs) / math.sqrt(len(xs)):.2g} ({len(xs)})"


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__.split("\n\n")[1])
    runs = sorted((load(r) for r in sys.argv[1:]),
                  key=lambda r: (r["reg"], r["D"] or 0, r["nx"], r["seed"]))
    print("| run | mesh | D [N] | packing | steps, all converged | peak q/σ3 at ε11 [%] | q/σ3 at the end | "
          "post-peak slope d(q/σ3)/dε11 | W after the peak [kPa] | band angle [°] | width [m] (elements) | "
          "width_fwhm [m] (elements) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in runs:
        print(f"| {r['run']} | {r['mesh']} | {f(r['D'], '{:g}')} | {r['seed']} | {r['steps']}, "
              f"{'yes' if r['converged'] else '**no**'} | {r['peak']:.2f} at {r['e_peak']:.2f} | "
              f"{r['q_end']:.2f} | {f(r['slope'], '{:.0f}')} | {r['W']:.1f} | {r['angle']:.0f} | "
              f"{r['width']:.3f} ({r['width'] / r['h']:.2f}) | "
              f"{f(r['fwhm'], '{:.3f}')} ({f(r['fwhm'] / r['h'], '{:.2f}')}) |")
    print()
    print("| regularisation, D [N] | mesh | packings | peak q/σ3 | q/σ3 at the end | post-peak slope | "
          "W after the peak [kPa] | band angle [°] | width [m] | width_fwhm [m] | width_fwhm in elements | "
          "mean width_fwhm / the coarsest mesh's |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    groups = {}
    for r in runs:
        groups.setdefault((r["reg"], r["D"]), {}).setdefault((r["nx"], r["mesh"], r["h"]), []).append(r)
    for (reg, D), meshes in groups.items():
        base = None
        for (nx, mesh, h), rs in sorted(meshes.items()):
            fw = [r["fwhm"] for r in rs if not math.isnan(r["fwhm"])]
            m = st.mean(fw) if fw else float("nan")
            if base is None:
                base = m
            ratio = m / base if fw and base and not math.isnan(base) else float("nan")
            label = reg if D is None else f"{reg}, {D:g}"
            print(f"| {label} | {mesh} | {len(rs)} | {mean_se([r['peak'] for r in rs])} | "
                  f"{mean_se([r['q_end'] for r in rs])} | {mean_se([r['slope'] for r in rs])} | "
                  f"{mean_se([r['W'] for r in rs])} | {mean_se([r['angle'] for r in rs])} | "
                  f"{mean_se([r['width'] for r in rs])} | {mean_se([r['fwhm'] for r in rs])} | "
                  f"{mean_se([r['fwhm'] / h for r in rs])} | {f(ratio, '{:.2f}')} |")


if __name__ == "__main__":
    main()
