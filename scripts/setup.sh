#!/usr/bin/env bash
# Installs the Debian 12 packages storesep's build needs, when they are missing.
# Used by both README commands and by CI. Safe to run again: it installs nothing twice.
set -euo pipefail

packages=(
  g++ cmake make ninja-build  # compiler and build (Ninja: the build tool of scripts/test.sh and CI)
  libeigen3-dev             # Eigen 3.4: linear algebra, AutoDiff
  libboost-dev              # Boost 1.74 headers: Odeint, Math (Jacobi elliptic functions)
  catch2                    # Catch2 v2.13: tests
  libbenchmark-dev          # Google Benchmark (preinstalled on our machines; checked anyway)
  nlohmann-json3-dev        # case files
  gnuplot-nox               # PNG plots
  clang-14 libclang-rt-14-dev  # libFuzzer for scripts/fuzz.sh (the case-file fuzz target)
  python3                   # scripts/validation_report.sh composes its Markdown page
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all build dependencies present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
