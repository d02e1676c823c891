#!/usr/bin/env bash
# Runs every test of the project: formatting, lints, and every crate's tests (unit,
# integration and command-line). This is the README's test command and what CI runs.
# Later suite-level tests (several processes over DDS) are added here as they land.
set -euo pipefail
cd "$(dirname "$0")/.."

# The figure tests draw labels with DejaVu Sans (Debian's fonts-dejavu-core).
font=/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf
if [ ! -f "$font" ]; then
    echo "== installing fonts-dejavu-core (for $font)"
    apt-get update -qq && apt-get install -y -qq fonts-dejavu-core
fi

echo "== cargo fmt --check"
cargo fmt --all -- --check
echo "== cargo clippy"
cargo clippy --workspace --all-targets --locked -- -D warnings
echo "== cargo doc"
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --locked --quiet
echo "== cargo test"
cargo test --workspace --locked
