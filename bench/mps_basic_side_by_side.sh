#!/usr/bin/env bash
# This project's MPS and MPS-Basic (github.com/MPS-Basic/MPS-Basic: C++/Eigen, BiCGSTAB) on one dam break in one
# run: the column of scenes/dam_break.toml (L = 0.146 m, 2L high, tank 4L x 4L, no lid) at spacing L/40 to
# T = t sqrt(2g/L) = 3 (t = 0.2588 s), on 1 and 2 threads, REPEATS rounds with the codes alternating so that a
# change of machine load hits both. MPS-Basic keeps its own dam-break settings (input/dambreak/settings.yml) but
# for the geometry (fluid particles at (i + 1/2) l0, 2 wall and 2 dummy layers as its generator makes them), the
# spacing, the end time, a fixed step DT (its step is fixed; 3.0e-4 s breaks its own Courant limit of 0.3) and
# an output every 0.02 s, as often as this project writes a snapshot. Its front is measured with this suite's
# definitions (`mpsverify measure`) on one more run that writes every 0.0025 s (the scene's series interval), and
# both fronts against Martin & Moyce with `mpsverify metrics`. Measure with nothing else running on the machine.
# Usage: MPS_BASIC_SRC=DIR ARGPARSE_INCLUDE=DIR [REPEATS=3] [DT=2.0e-4] [SETS="--set key=value ..."]
#        bench/mps_basic_side_by_side.sh [BUILD] [OUTDIR]
#   MPS_BASIC_SRC: a checkout of MPS-Basic. ARGPARSE_INCLUDE: the include/ folder of p-ranav/argparse (v3.0), which
#   its CMake would fetch from the network; it is built here with g++ -O3 -fopenmp against Debian's Eigen, yaml-cpp
#   and fast-cpp-csv-parser (apt-get install libeigen3-dev libyaml-cpp-dev libfccp-dev). BUILD: this project's
#   build directory (default build). SETS: overrides of this project's scene for its runs, e.g. a larger Courant
#   number (the front error of both codes is printed, so that the comparison stays at equal or better accuracy).
set -euo pipefail
cd "$(dirname "$0")/.."
src=${MPS_BASIC_SRC:?set MPS_BASIC_SRC to a checkout of MPS-Basic}
argparse=${ARGPARSE_INCLUDE:?set ARGPARSE_INCLUDE to the include/ folder of p-ranav/argparse}
ours=${1:-build}/app/mpsverify
out=${2:-out/bench_mps_basic}
repeats=${REPEATS:-3}
dt=${DT:-2.0e-4}
[ -x "$ours" ] || { echo "no $ours: build the project first" >&2; exit 2; }
[ -f "$src/src/mps.cpp" ] || { echo "$src/src/mps.cpp missing: MPS_BASIC_SRC is not an MPS-Basic checkout" >&2; exit 2; }
mkdir -p "$out"
out=$(cd "$out" && pwd)

# MPS-Basic's executable: the sources its CMakeLists.txt lists for the target "mps".
basic=$out/mps-basic
if [ ! -x "$basic" ]; then
  sources=$(sed -n '/^add_executable(${PROJECT_NAME}$/,/^)/p' "$src/CMakeLists.txt" | grep -E '^\s*src/.*\.cpp' | tr -d ' ')
  (cd "$src" && g++ -std=c++17 -O3 -DNDEBUG -fopenmp -I/usr/include/eigen3 -I"$argparse" -I/usr/include/libfccp \
    $sources -lyaml-cpp -o "$basic")
fi
ldd "$basic" | grep libgomp > /dev/null || { echo "$basic does not link OpenMP: its timings would be serial" >&2; exit 1; }

# Its input: the particles (prof format: time, count, then type x y z u v w per particle; 1 fluid, 2 wall,
# 3 dummy wall) and its settings with the values named above.
/usr/bin/python3 - "$src/input/dambreak/settings.yml" "$out" "$dt" <<'PY'
import re, sys
settings, out, dt = sys.argv[1], sys.argv[2], float(sys.argv[3])
L = 0.146
l0, width, height, tank = L / 40, L, 2 * L, 4 * L
n_tank = round(tank / l0)
rows = []
for ix in range(-4, n_tank + 4):
    for iy in range(-4, n_tank):
        x, y = (ix + 0.5) * l0, (iy + 0.5) * l0
        inside = 0 <= ix < n_tank and iy >= 0
        if inside:
            if x < width and y < height:
                rows.append((1, x, y))
            continue
        depth = max(-ix if ix < 0 else 0, ix - n_tank + 1 if ix >= n_tank else 0, -iy if iy < 0 else 0)
        rows.append((2 if depth <= 2 else 3, x, y))
with open(out + "/input.prof", "w") as f:
    f.write("0\n%d\n" % len(rows))
    for t, x, y in rows:
        f.write("%d %.10g %.10g 0 0 0 0\n" % (t, x, y))
text = open(settings).read()
def put(key, value):
    global text
    text, n = re.subn(r"(?m)^%s:.*$" % re.escape(key), "%s: %s" % (key, value), text)
    assert n == 1, key
put("particleDistance", repr(l0))
put("dt", repr(dt))
put("endTime", "0.2588")
put("domainMin", "[%r, %r, 0.0]" % (-5 * l0, -5 * l0))
put("domainMax", "[%r, %r, 0.0]" % (tank + 5 * l0, 2 * tank))
put("particlesPath", out + "/input.prof")
for name, period in (("timed", "0.02"), ("front", "0.0025")):
    text_run = re.sub(r"(?m)^outputPeriod:.*$", "outputPeriod: " + period, text)
    open("%s/settings_%s.yml" % (out, name), "w").write(text_run)
print("MPS-Basic input: %d particles (%d fluid), l0 = %.5g m, dt = %g s" %
      (len(rows), sum(1 for r in rows if r[0] == 1), l0, dt))
PY

timed() {  # command... -> prints its wall seconds (the process from start to exit, for both codes alike)
  local start end
  start=$(date +%s.%N)
  "$@"
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN { printf "%.3f\n", b - a }'
}
run_basic() {  # threads, settings, output directory
  rm -rf "$3" && mkdir -p "$3"
  OMP_DYNAMIC=false OMP_NUM_THREADS=$1 "$basic" -s "$2" -o "$3" > "$3.log" 2>&1
}
run_ours() {  # threads, output directory
  OMP_DYNAMIC=false OMP_NUM_THREADS=$1 "$ours" mps scenes/dam_break.toml --out "$2" --force --quiet \
    --set time.end=0.2588 ${SETS:-} > /dev/null
}

echo "this project: $ours ($("$ours" --version)); MPS-Basic: $basic ($(git -C "$src" rev-parse --short HEAD 2>/dev/null || echo 'not a git checkout'))"
echo "this project's scene overrides (SETS): ${SETS:-none}"
echo "load before: $(uptime)"
for ((round = 1; round <= repeats; round++)); do
  for threads in 1 2; do
    timed run_basic "$threads" "$out/settings_timed.yml" "$out/basic_t${threads}_r${round}" \
      > "$out/basic_t${threads}_r${round}.wall"
    timed run_ours "$threads" "$out/ours_t${threads}_r${round}" > "$out/ours_t${threads}_r${round}.wall"
  done
done
echo "load after:  $(uptime)"

# The front: MPS-Basic's particles every 0.0025 s through this suite's definitions, then both against Martin & Moyce.
run_basic 1 "$out/settings_front.yml" "$out/basic_front"
/usr/bin/python3 - "$out/basic_front/prof" "$out/basic_front_particles.csv" <<'PY'
import glob, sys
with open(sys.argv[2], "w") as f:
    f.write("t,x,y\n")
    for name in sorted(glob.glob(sys.argv[1] + "/output_*.prof")):
        lines = open(name).read().split("\n")
        t = float(lines[0])
        for line in lines[2:]:
            p = line.split()
            if len(p) >= 3 and p[0] == "1":
                f.write("%.9g,%s,%s\n" % (t, p[1], p[2]))
PY
"$ours" measure scenes/dam_break.toml --particles "$out/basic_front_particles.csv" --l0 0.00365 \
  --code MPS-Basic --out "$out/basic_front_run" --force > /dev/null
"$ours" metrics --scene scenes/dam_break.toml --run "$out/basic_front_run" > "$out/basic_front_metrics.json"
"$ours" metrics --scene scenes/dam_break.toml --run "$out/ours_t1_r1" > "$out/ours_metrics.json"

/usr/bin/python3 - "$out" "$repeats" <<'PY'
import json, re, statistics, sys
out, repeats = sys.argv[1], int(sys.argv[2])
def basic_steps(log):
    steps = [int(m.group(1)) for m in re.finditer(r"(?m)^(\d+): dt=", open(log).read())]
    return max(steps) if steps else None
ours_fa = json.load(open(out + "/ours_metrics.json"))["front_arrival"]
basic_fa = json.load(open(out + "/basic_front_metrics.json"))["front_arrival"]
run = json.load(open(out + "/ours_t1_r1/run.json"))
print("front against Martin & Moyce (T in [0, 3]): this project mean dT %+.4f rms %.4f (%d particles, %d steps); "
      "MPS-Basic mean dT %+.4f rms %.4f (%s steps)" % (ours_fa["mean"], ours_fa["rms"], run["elements"], run["steps"],
      basic_fa["mean"], basic_fa["rms"], basic_steps(out + "/basic_t1_r1.log")))
for threads in (1, 2):
    basic = [float(open("%s/basic_t%d_r%d.wall" % (out, threads, r)).read()) for r in range(1, repeats + 1)]
    ours = [float(open("%s/ours_t%d_r%d.wall" % (out, threads, r)).read()) for r in range(1, repeats + 1)]
    mb, mo = statistics.median(basic), statistics.median(ours)
    print("%d thread(s): MPS-Basic median %.2f s (%.2f .. %.2f), this project median %.2f s (%.2f .. %.2f): "
          "ratio %.2f (pairwise %s)" % (threads, mb, min(basic), max(basic), mo, min(ours), max(ours), mb / mo,
          ", ".join("%.2f" % (b / o) for b, o in zip(basic, ours))))
PY
