#!/usr/bin/env bash
# Two builds of mpsverify on the L/40 dam break to T = t sqrt(2g/L) = 3 (t = 0.2588 s), in one run: for each of
# REPEATS rounds and each thread count (1 and 2), build A then build B, so that a change of machine load hits both.
# Prints per build and thread count the median wall time with its range, steps, the MPS stage times of the median
# run, the front arrival error against Martin & Moyce, whether the two builds' series.csv are byte-identical, and
# the ratio A / B of the medians. Measure with nothing else running on the machine.
# Usage: [REPEATS=3] [SETS="--set key=value ..."] bench/builds_side_by_side.sh BUILD_A BUILD_B [OUTDIR]
#   BUILD_x: a build directory (its app/mpsverify is run), e.g. a build of the commit before a change.
set -euo pipefail
cd "$(dirname "$0")/.."
default_out=out/bench_builds
usage_lines=2,8
source bench/two_builds.sh
for ((round = 1; round <= repeats; round++)); do
  for threads in 1 2; do
    for build in A B; do
      bin=$a
      [ $build = B ] && bin=$b
      dir="$out/${build}_t${threads}_r${round}"
      # shellcheck disable=SC2086
      OMP_DYNAMIC=false OMP_NUM_THREADS=$threads "$bin" mps scenes/dam_break.toml --out "$dir" --force --quiet \
        --set time.end=0.2588 ${SETS:-} > /dev/null
      "$bin" metrics --scene scenes/dam_break.toml --run "$dir" > "$dir/metrics.json"
    done
  done
done
echo "load after:  $(uptime)"
/usr/bin/python3 - "$out" "$repeats" <<'PY'
import filecmp, json, os, sys

out, repeats = sys.argv[1], int(sys.argv[2])
median = {}
for threads in (1, 2):
    for build in ("A", "B"):
        dirs = [os.path.join(out, "%s_t%d_r%d" % (build, threads, r)) for r in range(1, repeats + 1)]
        runs = sorted(((json.load(open(d + "/run.json")), d) for d in dirs), key=lambda x: x[0]["wall_seconds"])
        run, d = runs[len(runs) // 2]
        median[(build, threads)] = run["wall_seconds"]
        fa = json.load(open(d + "/metrics.json"))["front_arrival"]
        st = run["stage_seconds"]
        stages = ", ".join("%s %.2f" % (k, v) for k, v in sorted(st.items(), key=lambda kv: -kv[1]) if v >= 0.05)
        print("%s %d thread(s): median %.2f s (%.2f .. %.2f), %d steps, %d particles, PPE %.1f iterations, "
              "%s multigrid builds; front mean dT %+.4f rms %.4f" % (build, threads, run["wall_seconds"],
              runs[0][0]["wall_seconds"], runs[-1][0]["wall_seconds"], run["steps"], run["elements"],
              run["ppe"]["mean_iterations"], run["ppe"].get("preconditioner_builds", "-"), fa["mean"], fa["rms"]))
        print("    stages [s]: %s" % stages)
    same = filecmp.cmp(os.path.join(out, "A_t%d_r1" % threads, "series.csv"),
                       os.path.join(out, "B_t%d_r1" % threads, "series.csv"), shallow=False)
    print("%d thread(s): A / B = %.2f; series.csv %s" % (threads, median[("A", threads)] / median[("B", threads)],
                                                          "byte-identical" if same else "differs"))
PY
