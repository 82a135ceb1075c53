#!/usr/bin/env bash
# Set up BooSTer in ./.venv.  Usage: bash scripts/setup.sh [--test]
#  * The venv sees the system site-packages, so a torch you already have (e.g. a CUDA build) is kept.
#  * Without any torch, installs torch==2.13.0 (on the reference machine: the CPU wheel on local disk).
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
  "$PY" -m venv --system-site-packages .venv
fi
VPY=.venv/bin/python
# pip's own notes about unreachable local index folders are noise; a failing install still fails (pipefail)
quiet() { grep -v -E "^WARNING: Location .* is ignored" || true; }
if ! "$VPY" -c "import torch" >/dev/null 2>&1; then
  echo "[setup] no torch found: installing torch==2.13.0"
  "$VPY" -m pip install -q torch==2.13.0 2>&1 | quiet
fi
# extras: fast = numba (compiled warp kernel), sd = diffusers (SD inpainting); see pyproject.toml
EXTRA="[fast,sd]"
if [ "${1:-}" = "--test" ]; then EXTRA="[fast,sd,test]"; fi
echo "[setup] installing booster${EXTRA} and its dependencies"
"$VPY" -m pip install -q -e ".${EXTRA}" 2>&1 | quiet
"$VPY" -c "import booster, torch; print('[setup] booster', booster.__version__, '| torch', torch.__version__)"
