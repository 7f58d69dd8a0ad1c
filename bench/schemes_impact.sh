#!/usr/bin/env bash
# The MPS schemes on wall pressure: every scheme of bench/schemes.sh on Buchner's impact dam break
# (scenes/dam_break_impact.toml) at one l0, all in this run, against the experiment and one interFoam run. For
# each scheme, sensor P1: the plateau mean's relative error, the RMS of filtered P against the experiment over the
# window, the raw signal's noise (RMS of raw minus filtered), the filtered peak, the first impact's |dT|, the RMS
# against interFoam, and the wall time (with its ratio to the standard scheme's).
# Usage: bench/schemes_impact.sh [OUTDIR] [THREADS] [L0] [FOAM_CELL]   (build first: scripts/setup.sh)
#   defaults: out/bench_schemes_impact, nproc, H/40 = 0.015 m, 30 mm cells; ONLY="standard NAME ..." runs those variants;
#   SETS="--set key=value ..." is added to every MPS run (e.g. a replica: --set mps.initial_jitter=1e-6 --set mps.jitter_seed=1)
set -uo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/bench_schemes_impact}
threads=${2:-$(nproc)}
l0=${3:-0.015}
cell=${4:-0.03}
bin=build/app/mpsverify
scene=scenes/dam_break_impact.toml
foam_args=(--np 2)
read -ra mps_args <<< "${SETS:-}"
compare_args=(--snapshots 0)
source bench/scheme_variants.sh

# One row per variant: name, its numbers or how it stopped, and the wall-time ratio to the standard.
report_row() {
  /usr/bin/python3 - "$1" "$2" "$3" <<'PY'
import sys
sys.path.insert(0, "bench")
from scheme_row import load
d, name, base = sys.argv[1], sys.argv[2], sys.argv[3]
run, metrics, ratio, status = load(d, base)
def value(metric, code="mps", probe="P1"):
    for m in metrics:
        if m.get("name") == metric and m.get("code") == code and m.get("probe") == probe:
            v = m.get("value")
            return float("nan") if v is None else v
    return float("nan")
if status != "completed":
    print("%-16s %8.2f %7d %s: %s%s" % (name, run["wall_seconds"], run["steps"], status,
          run.get("failure", "")[:100], ratio))
    sys.exit(0)
print("%-16s %8.2f %7d %8.1f%% %8.3f %8.3f %7.3f %8.3f %8.3f  %s%s" % (name, run["wall_seconds"], run["steps"],
      100 * value("pressure_plateau_relative"), value("pressure_rms"), value("pressure_noise"),
      value("pressure_peak"), value("pressure_impact_time"), value("pressure_rms_between", "mps vs interFoam"),
      status, ratio))
PY
}

printf "%-16s %8s %7s %9s %8s %8s %7s %8s %8s  %s\n" scheme wall_s steps plateau rms_exp noise peak "|dT_imp|" rms_foam status
run_scheme_variants
