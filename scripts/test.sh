#!/usr/bin/env bash
# The whole test suite: formatting and lints (Rust and Python), the Rust unit and C-ABI
# tests, and the Python tests that drive the packaged FMUs through fmpy and other masters.
# Exits non-zero on the first failure.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/setup.sh

echo "== cargo fmt --check"
cargo fmt --all -- --check
echo "== cargo clippy"
cargo clippy --workspace --all-targets --locked -- -D warnings
echo "== cargo test"
cargo test --workspace --locked

venv="$root/.venv/bin"
echo "== ruff"
"$venv/ruff" format --check python tests/python
"$venv/ruff" check python tests/python
echo "== pytest"
"$venv/python" -m pytest tests/python "$@"
