#!/usr/bin/env bash
# The main job: set everything up, build both FMUs into dist/, run the paper's section-4
# scenario through fmpy for every controller mode and the paper's own gains, and write the
# CSV of every signal, the figures and the metrics table into out/ (or the folder given).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/setup.sh
out="${1:-$root/out}"
"$root/.venv/bin/ndosmc" ssp --out "$root/dist/QuadrotorNDOSMC.ssp"
"$root/.venv/bin/ndosmc" paper --out "$out"
echo "run-paper: results in $out (metrics.md, figures, CSV)"
