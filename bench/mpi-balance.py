#!/usr/bin/env python3
# usage: FEMXDEM_MPI_TIMES=t.csv mpirun -np 2 femxdem run cgm2-teaching --balance cyclic --out o
#        python3 bench/mpi-balance.py t.csv.points o/macro.csv
# Offline load-balance model from a run's per-point DEM steps per commit
# (FEMXDEM_MPI_TIMES=FILE → FILE.points): for P ranks, the slowest rank's
# share against the mean, summed over the post-peak commits, for the cyclic
# partition and for LPT on the previous commit's costs (the --balance cost
# policy, without its 10 % gate).
import csv, sys, collections
pts = collections.defaultdict(dict)
for r in csv.DictReader(open(sys.argv[1])):
    pts[int(r['commit'])][int(r['point'])] = int(r['dem_steps'])
macro = list(csv.DictReader(open(sys.argv[2])))
q = [float(r['q_over_sigma3']) for r in macro]
peak = max(range(len(q)), key=lambda i: q[i])  # history row = commit index (no cuts)
commits = sorted(pts)
N = len(pts[commits[0]])
def lpt(cost, P):
    order = sorted(range(N), key=lambda p: (-cost[p], p))
    load = [0] * P; own = [0] * N
    for p in order:
        r = min(range(P), key=lambda r: (load[r], r)); own[p] = r; load[r] += cost[p]
    return own
post = [c for c in commits if c > peak]
allc = [pts[c][p] for c in post for p in range(N)]
mean_pt = sum(allc) / len(allc)
print(f"N={N} points, post-peak commits {len(post)} (peak at history row {peak})")
print(f"per-point DEM steps per post-peak step: mean {mean_pt:.0f}, max {max(allc)}, max/mean {max(allc)/mean_pt:.2f}")
# step-to-step persistence of the costliest points
print("P  points/rank  cyclic max/mean  lpt(prev step) max/mean  ideal-lower-bound max/mean")
for P in [2, 3, 4, 8, 10, 16, 32, 41, 64, 128]:
    if P > N: break
    cyc = mx_l = mean = bound = 0
    prev = None
    for c in post:
        cost = pts[c]
        tot = sum(cost.values())
        mean += tot / P
        loads = [0] * P
        for p in range(N): loads[p % P] += cost[p]
        cyc += max(loads)
        own = lpt(pts[c - 1], P) if (c - 1) in pts else [p % P for p in range(N)]
        loads = [0] * P
        for p in range(N): loads[own[p]] += cost[p]
        mx_l += max(loads)
        bound += max(tot / P, max(cost.values()))
    print(f"{P:4d} {N/P:8.2f} {cyc/mean:10.3f} {mx_l/mean:12.3f} {bound/mean:12.3f}")
