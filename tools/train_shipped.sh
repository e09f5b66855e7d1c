#!/usr/bin/env bash
# Trains the shipped learned models with their one recipe (docs/results.md "Training"):
# PIRL and NPRL seeds 1, 2 and 3 (WDT_TRAIN_SEEDS), the SNR and link-state ablations seed 1; multitask regime, 5000 PPO
# updates in stages of 50, the semi-MDP discount (gamma 0.997 per primitive), the bearings input,
# the reward weights of models/reward_weights.json, and for the policies with C_SNR (PIRL, the
# link-state ablation) its target nu_t blurred at 2 m (--snr-ascent-blur 2; docs/results.md).
# Two runs at a time (one per core); each is resumable: run the script again and it continues
# every unfinished model from its last stage's checkpoint.
#
#   tools/train_shipped.sh [OUT_DIR]     # default models_new/; then move OUT_DIR/<policy>/ to models/
#
# Environment: PYTHON (default .venv/bin/python), WDT_PY (the native module's folder, default
# build/release/python), WDT_TRAIN_MINUTES (wall-time cap per run and invocation, default 45),
# WDT_TRAIN_SEEDS (PIRL and NPRL training seeds, default "1 2 3").
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
OUT="${1:-models_new}"
PYTHON="${PYTHON:-$ROOT/.venv/bin/python}"
export PYTHONPATH="${WDT_PY:-$ROOT/build/release/python}:$ROOT/tools/train_py"
MINUTES="${WDT_TRAIN_MINUTES:-45}"
UPDATES=5000

finished() {  # json -> exit 0 when the run reached its configured updates
  [[ -f "$1" ]] && "$PYTHON" -c "import json,sys; sys.exit(0 if json.load(open(sys.argv[1]))['counters']['updates'] >= $UPDATES else 1)" "$1"
}

train_one() {  # policy seed
  local dir="$OUT/$1" stem="$OUT/$1/seed$2"
  mkdir -p "$dir"
  if finished "$stem.json"; then echo "[train] $stem: done"; return 0; fi
  local resume=()
  [[ -f "$stem.ckpt.pt" ]] && resume=(--resume)
  # NPRL and the SNR ablation have no C_SNR term: the blur would not change their training.
  local blur=()
  [[ "$1" == pirl || "$1" == pirl_no_ls ]] && blur=(--snr-ascent-blur 2)
  echo "[train] $stem: training (log $stem.log)"
  "$PYTHON" -m wdt_train train --policy "$1" --seed "$2" --out "$stem.wdtm" \
    --field-cache .cache/wdt/fields --regime multitask --updates "$UPDATES" --stage-updates 50 \
    --discount primitive --gamma 0.997 --bearings "${blur[@]}" --max-minutes "$MINUTES" "${resume[@]}" 2>>"$stem.log"
  finished "$stem.json" || echo "[train] $stem: stopped at the time cap; run again to continue"
}

lane() { local job; for job in "$@"; do train_one "${job%:*}" "${job#*:}"; done; }

read -r -a SEEDS <<<"${WDT_TRAIN_SEEDS:-1 2 3}"
lane "${SEEDS[@]/#/pirl:}" pirl_no_snr:1 &
lane "${SEEDS[@]/#/nprl:}" pirl_no_ls:1 &
wait
