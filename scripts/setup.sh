#!/usr/bin/env bash
# Set up BooSTer in ./.venv.  Usage: bash scripts/setup.sh [--test]
#  * The venv sees the system site-packages, so a torch you already have (e.g. a CUDA build) is kept.
#  * Without any torch, installs torch==2.13.0 (on the reference machine: the CPU wheel on local disk).
#  * Everything else at the versions of constraints/tested.txt.
#  * pip compiles the bytecode at install (no --no-compile): with PYTHONDONTWRITEBYTECODE=1, as on the reference
#    machine, Python never caches it on import, and every process would compile torch, ray, mlflow... again.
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
# at the versions the test suite passed with (constraints/tested.txt): a new release on the index changes nothing
# here until it is tested and pinned. torch is left out of the pins, so a torch you already have is kept.
PINS=$(mktemp)
trap 'rm -f "$PINS"' EXIT
grep -v -E '^torch==' constraints/tested.txt > "$PINS"
echo "[setup] installing booster${EXTRA} and its dependencies (pinned by constraints/tested.txt)"
"$VPY" -m pip install -q -c "$PINS" -e ".${EXTRA}" 2>&1 | quiet
"$VPY" -c "import booster, torch; print('[setup] booster', booster.__version__, '| torch', torch.__version__)"
