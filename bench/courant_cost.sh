#!/usr/bin/env bash
# What the time step's Courant number costs and buys on the L/40 dam break to T = 3 (t = 0.2588 s): the scene as
# it is at each Courant number, on 1 and 2 threads, REPEATS alternating rounds, and one comparison per Courant number
# against one interFoam run (40 cells per L) and Martin & Moyce. Prints per Courant number the steps, the median wall
# time on each thread count with its range and its ratio to the first Courant number's, and the front's error: mean
# and RMS dT against Martin & Moyce, RMS and max relative front_x difference to interFoam. The series of 1 and 2
# threads are compared byte for byte. Measure with nothing else running.
# Usage: [REPEATS=3] [COURANTS="0.2 0.25 0.3"] bench/courant_cost.sh [OUTDIR]   (build first: scripts/setup.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/bench_courant_cost}
repeats=${REPEATS:-3}
courants=${COURANTS:-0.2 0.25 0.3}
bin=build/app/mpsverify
scene=scenes/dam_break.toml
[ -x "$bin" ] || { echo "no $bin: build it first (scripts/setup.sh)" >&2; exit 2; }
mkdir -p "$out"
if [ ! -f "$out/foam/run.json" ]; then
  "$bin" foam "$scene" --out "$out/foam" --force --quiet > "$out/foam.log" 2>&1 ||
    { echo "interFoam run failed: $out/foam.log" >&2; exit 1; }
fi
echo "load before: $(uptime)"
for ((round = 1; round <= repeats; round++)); do
  for c in $courants; do
    for threads in 1 2; do
      OMP_DYNAMIC=false OMP_NUM_THREADS=$threads "$bin" mps "$scene" --out "$out/c${c}_t${threads}_r$round" --force \
        --quiet --set time.end=0.2588 --set mps.courant="$c" > /dev/null
    done
  done
done
echo "load after:  $(uptime)"
for c in $courants; do
  "$bin" compare --scene "$scene" --mps "$out/c${c}_t1_r1" --foam "$out/foam" \
    --out "$out/c${c}.compare" --force --snapshots 0 > "$out/c${c}.compare.log" 2>&1
done
/usr/bin/python3 - "$out" "$repeats" $courants <<'PY'
import filecmp, json, os, sys

out, repeats, courants = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
print("%-8s %6s %22s %6s %22s %6s %9s %8s %9s %9s  %s" % ("courant", "steps", "1 thread [s]", "ratio", "2 threads [s]",
      "ratio", "mean dT", "RMS dT", "front RMS", "front max", "series 1 vs 2 threads"))
base = {}
for c in courants:
    cells = []
    for threads in (1, 2):
        runs = sorted((json.load(open(os.path.join(out, "c%s_t%d_r%d" % (c, threads, r), "run.json")))
                       for r in range(1, repeats + 1)), key=lambda run: run["wall_seconds"])
        median = runs[len(runs) // 2]["wall_seconds"]
        base.setdefault(threads, median)
        cells.append("%6.2f (%5.2f .. %5.2f)" % (median, runs[0]["wall_seconds"], runs[-1]["wall_seconds"]))
        cells.append("%6.2f" % (median / base[threads]))
        steps = runs[0]["steps"]
    metrics = json.load(open(os.path.join(out, "c%s.compare" % c, "metrics.json")))["metrics"]
    def value(name, code=None):
        return next((m["value"] for m in metrics if m["name"] == name and (code is None or m["code"] == code)),
                    float("nan"))
    same = filecmp.cmp(os.path.join(out, "c%s_t1_r1" % c, "series.csv"), os.path.join(out, "c%s_t2_r1" % c,
                       "series.csv"), shallow=False)
    print("%-8s %6d %s %s %s %s %9.4f %8.4f %8.2f%% %8.2f%%  %s" % (
        c, steps, *cells, value("front_arrival_mean", "mps"), value("front_arrival_rms", "mps"),
        100 * value("front_rms_relative"), 100 * value("front_max_relative"), "byte-identical" if same else "differ"))
PY
