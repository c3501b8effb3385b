#!/usr/bin/env bash
# The main job: the paper's figures and the impact simulation, on built-in defaults.
#   bash scripts/reproduce.sh [OUT_DIR]      (default: out/)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh" plot
out="${1:-$MODALCPP_ROOT/out}"
"$PY" -m modalcpp reproduce --out "$out"
