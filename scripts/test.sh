#!/usr/bin/env bash
# Installs (with the test-only packages), builds and runs the whole test
# suite through CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --tests
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"
