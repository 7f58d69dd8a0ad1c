#!/usr/bin/env bash
# What the PPE's relative tolerance costs and what it moves, on the L/40 dam break to T = t sqrt(2g/L) = 3: for each
# tolerance of TOLS the run from the lattice and REPLICAS runs started 1e-6 l0 off it (mps.initial_jitter, seeds
# 1..REPLICAS), the tolerances alternating within each round so that a change of machine load hits them alike.
# Prints per tolerance the median wall time, CG iterations a solve and CG seconds, and the front's verdicts (mean
# arrival error against Martin & Moyce, RMS difference against the interFoam run FOAM_RUN): the run from the lattice,
# then the replicas' mean, standard deviation and range. The shift of a tolerance's replica mean from the tightest
# tolerance's, in units of the replicas' standard deviation, says whether the solver's iterative error is visible
# beside what a rerun moves. Measure with nothing else running on the machine.
# Usage: [TOLS="1e-10 1e-8 1e-6 1e-5 1e-4"] [REPLICAS=4] [THREADS=1] [SETS="--set key=value ..."]
#        bench/ppe_tolerance.sh FOAM_RUN [OUTDIR] [BUILDDIR]
#   FOAM_RUN: an interFoam run of the scene at 40 cells per L (`mpsverify foam scenes/dam_break.toml --np 2 --out DIR`)
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 1 ] || { sed -n 2,12p "$0" >&2; exit 2; }
foam=$1
out=${2:-out/bench_ppe_tolerance}
build=${3:-build}
bin=$build/app/mpsverify
[ -x "$bin" ] || { echo "no $bin: build mpsverify first" >&2; exit 2; }
[ -f "$foam/series.csv" ] || { echo "$foam: not an interFoam run (no series.csv)" >&2; exit 2; }
tols=${TOLS:-1e-10 1e-8 1e-6 1e-5 1e-4}
replicas=${REPLICAS:-4}
threads=${THREADS:-1}
scene=scenes/dam_break.toml
end=0.2588
mkdir -p "$out"
echo "load before: $(uptime)"
for ((seed = 0; seed <= replicas; seed++)); do
  jitter=()
  [ "$seed" -gt 0 ] && jitter=(--set mps.initial_jitter=1e-6 --set "mps.jitter_seed=$seed")
  for tol in $tols; do
    dir="$out/tol${tol}_s${seed}"
    # shellcheck disable=SC2086
    OMP_DYNAMIC=false OMP_NUM_THREADS=$threads "$bin" mps "$scene" --out "$dir" --force --quiet \
      --set time.end=$end --set "mps.pressure.tolerance=$tol" "${jitter[@]}" ${SETS:-} > /dev/null
    "$bin" metrics --scene "$scene" --run "$dir" > "$dir/metrics.json"
    "$bin" compare --scene "$scene" --set time.end=$end --mps "$dir" --foam "$foam" --out "$dir/report" \
      --force > "$dir/compare.log" 2>&1 || true  # a failed verdict still writes metrics.json
  done
done
echo "load after:  $(uptime)"
/usr/bin/python3 - "$out" "$replicas" $tols <<'PY'
import json, os, statistics, sys

out, replicas, tols = sys.argv[1], int(sys.argv[2]), sys.argv[3:]


def read(tol, seed):
    d = os.path.join(out, "tol%s_s%d" % (tol, seed))
    run = json.load(open(d + "/run.json"))
    arrival = json.load(open(d + "/metrics.json"))["front_arrival"]["mean"]
    rms = next(m["value"] for m in json.load(open(d + "/report/metrics.json"))["metrics"]
               if m["name"] == "front_rms_relative")
    return run, arrival, 100.0 * rms


def spread(values):
    sd = statistics.stdev(values) if len(values) > 1 else 0.0
    return statistics.mean(values), sd, min(values), max(values)


rows = {}
for tol in tols:
    runs = [read(tol, s) for s in range(replicas + 1)]
    walls = sorted(r[0]["wall_seconds"] for r in runs)
    rows[tol] = {
        "wall": walls[len(walls) // 2],
        "iterations": statistics.mean(r[0]["ppe"]["mean_iterations"] for r in runs),
        "cg": statistics.median(r[0]["stage_seconds"].get("pressure.ppe_cg", 0.0) for r in runs),
        "lattice": runs[0][1:],
        "dT": spread([r[1] for r in runs[1:]]) if replicas else None,
        "rms": spread([r[2] for r in runs[1:]]) if replicas else None,
    }
ref = rows[tols[0]]
print("tolerance  wall[s]  CG it/solve  CG[s]  | from the lattice: mean dT  front RMS vs interFoam [%%] | "
      "%d replicas: mean dT (sd; range), shift/sd  front RMS [%%] (sd; range), shift/sd" % replicas)
for tol in tols:
    r = rows[tol]
    line = "%-9s %8.2f %12.1f %6.2f  | %+.4f  %.3f" % (tol, r["wall"], r["iterations"], r["cg"], *r["lattice"])
    if replicas > 1:
        for key, fmt in (("dT", "%+.4f (%.4f; %+.4f..%+.4f)"), ("rms", "%.3f (%.3f; %.3f..%.3f)")):
            mean, sd, lo, hi = r[key]
            sd_pooled = (0.5 * (sd ** 2 + ref[key][1] ** 2)) ** 0.5
            shift = (mean - ref[key][0]) / sd_pooled if sd_pooled > 0 else float("nan")
            line += "  | " + fmt % (mean, sd, lo, hi) + "  %+.1f" % shift
    print(line)
print("wall time relative to tolerance %s: %s" % (tols[0], ", ".join(
    "%s %.2fx" % (t, rows[tols[0]]["wall"] / rows[t]["wall"]) for t in tols)))
PY
