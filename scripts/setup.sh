#!/usr/bin/env bash
# Everything the project needs, from a fresh Debian machine with Rust and Python 3:
#   1. Debian packages (libclang-dev for fmi-sys's bindgen, libtbb12 for ecospy, python3-venv)
#      when missing;
#   2. both FMUs built in release mode and packaged into dist/ (the test models, such as the
#      third-party plant NedQuadX, into target/test-fmus/);
#   3. the Python virtual environment .venv with every dependency pinned.
# Idempotent and quick when nothing changed.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

need_packages=()
dpkg -s libclang-dev >/dev/null 2>&1 || need_packages+=(libclang-dev)
# ecospy (the ECOS master used in the tests and benchmarks) links against TBB.
dpkg -s libtbb12 >/dev/null 2>&1 || need_packages+=(libtbb12)
python3 -c 'import ensurepip, venv' >/dev/null 2>&1 || need_packages+=(python3-venv)
if ((${#need_packages[@]})); then
    echo "setup: installing Debian packages: ${need_packages[*]}"
    sudo_cmd=()
    [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
    "${sudo_cmd[@]}" apt-get update -qq
    DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq "${need_packages[@]}"
fi

command -v cargo >/dev/null || { echo "setup: cargo not found (install Rust with rustup)" >&2; exit 1; }

echo "setup: building the FMUs (release)"
cargo build --release --workspace --locked
cargo run --release --locked --bin fmu-pack -- --out "$root/dist"
# The test models (not shipped), for the Python tests: target/test-fmus/<Model>.fmu.
cargo run --release --locked --bin fmu-pack -- --test-models --out "$root/target/test-fmus"

bash "$root/scripts/python-env.sh"
