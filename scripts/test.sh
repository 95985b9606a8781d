#!/usr/bin/env bash
# The test command of the README: whatever the tests need on a fresh
# machine, then every test, in release mode (the physics tests integrate
# tens of thousands of steps; optimised, the whole suite runs in seconds).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo test --release --locked
