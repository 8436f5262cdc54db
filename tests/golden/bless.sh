#!/usr/bin/env bash
# Re-writes the golden files from the current featc, after an intended change
# of its output. Review the diff (git diff tests/golden) before committing.
set -euo pipefail
cd "$(dirname "$0")/../.."
featc=${FEATC:-build/cli/featc}
for example in examples/*.feat; do
  name=$(basename "$example" .feat)
  for view in design analysis; do
    "$featc" run "$example" --view "$view" --json > "tests/golden/$name.$view.json"
  done
done
for script in tests/golden/names/*.feat; do
  for view in design analysis; do
    "$featc" run "$script" --view "$view" --faces > "${script%.feat}.$view.expected"
  done
done
for script in tests/golden/errors/*.feat; do
  code=0
  output=$("$featc" check "$script" 2>&1) || code=$?
  printf '%s\nexit: %s\n' "$output" "$code" > "${script%.feat}.expected"
done
