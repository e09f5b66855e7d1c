#!/usr/bin/env bash
# Re-derives everything that depends on the wireless fields, in dependency order, after a change of
# the twin (materials, tracer, maps):
#   1. the floor plans A..U (wdt_mapgen) and their tracer-chosen targets (wdt_targets)
#   2. the field statistics table (docs/field_stats.md)
#   3. the field pictures of docs/images (one target-7 field per topology)
#   4. the benchmark's regression slice (tests/data/eval/regression_slice.csv)
# Then run the benchmark (tools/run.sh bench) and update docs/results.md by hand: its text
# interprets the numbers.
#   tools/rederive.sh [build folder, default build/release]
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${1:-$ROOT/build/release}"
APPS="$BUILD/src/apps"
cd "$ROOT"
say() { printf '[rederive] %s\n' "$*" >&2; }

say "floor plans A..U"
"$APPS/wdt_mapgen" --out maps --maps A..U
say "targets (tracer-classified)"
"$APPS/wdt_targets" --maps A..U --maps-dir maps
say "field statistics -> docs/field_stats.md"
"$APPS/wdt_trace" A..U --stats --table docs/field_stats.md
say "field pictures -> docs/images"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
for m in A B C D P Q R; do
  "$APPS/wdt_trace" "$m" --target 7 --out "$tmp" --cache .cache/wdt/fields >/dev/null
  cp "$tmp/${m}7_snr.png" "$tmp/${m}7_link.png" "$tmp/${m}7_aoa.png" docs/images/
done
say "regression slice"
WDT_BLESS=1 ctest --test-dir "$BUILD" -R BenchRegression --output-on-failure >/dev/null
say "done; now: tools/run.sh bench, then update docs/results.md"
