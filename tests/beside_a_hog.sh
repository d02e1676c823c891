#!/usr/bin/env bash
# Runs a test tier (default: dds) beside a CPU hog of two busy processes, to show that
# its waits end on events rather than on guesses at the machine's speed:
#   bash tests/beside_a_hog.sh [quick|dds|net|full]
# The hogs are stopped by their ids when the run ends, whatever its outcome.
set -euo pipefail
cd "$(dirname "$0")/.."
hogs=()
for _ in 1 2; do
    sh -c 'while :; do :; done' &
    hogs+=("$!")
done
trap 'kill "${hogs[@]}" 2>/dev/null || true' EXIT
echo "== two busy processes beside the run: ${hogs[*]}"
bash tests/run.sh "${1:-dds}"
