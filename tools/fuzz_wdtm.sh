#!/usr/bin/env bash
# Builds the .wdtm fuzz target with the `fuzz` preset (clang + libFuzzer + ASan/UBSan) into
# build/fuzz and runs it for N seconds (default 20) on the seed corpus src/fuzz/wdtm_corpus.
#   tools/fuzz_wdtm.sh [seconds]
# New interesting inputs are kept in build/fuzz/wdtm_corpus; crashes land in build/fuzz/.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SECS="${1:-20}"
cd "$ROOT"
if [[ ! -f build/fuzz/build.ninja ]]; then
  cmake --preset fuzz >/dev/null
fi
cmake --build build/fuzz --target wdtm_fuzz -j "${WDT_JOBS:-2}"
mkdir -p build/fuzz/wdtm_corpus
cd build/fuzz
exec ./src/fuzz/wdtm_fuzz -max_total_time="$SECS" -rss_limit_mb=2048 -print_final_stats=1 \
  -dict="$ROOT/src/fuzz/wdtm.dict" wdtm_corpus "$ROOT/src/fuzz/wdtm_corpus"
