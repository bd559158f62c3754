#!/usr/bin/env python3
# The scaling model of docs/performance.md ("Over MPI ranks"): projected wall
# time of a FEM×DEM run over P MPI ranks, from the measured quantities below.
#   T(P) = W / P' · I(N / P') + B · (2 (P' − 1) · o + 2 α + b_batch / β)
#          + S · N · c_sum / β + F · N · c_ve / β_fetch + S · t0
# P' = min(P, N) ranks have Gauss points (the others idle); W the VE work in
# core-seconds; I the load imbalance at N / P' points per rank (the slowest
# rank's share over the mean, measured post-peak on cgm2-teaching,
# bench/mpi-balance.py, LPT partition); B batches (one per Newton iteration,
# one more per CTO iteration). Each batch, rank 0 posts a request to every
# rank with points and reads the answers as they come (MPI_Isend, then
# whichever answers first): the latency α is paid once each way, and each
# message costs rank 0 its overhead o. S committed steps: each commit brings
# back from every point only its VeSummary and path (c_sum bytes); the
# committed VEs themselves (c_ve bytes each) come to rank 0 only F times: at
# each checkpoint (every K steps), each step with VE outputs (none here) and
# at the end, at the measured BETA_FETCH (deserialising them, not the wire,
# is the bound). t0 is rank 0's own serial time per step (FEM assembly and
# solve, outputs).
import math
import sys

# (o, α) per network: per-message CPU overhead at rank 0 and one-way latency
# (assumed, typical: not measured here).
NETWORKS = {"10 GbE (TCP)": (5e-6, 30e-6), "InfiniBand": (1e-6, 2e-6)}
BETA = 1.2e9  # bytes/s into rank 0 (10 Gb/s)
# VEs into rank 0: measured 12.9 MB in 0.070 s on loopback (cgm2 step 1, 2 ranks, when every commit
# sent them), bound by serialising and loading the VEs, not by the wire: 185 MB/s.
BETA_FETCH = 185e6
BYTES_PER_CALL = 78  # request 36 B + answer 42 B (measured: 1.38 MB / 17 600 remote calls)
VE_BYTES_400 = 147e3  # a committed 400-disc VE on the wire (cgm2 checkpoint: 29.4 MB / 200)
# A commit's record per point: point 4 B, VeSummary 376 B, its path (8 B + 32 B per increment,
# ~7 increments with continuing iterates) 232 B (cgm2-teaching: 27 kB per commit of 64 points).
SUMMARY_BYTES = 612
CHECKPOINT_EVERY = 5  # K: the README's cgm2 command
# Imbalance by points per rank (post-peak, cgm2-teaching, LPT on the previous step's cost).
IMBALANCE = [(64, 1.001), (32, 1.004), (16, 1.011), (12.8, 1.020), (8, 1.026), (4, 1.075),
             (3.12, 1.246), (2, 1.201), (1, 1.494)]


def imbalance(k):
    for kk, i in IMBALANCE:
        if k >= kk:
            return i
    return IMBALANCE[-1][1]


def project(name, N, W, B, S, t0, ranks=(16, 64, 256, 1024)):
    calls_per_batch = 195 * N / 200  # cgm2: 194 600 VE calls / ~1 000 batches
    fetches = math.ceil(S / CHECKPOINT_EVERY) + 1  # checkpoints and the end
    print(f"\n{name}: N = {N} Gauss points, W = {W:.0f} core-s, B = {B} batches, S = {S} steps, "
          f"t0 = {t0} s/step, VEs to rank 0 {fetches} times")
    print(f"{'P':>5} {'VE':>8} {'messages TCP / IB':>20} {'commit':>8} {'rank 0':>8} {'total TCP / IB':>16}")
    for P in ranks:
        Pp = min(P, N)
        ve = W / Pp * imbalance(N / Pp)
        commit = S * N * SUMMARY_BYTES / BETA + fetches * N * VE_BYTES_400 / BETA_FETCH
        serial = S * t0
        cols = []
        for label, (o, a) in NETWORKS.items():
            msg = B * (2 * (Pp - 1) * o + 2 * a + calls_per_batch * BYTES_PER_CALL / BETA)
            cols.append((msg, ve + msg + commit + serial))
        print(f"{P:5d} {ve:8.0f} {cols[0][0]:9.1f} / {cols[1][0]:7.1f} {commit:8.1f} {serial:8.0f}"
              f" {cols[0][1]:7.0f} / {cols[1][1]:6.0f}")


if __name__ == "__main__":
    # cgm2 (the run of c39b195, 2026-12-16): 2.1e8 DEM steps at 48 800 steps/s per core (bench dem), 828 Newton
    # iterations (+ CTO batches: ~1 000 batches), 120 steps. t0 measured (docs).
    # t0: rank 0 outside VE calls and messages, measured 0.525 s for cgm2's step 0 and 1.
    t0_cgm2 = float(sys.argv[1]) if len(sys.argv) > 1 else 0.5
    project("cgm2", 200, 2.1e8 / 48800, 1000, 120, t0_cgm2)
    # cgm2-fine: 4× the points and VE work, the same iterations per step (an assumption).
    project("cgm2-fine", 800, 4 * 2.1e8 / 48800, 1000, 120, 4 * t0_cgm2)
