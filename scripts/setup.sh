#!/usr/bin/env bash
# Installs every Debian package featc needs to build, test and run. Idempotent:
# already-installed packages are left alone, and apt's lists are refreshed only
# when a package is missing. Flags add what some checks need, never what a
# build needs:
#   --tests  what only the tests use: clang and its libFuzzer runtime for
#            the fuzz targets (scripts/fuzz.sh), and Gmsh's Python module,
#            whose reader checks the MSH files featc writes
#            (scripts/test.sh installs them)
#   --bench  hyperfine, which the benchmarks' tables use (not in CI)
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libocct-foundation-dev libocct-modeling-data-dev libocct-modeling-algorithms-dev
  libocct-data-exchange-dev occt-misc
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev
  libtet1.5-dev
  libnlopt-cxx-dev
  antlr4 libantlr4-runtime-dev uuid-dev default-jre-headless
  catch2
  libtbb-dev libeigen3-dev
  nlohmann-json3-dev libreadline-dev
  calculix-ccx
  python3
)
for flag in "$@"; do
  case "$flag" in
    --tests) packages+=(clang libclang-rt-14-dev python3-gmsh) ;;
    --bench) packages+=(hyperfine) ;;
    *) echo "setup: unknown flag '$flag' (--tests, --bench)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  echo "setup: installed in ${SECONDS} s"
else
  echo "setup: all ${#packages[@]} Debian packages present"
fi
