#!/usr/bin/env bash
# Where a second thread gains and where it does not: runs one command on 1 and then 2 threads with
# bench/omp_region_times.c preloaded, and prints each OpenMP parallel region's total time on both, its speed-up, its
# median call on both and that call's speed-up (without the first calls' start-up) and its function (named by
# addr2line), then the time outside all regions (one thread working, the others waiting).
# Time it with nothing else running. Raw reports go to OUTDIR.
# Usage: bench/region_times.sh OUTDIR BINARY [ARGS...]
#   e.g. bench/region_times.sh out/regions build/app/mpsverify mps scenes/dam_break.toml --set mps.l0=0.00247
#        --set time.end=0.3 --out out/regions/run --force
set -euo pipefail
[ $# -ge 2 ] || { sed -n '2,9p' "$0" >&2; exit 2; }
out=$1
shift
binary=$1
[ -x "$binary" ] || { echo "no executable $binary" >&2; exit 2; }
mkdir -p "$out"
here=$(cd "$(dirname "$0")" && pwd)
cc -O2 -shared -fPIC -o "$out/omp_region_times.so" "$here/omp_region_times.c" -ldl
echo "load before: $(uptime)"
for threads in 1 2; do
  if ! OMP_DYNAMIC=false OMP_NUM_THREADS=$threads LD_PRELOAD="$out/omp_region_times.so" "$@" \
    > "$out/stdout_t$threads.txt" 2> "$out/regions_t$threads.txt"; then
    echo "the command failed on $threads thread(s): see $out/regions_t$threads.txt" >&2
    exit 1
  fi
  grep -q '^REGIONS total' "$out/regions_t$threads.txt" ||
    { echo "no report from the run on $threads thread(s) (did it exit without atexit?)" >&2; exit 1; }
done
echo "load after:  $(uptime)"
/usr/bin/python3 - "$out" "$binary" <<'PY'
import re, subprocess, sys
out, binary = sys.argv[1], sys.argv[2]
def load(threads):
    text = open("%s/regions_t%d.txt" % (out, threads)).read()
    total, inside, outside = map(float, re.search(r"REGIONS total (\S+) inside (\S+) outside (\S+)", text).groups())
    regions = {}
    for seconds, calls, median, offset, _ in re.findall(r"REGION (\S+) (\d+) (\S+) (0x[0-9a-f]+) (.*)", text):
        regions[offset] = (float(seconds), int(calls), float(median))
    return total, outside, regions
t1, o1, r1 = load(1)
t2, o2, r2 = load(2)
offsets = sorted(r1, key=lambda k: -r1[k][0])
names = subprocess.run(["addr2line", "-f", "-C", "-e", binary] + offsets, capture_output=True, text=True).stdout.split("\n")[0::2]
def short(name):  # the function's name without its parameters and the clone suffix
    name = re.sub(r" \[clone [^]]*\]$", "", name.strip())
    name = re.sub(r" const$", "", name)
    if name.endswith(")"):
        depth = 0
        for k in range(len(name) - 1, -1, -1):
            depth += {")": 1, "(": -1}.get(name[k], 0)
            if depth == 0:
                return name[:k]
    return name
# The median call's gain leaves out the first calls, which start the team and grow the program's buffers.
print("%10s %10s %7s %8s %13s %13s %7s  %s" % ("1 thread s", "2 threads", "gain", "calls", "median 1 [us]",
                                                "median 2 [us]", "gain", "region (outlined function)"))
for offset, name in zip(offsets, names):
    s1, calls, m1 = r1[offset]
    s2, _, m2 = r2.get(offset, (0.0, 0, 0.0))
    if s1 < 0.001 * t1:
        continue
    print("%10.3f %10.3f %6.2fx %8d %13.1f %13.1f %6.2fx  %s"
          % (s1, s2, s1 / s2 if s2 > 0 else float("nan"), calls, 1e6 * m1, 1e6 * m2,
             m1 / m2 if m2 > 0 else float("nan"), short(name)))
print("%10.3f %10.3f %6.2fx %8s %13s %13s %7s  outside every region"
      % (o1, o2, o1 / o2 if o2 > 0 else float("nan"), "", "", "", ""))
print("%10.3f %10.3f %6.2fx %8s %13s %13s %7s  the whole command" % (t1, t2, t1 / t2, "", "", "", ""))
PY
