#!/usr/bin/env bash
# Builds featc with AddressSanitizer (leaks included), UndefinedBehaviorSanitizer
# and libstdc++'s assertions into build-asan/ and runs there the fast tests:
# all but [slow] and [remesh], though the mesher's own [remesh] tests run
# (docs/testing.md, "Sanitizers"). Fails when a test fails or
# when any process a test started (featc run as a command, say) reported a
# finding: every report goes to a file in build-asan/sanitizer-reports/, since
# a report's exit code (1) is also featc's exit code for a script error, which
# a test may expect. Uses what scripts/setup.sh installs: GCC brings the
# sanitizers' runtimes.
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS=0
# -O1 -g1: a third of -O2 -g's compile time under the sanitizers, with the
# line numbers a report needs.
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO='-O1 -g1 -DNDEBUG' -DFEATC_SANITIZE=ON \
  -DFEATC_TEST_SPEC='~[slow]~[remesh]' -DFEATC_TEST_SPEC_featc_mesh_tests='~[slow]' >/dev/null
cmake --build build-asan -j "$(nproc)"
echo "sanitize: build-asan/ up to date in ${SECONDS} s"

SECONDS=0
reports="$PWD/build-asan/sanitizer-reports"
rm -rf "$reports"
mkdir -p "$reports"
export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1:check_initialization_order=1:log_path=$reports/asan"
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:log_path=$reports/ubsan"
tests_rc=0
ctest --test-dir build-asan --output-on-failure -j "$(nproc)" || tests_rc=$?
echo "sanitize: tests run in ${SECONDS} s"

shopt -s nullglob
found=("$reports"/*)
if ((${#found[@]})); then
  for report in "${found[@]}"; do
    echo "sanitize: report $report:"
    head -n 60 "$report"
  done
  echo "sanitize: ${#found[@]} sanitizer reports (build-asan/sanitizer-reports/)"
  exit 1
fi
if ((tests_rc)); then
  echo "sanitize: tests failed (exit $tests_rc)"
  exit "$tests_rc"
fi
echo "sanitize: no sanitizer reports"
