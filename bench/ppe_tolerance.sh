#!/usr/bin/env bash
# What the PPE's relative tolerance costs and what it moves, on one scene (default: the L/40 dam break to
# T = t sqrt(2g/L) = 3): for each tolerance of TOLS the run from the lattice and REPLICAS runs started 1e-6 l0 off it
# (mps.initial_jitter, seeds 1..REPLICAS), the tolerances alternating within each round so that a change of machine
# load hits them alike. Prints per tolerance the median wall time, CG iterations a solve and CG seconds, then every
# verdict quantity of the MPS run and of its comparison with the interFoam run FOAM_RUN (and, where the scene has an
# experiment's front, the signed mean arrival error): the run from the lattice, the replicas' mean, standard deviation
# and range, and the shift of the replica mean from the tightest tolerance's in units of the replicas' pooled standard
# deviation, which says whether the solver's iterative error is visible beside what a rerun moves. Measure with
# nothing else running on the machine.
# Usage: [TOLS="1e-10 1e-8 1e-6 1e-5 1e-4"] [REPLICAS=4] [THREADS=1] [SCENE=scenes/dam_break.toml] [END=0.2588]
#        [SETS="--set key=value ..."] bench/ppe_tolerance.sh FOAM_RUN [OUTDIR] [BUILDDIR]
#   FOAM_RUN: an interFoam run of the scene (`mpsverify foam SCENE --np 2 --out DIR`); END="" keeps the scene's end
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 1 ] || { sed -n 2,13p "$0" >&2; exit 2; }
foam=$1
out=${2:-out/bench_ppe_tolerance}
build=${3:-build}
bin=$build/app/mpsverify
[ -x "$bin" ] || { echo "no $bin: build mpsverify first" >&2; exit 2; }
[ -f "$foam/series.csv" ] || { echo "$foam: not an interFoam run (no series.csv)" >&2; exit 2; }
tols=${TOLS:-1e-10 1e-8 1e-6 1e-5 1e-4}
replicas=${REPLICAS:-4}
threads=${THREADS:-1}
scene=${SCENE:-scenes/dam_break.toml}
end=${END-0.2588}
[ -f "$scene" ] || { echo "$scene: no such scene" >&2; exit 2; }
end_set=()
[ -n "$end" ] && end_set=(--set "time.end=$end")
mkdir -p "$out"
echo "load before: $(uptime)"
for ((seed = 0; seed <= replicas; seed++)); do
  jitter=()
  [ "$seed" -gt 0 ] && jitter=(--set mps.initial_jitter=1e-6 --set "mps.jitter_seed=$seed")
  for tol in $tols; do
    dir="$out/tol${tol}_s${seed}"
    # shellcheck disable=SC2086
    OMP_DYNAMIC=false OMP_NUM_THREADS=$threads "$bin" mps "$scene" --out "$dir" --force --quiet \
      "${end_set[@]}" --set "mps.pressure.tolerance=$tol" "${jitter[@]}" ${SETS:-} > /dev/null
    # shellcheck disable=SC2086
    "$bin" compare --scene "$scene" "${end_set[@]}" ${SETS:-} --mps "$dir" --foam "$foam" --out "$dir/report" \
      --force > "$dir/compare.log" 2>&1 || true  # a failed verdict still writes metrics.json
  done
done
echo "load after:  $(uptime)"
/usr/bin/python3 - "$out" "$replicas" $tols <<'PY'
import json, os, statistics, sys

out, replicas, tols = sys.argv[1], int(sys.argv[2]), sys.argv[3:]


def read(tol, seed):
    """run.json and the verdict quantities {label: value} of one run."""
    d = os.path.join(out, "tol%s_s%d" % (tol, seed))
    run = json.load(open(d + "/run.json"))
    report = json.load(open(d + "/report/metrics.json"))
    values = {}
    arrival = (report.get("front_arrival") or {}).get("mps")  # against the scene's experiment, where it has one
    if arrival:
        values["arrival dT vs experiment (signed mean)"] = arrival["mean"]
    for m in report["metrics"]:
        if m["code"].startswith("mps") and isinstance(m.get("value"), (int, float)):
            values[" ".join(x for x in (m["name"], m["code"], m.get("probe", "")) if x)] = m["value"]
    return run, values


runs = {tol: [read(tol, s) for s in range(replicas + 1)] for tol in tols}
print("tolerance  wall[s]  CG it/solve  CG[s]   (medians and means over the %d runs)" % (replicas + 1))
walls = {}
for tol in tols:
    walls[tol] = statistics.median(r["wall_seconds"] for r, _ in runs[tol])
    print("%-9s %8.2f %12.1f %6.2f" % (tol, walls[tol], statistics.mean(r["ppe"]["mean_iterations"] for r, _ in runs[tol]),
                                       statistics.median(r["stage_seconds"].get("pressure.ppe_cg", 0.0) for r, _ in runs[tol])))
print("wall time relative to tolerance %s: %s" % (tols[0], ", ".join("%s %.2fx" % (t, walls[tols[0]] / walls[t]) for t in tols)))
labels = [k for k in runs[tols[0]][0][1] if all(k in v for tol in tols for _, v in runs[tol])]
for label in labels:
    print("\n%s: tolerance, the lattice run, then %d replicas: mean (sd; range), shift / pooled sd" % (label, replicas))
    ref = [v[label] for _, v in runs[tols[0]][1:]]
    for tol in tols:
        lattice = runs[tol][0][1][label]
        line = "  %-9s %+.6g" % (tol, lattice)
        if replicas > 1:
            vals = [v[label] for _, v in runs[tol][1:]]
            mean, sd = statistics.mean(vals), statistics.stdev(vals)
            pooled = (0.5 * (sd ** 2 + statistics.stdev(ref) ** 2)) ** 0.5
            shift = (mean - statistics.mean(ref)) / pooled if pooled > 0 else float("nan")
            line += "  |  %+.6g (%.3g; %+.6g .. %+.6g)  %+.1f" % (mean, sd, min(vals), max(vals), shift)
        print(line)
PY
