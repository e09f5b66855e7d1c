#!/usr/bin/env bash
# The whole benchmark, timed: wdt_bench --maps P..U --seeds 20 cold (empty field and
# fewest-actions cache) and warm (cache filled), in one run so the two are comparable.
#   bench/whole_run.sh [build folder, default build/release] [extra wdt_bench args]
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${1:-$ROOT/build/release}"; shift || true
CACHE="$(mktemp -d)"
trap 'rm -rf "$CACHE"' EXIT
run() {
  local label="$1"; shift
  local t0 t1
  t0=$(date +%s.%N)
  "$BUILD/bench/wdt_bench" --maps P..U --seeds 20 --maps-dir "$ROOT/maps" --models-dir "$ROOT/models" \
    --cache-dir "$CACHE" --out "$CACHE/out-$label" --no-lcm --quiet "$@" >/dev/null 2>"$CACHE/$label.err"
  t1=$(date +%s.%N)
  local eps; eps=$(($(wc -l <"$CACHE/out-$label/episodes.csv") - 1))
  printf '%-5s %8.1f s  %6d episodes  %7.1f episodes/s   (%s)\n' "$label" "$(echo "$t1 - $t0" | bc)" "$eps" \
    "$(echo "$eps / ($t1 - $t0)" | bc -l)" "$(tail -n 1 "$CACHE/$label.err")"
}
run cold "$@"
run warm "$@"
