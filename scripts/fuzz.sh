#!/usr/bin/env bash
# Builds the fuzz targets (tests/fuzz/README.md) with clang and libFuzzer into
# fuzz-build/ and runs each for SECONDS seconds (default 60), one after the
# other, on a working copy of its corpus in tests/fuzz/corpus/TARGET/, so
# that the corpus it grows stays out of the checkout. Fails at the first
# crash, hang, leak or exhausted memory; the input that caused it is kept in
# fuzz-build/runs/TARGET/findings/. Needs `bash scripts/setup.sh --tests`.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
targets=(parse mesh_cache frd)

SECONDS=0
CC=clang CXX=clang++ cmake -S . -B fuzz-build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFEATC_FUZZ=ON >/dev/null
cmake --build fuzz-build -j "$(nproc)" --target "${targets[@]/#/fuzz_}"
echo "fuzz: fuzz-build/ up to date in ${SECONDS} s"

SECONDS=0
for target in "${targets[@]}"; do
  run="fuzz-build/runs/$target"
  rm -rf "$run"
  mkdir -p "$run/corpus" "$run/findings"
  cp "tests/fuzz/corpus/$target"/* "$run/corpus/"
  # -timeout: an input that takes 10 s is a hang (each seed takes milliseconds).
  # A finding is libFuzzer's non-zero exit or an input it kept in findings/,
  # whichever shows it.
  rc=0
  "fuzz-build/tests/fuzz/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$run/findings/" "$run/corpus" >"$run/log" 2>&1 || rc=$?
  if [ "$rc" -ne 0 ] || [ -n "$(ls -A "$run/findings")" ]; then
    tail -n 40 "$run/log"
    echo "fuzz: fuzz_$target exited $rc; findings: $(ls "$run/findings" | tr '\n' ' ')"
    echo "fuzz: fuzz_$target failed; its input is in $run/findings/ (tests/fuzz/README.md: turning it into a test)"
    exit 1
  fi
  runs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$run/log")"
  echo "fuzz: fuzz_$target: $runs runs in $seconds s, corpus $(ls "$run/corpus" | wc -l) files"
done
echo "fuzz: ${#targets[@]} targets fuzzed in ${SECONDS} s"
