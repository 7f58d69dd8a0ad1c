# The opening of the benchmarks that run two builds of mpsverify side by side (bench/builds_side_by_side.sh,
# bench/team_sizing.sh), sourced by both: sets a and b (the two binaries), out and repeats from the script's
# arguments BUILD_A BUILD_B [OUTDIR] and REPEATS, checks both binaries exist and prints their versions and the load.
# The caller sets default_out and usage_lines (the sed range of its own usage comment) first.
[ $# -ge 2 ] || { sed -n "${usage_lines}p" "$0" >&2; exit 2; }
a=$1/app/mpsverify
b=$2/app/mpsverify
out=${3:-$default_out}
for bin in "$a" "$b"; do [ -x "$bin" ] || { echo "no $bin: build it first" >&2; exit 2; }; done
repeats=${REPEATS:-3}
mkdir -p "$out"
echo "A: $a ($("$a" --version))"
echo "B: $b ($("$b" --version))"
echo "load before: $(uptime)"
