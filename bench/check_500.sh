#!/usr/bin/env bash
# Benchmark: `featc check` on a generated 500-feature script (target: under a
# second). Uses hyperfine when installed, else times ten runs with bash's time.
set -euo pipefail
cd "$(dirname "$0")/.."
featc=${FEATC:-build/cli/featc}
script=$(mktemp --suffix=.feat)
trap 'rm -f "$script"' EXIT
python3 bench/gen_features.py 500 > "$script"
echo "check_500 of $featc (source tree at $(git describe --always --dirty 2>/dev/null || echo an unknown commit))"
"$featc" check "$script"
if command -v hyperfine >/dev/null; then
  hyperfine --warmup 2 --runs 20 "$featc check $script"
else
  time (for _ in $(seq 10); do "$featc" check "$script" >/dev/null; done)
fi
