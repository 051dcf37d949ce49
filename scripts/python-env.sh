#!/usr/bin/env bash
# Create (or refresh) the project's Python virtual environment at <repo>/.venv and install
# the ndosmc-sim package (python/) editable with its dev extras, every dependency pinned by
# python/constraints.txt. Idempotent: a stamp file in the venv holds a hash of
# pyproject.toml + constraints.txt (+ the interpreter version); when it matches, nothing is done.
#
# Usage: scripts/python-env.sh [--force]     then: source .venv/bin/activate
# Env:   PYTHON (default python3) chooses the interpreter; needs the venv module
#        (Debian: python3-venv) and network access to PyPI.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
venv="$root/.venv"
pyproject="$root/python/pyproject.toml"
constraints="$root/python/constraints.txt"
stamp="$venv/.ndosmc-sim.stamp"
python="${PYTHON:-python3}"

force=0
if [[ "${1:-}" == "--force" ]]; then force=1; fi

hash_inputs() {
    {
        cat "$pyproject" "$constraints"
        "$python" -c 'import sys; print(sys.version)'
    } | sha256sum | cut -d' ' -f1
}

want="$(hash_inputs)"
if [[ $force -eq 0 && -f "$stamp" && -x "$venv/bin/python" ]] \
    && [[ "$(cat "$stamp")" == "$want" ]] \
    && "$venv/bin/python" -c 'import ndosmc_sim' >/dev/null 2>&1; then
    echo "python-env: $venv is up to date"
    exit 0
fi

if [[ ! -x "$venv/bin/python" ]]; then
    echo "python-env: creating $venv with $("$python" --version 2>&1)"
    "$python" -m venv "$venv"
fi

rm -f "$stamp"
# PIP_CONSTRAINT (not only -c) so that the isolated build environment of the editable
# install also gets the pinned setuptools/wheel.
export PIP_CONSTRAINT="$constraints"
export PIP_DISABLE_PIP_VERSION_CHECK=1
"$venv/bin/python" -m pip install --quiet -c "$constraints" -e "$root/python[dev,ecos]"
"$venv/bin/python" -c 'import ndosmc_sim, fmpy, libcosimpy, ecospy, fmu_manipulation_toolbox, dask.distributed, pythonfmu'
echo "$want" > "$stamp"
echo "python-env: installed ndosmc-sim into $venv"
