#!/usr/bin/env bash
# Installs every dependency from Debian, configures and builds mpsverify (Release) into build/.
# Idempotent: a second run only rebuilds what changed.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake pkg-config libeigen3-dev libtomlplusplus-dev nlohmann-json3-dev libcli11-dev
          libfmt-dev libspdlog-dev libgtest-dev libbenchmark-dev python3-meshio python3-matplotlib python3-numpy
          openfoam parallel slurm-wlm munge chromium)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
fi

jobs=$(nproc 2>/dev/null || echo 2)
# Under CI (the CI server sets CI) warnings are errors.
werror=OFF
[ -n "${CI:-}" ] && werror=ON
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DMPSV_WERROR=$werror
cmake --build build -j"$jobs"
