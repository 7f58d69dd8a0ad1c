#!/usr/bin/env bash
# Step-time scaling of the MPS solver with particle count and its 1-to-2-thread speed-up, measured in one run:
# for each resolution of BM_Step (about 1e3, 1e4, 1e5 particles; bench/kernels_bench.cpp) one process on 1
# thread and one on 2 threads, alternating, so that a change of machine load hits both thread counts alike.
# Prints per size the median step time over REPEATS rounds and the stage shares, the exponent p of t_step ~ N^p
# (least squares of log t against log N) for each thread count, and the speed-up t(1)/t(2) per size. Raw JSON goes
# to OUTDIR. Beside each step the PPE product alone (BM_PpeProduct) runs on the same thread counts: its speed-up
# is what the machine gives the solve's main kernel at that size and moment, the reference for the step's.
# Usage: [REPEATS=3] [SIZES="13 59 212"] [MPSV_BENCH_SET="mps.preconditioner.scheme=ic0"] bench/step_scaling.sh [OUTDIR] [BUILDDIR]   (the build needs the
# mpsv_bench target; MPSV_BENCH_SET overrides scene keys, e.g. the preconditioner, default AMG)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/bench_step_scaling}
build=${2:-build}
bin=$build/bench/mpsv_bench
[ -x "$bin" ] || { echo "no $bin: build the mpsv_bench target first" >&2; exit 2; }
mkdir -p "$out"
echo "load before: $(uptime)"
echo "scene overrides (MPSV_BENCH_SET): ${MPSV_BENCH_SET:-none}"
# REPEATS rounds (default 3): a 1e3-particle step takes about a millisecond, so one process's 20 steps are easily
# disturbed; each size and thread count is the median of the rounds.
repeats=${REPEATS:-3}
# SIZES: the L/n of BM_Step (13, 40, 59, 212, 700: about 1e3, 5e3, 1e4, 1e5 and 1e6 particles); 700 takes minutes.
sizes=${SIZES:-13 59 212}
for ((round = 1; round <= repeats; round++)); do
  for n in $sizes; do
    for threads in 1 2; do
      OMP_DYNAMIC=false OMP_NUM_THREADS=$threads "$bin" --benchmark_filter="^BM_Step/$n/" \
        --benchmark_format=json --benchmark_out="$out/step_n${n}_t${threads}_r${round}.json" \
        --benchmark_out_format=json > /dev/null
      # The PPE product alone, right after the step and in a process of its own (the step's peak memory stays its
      # own): what a second thread gains on the machine at this size and moment, for a kernel without waits inside it.
      OMP_DYNAMIC=false OMP_NUM_THREADS=$threads "$bin" --benchmark_filter="^BM_PpeProduct/$n/" \
        --benchmark_format=json --benchmark_out="$out/product_n${n}_t${threads}_r${round}.json" \
        --benchmark_out_format=json > /dev/null
    done
  done
done
echo "load after:  $(uptime)"
# A fixed team of 2 threads needs 2 free cores at every barrier: on a loaded machine its time says more about
# the load than about the code.
awk -v cores="$(nproc)" '{ if ($1 > cores - 1.5) printf "WARNING: load average %s on %d cores: the 2-thread times measure the machine load, not a speed-up\n", $1, cores }' /proc/loadavg
/usr/bin/python3 - "$out" "$repeats" "$sizes" <<'PY'
import glob, json, os, re, sys
import numpy as np

out, repeats, this_run_sizes = sys.argv[1], int(sys.argv[2]), {int(n) for n in sys.argv[3].split()}
rounds = {}
times = {}  # (kind, n, threads, round) -> ms, for the gains round by round
for f in glob.glob(os.path.join(out, "*_n*_t*_r*.json")):
    match = re.fullmatch(r"(step|product)_n(\d+)_t(\d+)_r(\d+)\.json", os.path.basename(f))
    if not match:
        continue
    kind, (n, t, r) = match.group(1), map(int, match.groups()[1:])
    if n not in this_run_sizes or r > repeats:  # a file of an earlier run in the same folder
        continue
    b = json.load(open(f))["benchmarks"][0]
    if kind == "step":
        rounds.setdefault((n, t), []).append(b)
    times[(kind, n, t, r)] = b["real_time"]
# The median round of each size and thread count (by step wall time) stands for it.
runs = {k: sorted(v, key=lambda b: b["real_time"])[len(v) // 2] for k, v in rounds.items()}
spread = {k: (min(b["real_time"] for b in v), max(b["real_time"] for b in v)) for k, v in rounds.items()}
sizes = sorted({n for n, _ in runs})
stage_keys = sorted({k for b in runs.values() for k in b if k.startswith("s_")})
print("%-6s %9s %8s %12s %12s %10s %12s %8s %6s %8s  %s" % ("L/n", "particles", "fluid", "step_ms(1t)", "cpu_ms(1t)",
                                                   "us/p-step", "step_ms(2t)", "speedup", "PPE_it", "B/part",
                                                   "stage shares at 1 thread"))
for n in sizes:
    one, two = runs[(n, 1)], runs[(n, 2)]
    t1, t2 = one["real_time"], two["real_time"]  # ms per step (Unit kMillisecond)
    total = sum(one[k] for k in stage_keys)
    shares = ", ".join("%s %.0f%%" % (k[2:], 100 * one[k] / total) for k in sorted(stage_keys, key=lambda k: -one[k]))
    print("L/%-4d %9d %8d %12.2f %12.2f %10.3f %12.2f %7.2fx %6.1f %8.0f  %s"
          % (n, one["particles"], one["fluid"], t1, one["cpu_time"], 1e3 * t1 / one["particles"], t2, t1 / t2,
             one["ppe_iterations"], one.get("peak_bytes_per_particle", 0.0), shares))
    print("       rounds: 1 thread %.2f .. %.2f ms, 2 threads %.2f .. %.2f ms (%d rounds)"
          % (spread[(n, 1)] + spread[(n, 2)] + (len(rounds[(n, 1)]),)))
for threads in (1, 2):
    N = np.array([runs[(n, threads)]["particles"] for n in sizes], float)
    t = np.array([runs[(n, threads)]["real_time"] for n in sizes], float)
    p, _ = np.polyfit(np.log(N), np.log(t), 1)
    print("%d thread(s): step wall time ~ N^%.3f over N = %.3g .. %.3g (least squares, %d sizes)"
          % (threads, p, N.min(), N.max(), len(sizes)))
    if threads == 1:
        # On one thread the process CPU time is the step's own work, less disturbed by other load on the machine.
        c = np.array([runs[(n, 1)]["cpu_time"] for n in sizes], float)
        print("1 thread:    step CPU time  ~ N^%.3f" % np.polyfit(np.log(N), np.log(c), 1)[0])
    if threads == 1:
        # The same fit for each stage: which part grows fastest.
        for k in stage_keys:
            s = np.array([runs[(n, 1)][k] for n in sizes], float)
            if np.all(s > 0):
                print("    %-22s ~ N^%.3f" % (k[2:], np.polyfit(np.log(N), np.log(s), 1)[0]))
parts = sorted({k for b in runs.values() for k in b if k.startswith("p_")})
if parts:
    print("parts of the stages at 1 thread, share of the step:")
    for n in sizes:
        one = runs[(n, 1)]
        total = sum(one[k] for k in stage_keys)
        print("    L/%-4d %s" % (n, ", ".join("%s %.0f%%" % (k[2:], 100 * one[k] / total) for k in parts)))
# Round by round, the step's gain beside the product's: the product runs in the process right after the step's, seconds
# apart, where the machine's state is most nearly the same. The summary is the median round.
print("second thread's gain t(1 thread) / t(2 threads), the step beside the PPE product alone (BM_PpeProduct)")
for n in sizes:
    done = sorted(r for (k, m, t, r) in times if k == "step" and m == n and t == 1
                  and all((kind, n, threads, r) in times for kind in ("step", "product") for threads in (1, 2)))
    if not done:
        continue
    gain = {kind: [times[(kind, n, 1, r)] / times[(kind, n, 2, r)] for r in done] for kind in ("step", "product")}
    share = [s / p for s, p in zip(gain["step"], gain["product"])]
    middle = sorted(range(len(done)), key=lambda k: share[k])[len(done) // 2]
    print("    L/%-4d by round: step %s; product %s; the step's gain %s of the product's"
          % (n, ", ".join("%.2fx" % g for g in gain["step"]), ", ".join("%.2fx" % g for g in gain["product"]),
             ", ".join("%.0f%%" % (100 * x) for x in share)))
    print("           product 1 / 2 threads in the median round: %.1f / %.1f us"
          % (1e3 * times[("product", n, 1, done[middle])], 1e3 * times[("product", n, 2, done[middle])]))
largest = sizes[-1]
print("2-thread speed-up at the largest size (%d particles): %.2fx"
      % (runs[(largest, 1)]["particles"], runs[(largest, 1)]["real_time"] / runs[(largest, 2)]["real_time"]))
PY
