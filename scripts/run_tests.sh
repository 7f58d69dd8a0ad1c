#!/usr/bin/env bash
# The test command of the README: set up, build, and run every test CI runs (all labels but long, open, hard and cluster),
# two at a time. CTest's own results go to build/test-results/ctest.xml (JUnit). With CI set (as the CI
# server sets it) the build treats warnings as errors and the unit label runs once more under AddressSanitizer and
# UndefinedBehaviorSanitizer (the asan preset, build-asan/).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
mkdir -p build/test-results
ctest --test-dir build -LE 'long|open|hard|cluster' -j2 --output-on-failure --timeout 1500 \
  --output-junit test-results/ctest.xml "$@"
if [ -n "${CI:-}" ]; then
  cmake --preset asan
  cmake --build --preset asan -j"$(nproc 2>/dev/null || echo 2)"
  ctest --preset asan -j2 --timeout 1500 --output-junit test-results/ctest-asan.xml
fi
