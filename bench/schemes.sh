#!/usr/bin/env bash
# The improved MPS schemes beside the standard one on the dam break at one l0, all in this run: for each
# scheme its wall time (and the ratio to the standard scheme's), steps, PPE iterations, arrival-time error
# against Martin & Moyce, and the front_x difference to one interFoam run (RMS and max relative, T in [0, 3]).
# A scheme that diverges is reported as such with the solver's diagnosis.
# Usage: bench/schemes.sh [OUTDIR] [THREADS] [L0] [FOAM_CELL]   (build first: scripts/setup.sh)
#   defaults: out/bench_schemes, nproc, L/40 = 0.00365 m, 40 cells per L; ONLY="standard NAME ..." runs those variants
set -uo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/bench_schemes}
threads=${2:-$(nproc)}
l0=${3:-0.00365}
cell=${4:-0.00365}
bin=build/app/mpsverify
scene=scenes/dam_break.toml
foam_args=()
mps_args=(--set time.end=0.2588)
compare_args=(--set mps.l0="$l0")
source bench/scheme_variants.sh

# One row per variant: name, its numbers or how it stopped, and the wall-time ratio to the standard.
report_row() {
  /usr/bin/python3 - "$1" "$2" "$3" <<'PY'
import sys
sys.path.insert(0, "bench")
from scheme_row import load
d, name, base = sys.argv[1], sys.argv[2], sys.argv[3]
run, metrics, ratio, status = load(d, base)
def value(metric, code=None):
    for m in metrics:
        if m.get("name") == metric and (code is None or m.get("code") == code):
            return m.get("value")
    return float("nan")
if status != "completed":  # the metrics of a stopped run cover only its first moments: not shown
    print("%-16s %8.2f %7d %8.1f %8s %8s %9s %9s  %s: %s%s" % (name, run["wall_seconds"], run["steps"],
          run["ppe"]["mean_iterations"], "-", "-", "-", "-", status, run.get("failure", "")[:100], ratio))
    sys.exit(0)
print("%-16s %8.2f %7d %8.1f %8.3f %8.3f %8.2f%% %8.2f%%  %s%s" % (name, run["wall_seconds"], run["steps"],
      run["ppe"]["mean_iterations"], value("front_arrival_mean", "mps"), value("front_arrival_rms", "mps"),
      100 * value("front_rms_relative"), 100 * value("front_max_relative"), status, ratio))
PY
}

printf "%-16s %8s %7s %8s %8s %8s %9s %9s  %s\n" scheme wall_s steps ppe_it "mean|dT|" rms_dT front_rms front_max status
run_scheme_variants
