#!/usr/bin/env bash
# wdt_bench end to end: bad command lines give one-line errors and exit 2; a tiny run writes every
# report, reports a missing model as missing, and prints Tables I and II.
set -u
BENCH="$1"; SRC="$2"; WORK="$3"
rm -rf "$WORK"; mkdir -p "$WORK"
fail=0
expect_error() {  # expect_error <fragment> <args...>
  local frag="$1"; shift
  "$BENCH" --maps-dir "$SRC/maps" --models-dir "$SRC/models" --cache-dir "$WORK/cache" --no-lcm --quiet "$@" \
    >"$WORK/out.txt" 2>"$WORK/err.txt"
  local rc=$?
  if [[ $rc -ne 2 ]]; then echo "FAIL: '$*' exited $rc, want 2"; fail=1; return; fi
  if [[ $(wc -l <"$WORK/err.txt") -ne 1 ]]; then echo "FAIL: '$*' printed not one line:"; cat "$WORK/err.txt"; fail=1; return; fi
  if ! grep -q -- "$frag" "$WORK/err.txt"; then echo "FAIL: '$*' error lacks '$frag':"; cat "$WORK/err.txt"; fail=1; fi
}
expect_error "--maps" --maps U..P
expect_error "--maps" --maps "P,,Q"
expect_error "unknown map 'Z9'" --maps Z9
expect_error "--seeds" --maps P --seeds 0
expect_error "--targets" --maps P --targets 11
expect_error "--horizon" --maps P --horizon 0

"$BENCH" --maps P --targets 1 --seeds 1 --methods oracle,no_such_model --out "$WORK/run" \
  --maps-dir "$SRC/maps" --models-dir "$SRC/models" --cache-dir "$WORK/cache" --no-lcm --quiet >"$WORK/run.txt" 2>&1
rc=$?
if [[ $rc -ne 0 ]]; then echo "FAIL: tiny run exited $rc"; cat "$WORK/run.txt"; fail=1; fi
for f in table1.md table2.md table4.md results.json episodes.csv fig5.png trajectories/P1.png; do
  [[ -s "$WORK/run/$f" ]] || { echo "FAIL: $f not written"; fail=1; }
done
grep -q "Table I" "$WORK/run.txt" || { echo "FAIL: Table I not printed"; fail=1; }
grep -q "Table II" "$WORK/run.txt" || { echo "FAIL: Table II not printed"; fail=1; }
grep -q "no_such_model.*missing" "$WORK/run/table1.md" || { echo "FAIL: missing model not reported"; fail=1; }
[[ $(wc -l <"$WORK/run/episodes.csv") -eq 2 ]] || { echo "FAIL: episodes.csv rows"; fail=1; }
ls "$WORK/run" | grep -q "\.tmp\." && { echo "FAIL: temporary files left"; fail=1; }
[[ $fail -eq 0 ]] && echo "wdt_bench CLI: all checks passed"
exit $fail
