#!/usr/bin/env bash
# Training decisions/s end to end (env + policy + PPO update, the trainer's own collect_rollout and
# apply_update) against the simulator alone on the same envs, measured in one run: the ratio is
# the figure (1.0 = the simulator is the only cost). Each loop line gives the shares of its wall time
# (simulator step, acting, update, the rest): what bounds it. A third line runs the loop with
# --overlap-update (the update on a background thread during the next rollout, off by default in
# training). Then the same without the simulator's mapping (the pre-map twin).
#   bench/train_throughput.sh [build folder, default build/release] [extra bench_train args]
#   PYTHON=/path/to/venv/bin/python picks the interpreter (default .venv/bin/python)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${1:-$ROOT/build/release}"; shift || true
PY="${PYTHON:-$ROOT/.venv/bin/python}"
cd "$ROOT"
export PYTHONPATH="$BUILD/python:$ROOT/tools/train_py${PYTHONPATH:+:$PYTHONPATH}"
echo "== mapping on, map-aware policy (the shipped contract)"
"$PY" -m wdt_train.bench_train "$@"
echo "== mapping off, no map input (the pre-map twin)"
"$PY" -m wdt_train.bench_train --mapping-off --no-map "$@"
