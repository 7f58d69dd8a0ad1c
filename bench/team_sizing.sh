#!/usr/bin/env bash
# How two builds size their OpenMP teams when the user sets nothing (no OMP_* variable): the L/40 dam break to
# T = 3 (t = 0.2588 s), each build in turn, REPEATS rounds, first with the machine otherwise idle, then beside one
# busy process (a single-threaded loop the script starts and stops). Prints per build and case the median wall time
# with its range and the mean team size the run reports (mean_team_threads; "-" where the build does not report it),
# and the ratio A / B. The two builds' series are compared byte for byte. Measure with nothing else running.
# Usage: [REPEATS=3] bench/team_sizing.sh BUILD_A BUILD_B [OUTDIR]
set -euo pipefail
cd "$(dirname "$0")/.."
default_out=out/bench_team_sizing
usage_lines=2,7
source bench/two_builds.sh
busy_pid=
stop_busy() { [ -z "$busy_pid" ] || kill "$busy_pid" 2> /dev/null || true; busy_pid=; }
trap stop_busy EXIT
for case_name in idle busy; do
  if [ $case_name = busy ]; then
    bash -c 'while :; do :; done' &
    busy_pid=$!
  fi
  for ((round = 1; round <= repeats; round++)); do
    for build in A B; do
      bin=$a
      [ $build = B ] && bin=$b
      env -u OMP_NUM_THREADS -u OMP_DYNAMIC "$bin" mps scenes/dam_break.toml --out "$out/${build}_${case_name}_r$round" \
        --force --quiet --set time.end=0.2588 > /dev/null
    done
  done
  stop_busy
done
echo "load after:  $(uptime)"
/usr/bin/python3 - "$out" "$repeats" <<'PY'
import filecmp, json, os, sys

out, repeats = sys.argv[1], int(sys.argv[2])
for case in ("idle", "busy"):
    median = {}
    for build in ("A", "B"):
        runs = sorted((json.load(open(os.path.join(out, "%s_%s_r%d" % (build, case, r), "run.json")))
                       for r in range(1, repeats + 1)), key=lambda run: run["wall_seconds"])
        run = runs[len(runs) // 2]
        median[build] = run["wall_seconds"]
        teams = ", ".join("%.2f" % r["mean_team_threads"] if "mean_team_threads" in r else "-" for r in runs)
        print("%s %s: median %.2f s (%.2f .. %.2f), %d steps, mean team threads %s" % (
            build, case, run["wall_seconds"], runs[0]["wall_seconds"], runs[-1]["wall_seconds"], run["steps"], teams))
    same = filecmp.cmp(os.path.join(out, "A_%s_r1" % case, "series.csv"),
                       os.path.join(out, "B_%s_r1" % case, "series.csv"), shallow=False)
    print("%s: A / B = %.2f; series.csv %s" % (case, median["A"] / median["B"], "byte-identical" if same else "differs"))
PY
