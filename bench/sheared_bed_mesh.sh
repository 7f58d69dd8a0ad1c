#!/usr/bin/env bash
# Whether this OpenFOAM's VOF solvers run on a cell mesh whose cells follow the run-up's bed: four hex blocks (the
# floor before the toe, the 1/10 slope with sheared cells, the air over the pit, the pit below the crest), 5.6 degrees
# of non-orthogonality at most, against the same four blocks with the slope flattened (orthogonal). Each case is the
# scene's own (`mpsverify foam --case-only`) with this blockMeshDict in place of the staircase, run for at most
# RUN_SECONDS of wall time; prints per case the time reached, the last time step and the last Courant numbers.
# Usage: [RUN_SECONDS=20] bench/sheared_bed_mesh.sh [OUTDIR] [CELL]   (build first: scripts/setup.sh)
set -uo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/bench_sheared_bed_mesh}
cell=${2:-0.01}
seconds=${RUN_SECONDS:-20}
bin=build/app/mpsverify
[ -x "$bin" ] || { echo "no $bin: build it first (scripts/setup.sh)" >&2; exit 2; }
export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
mkdir -p "$out"

# blockMeshDict of the four blocks; crest height 0.03 m for the slope, 0 for the flattened variant.
write_blocks() {
  /usr/bin/python3 - "$1" "$cell" "$2" <<'PY'
import sys
path, h, crest = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
v = [(0, 0), (0.8, 0), (1.1, crest), (1.5, crest), (0, 0.4), (0.8, 0.4), (1.1, 0.4), (1.5, 0.4), (1.1, -0.2), (1.5, -0.2)]
n = len(v)
cells = lambda length: max(1, round(length / h))
ny = cells(0.4)
blocks = [((0, 1, 5, 4), cells(0.8), ny), ((1, 2, 6, 5), cells(0.3), ny), ((2, 3, 7, 6), cells(0.4), ny),
          ((8, 9, 3, 2), cells(0.4), cells(0.2 + crest))]
quad = lambda a, b: "(%d %d %d %d)" % (a, b, b + n, a + n)
walls = [(4, 0), (0, 1), (1, 2), (8, 2), (9, 8), (3, 9), (7, 3)]
top = [(5, 4), (6, 5), (7, 6)]
text = "FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }\nscale 1;\nvertices\n(\n"
text += "".join("(%g %g 0)\n" % p for p in v) + "".join("(%g %g %g)\n" % (p[0], p[1], h) for p in v) + ");\n"
text += "blocks\n(\n" + "".join("hex (%d %d %d %d %d %d %d %d) (%d %d 1) simpleGrading (1 1 1)\n"
                                % (a, b, c, d, a + n, b + n, c + n, d + n, nx, nyy) for (a, b, c, d), nx, nyy in blocks)
text += ");\nedges ();\nboundary\n(\n"
text += "walls { type wall; faces (" + " ".join(quad(a, b) for a, b in walls) + "); }\n"
text += "atmosphere { type patch; faces (" + " ".join(quad(a, b) for a, b in top) + "); }\n"
text += "frontAndBack { type empty; faces (" + " ".join(
    "(%d %d %d %d) (%d %d %d %d)" % (a, d, c, b, a + n, b + n, c + n, d + n) for (a, b, c, d), _, _ in blocks) + "); }\n"
text += ");\nmergePatchPairs ();\n"
open(path, "w").write(text)
PY
}

printf "%-22s %-14s %-16s %-14s %s\n" case non-orth_max reached_t last_dt last_Courant
for variant in sheared flat; do
  for solver in interIsoFoam interFoam; do
    d="$out/${variant}_$solver"
    "$bin" foam scenes/runup.toml --set column.height=0.05 --set foam.cell="$cell" --set foam.solver="$solver" \
      --case-only --force --quiet --out "$d" > /dev/null || { echo "case $d failed" >&2; exit 1; }
    write_blocks "$d/system/blockMeshDict" "$([ $variant = sheared ] && echo 0.03 || echo 0)"
    (
      cd "$d" || exit 1
      blockMesh > log.blockMesh 2>&1 && checkMesh > log.checkMesh 2>&1 &&
        topoSet -dict system/topoSetDict.zones > log.topoSet.zones 2>&1 && setFields > log.setFields 2>&1 ||
        { echo "$d: mesh stages failed (logs in $d)" >&2; exit 1; }
      timeout "$seconds" "$solver" > "log.$solver" 2>&1
      printf "%-22s %-14s %-16s %-14s %s\n" "${variant}_$solver" \
        "$(grep -o 'non-orthogonality Max: [0-9.e-]*' log.checkMesh | awk '{print $3}')" \
        "$(grep '^Time = ' "log.$solver" | tail -1 | awk '{print $3}')" \
        "$(grep '^deltaT = ' "log.$solver" | tail -1 | awk '{print $3}')" \
        "$(grep '^Courant Number' "log.$solver" | tail -1 | awk '{print $6}')"
    )
  done
done
