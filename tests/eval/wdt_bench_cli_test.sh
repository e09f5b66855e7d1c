#!/usr/bin/env bash
# wdt_bench end to end: bad command lines give one-line errors and exit 2; a tiny run writes every
# report and prints Tables I and II (missing and unloadable models: wdt_bench_hardening_test.sh).
set -u
BENCH="$1"; SRC="$2"; WORK="$3"; ECHO="${4:-}"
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
expect_error "--explain: 'oracle:P:1' is not METHOD:MAP:TARGET:SEED" --explain oracle:P:1
expect_error "--explain: seed 'x'" --explain oracle:P:1:x
expect_error "--explain: names its own method" --explain oracle:P:1:0 --methods wan
expect_error "unknown map 'Z9'" --explain oracle:Z9:1:0

"$BENCH" --maps P --targets 1 --seeds 1 --methods oracle --out "$WORK/run" \
  --maps-dir "$SRC/maps" --models-dir "$SRC/models" --cache-dir "$WORK/cache" --no-lcm --quiet >"$WORK/run.txt" 2>&1
rc=$?
if [[ $rc -ne 0 ]]; then echo "FAIL: tiny run exited $rc"; cat "$WORK/run.txt"; fail=1; fi
for f in table1.md table2.md table4.md results.json episodes.csv fig5.png trajectories/P1.png; do
  [[ -s "$WORK/run/$f" ]] || { echo "FAIL: $f not written"; fail=1; }
done
grep -q "Table I" "$WORK/run.txt" || { echo "FAIL: Table I not printed"; fail=1; }
grep -q "Table II" "$WORK/run.txt" || { echo "FAIL: Table II not printed"; fail=1; }
[[ $(wc -l <"$WORK/run/episodes.csv") -eq 2 ]] || { echo "FAIL: episodes.csv rows"; fail=1; }
ls "$WORK/run" | grep -q "\.tmp\." && { echo "FAIL: temporary files left"; fail=1; }
# --explain: one episode step by step; its rows add up to the episode's actions in episodes.csv.
"$BENCH" --explain oracle:P:1:3 --out "$WORK/explain" --maps-dir "$SRC/maps" --models-dir "$SRC/models" \
  --cache-dir "$WORK/cache" --no-lcm --quiet >"$WORK/explain.txt" 2>&1 || { echo "FAIL: --explain run"; cat "$WORK/explain.txt"; fail=1; }
for f in explain.csv explain.png episodes.csv table5.md results.json; do
  [[ -s "$WORK/explain/$f" ]] || { echo "FAIL: --explain: $f not written"; fail=1; }
done
actions=$(awk -F, 'NR == 2 { print $7 }' "$WORK/explain/episodes.csv" 2>/dev/null)
seed=$(awk -F, 'NR == 2 { print $4 }' "$WORK/explain/episodes.csv" 2>/dev/null)
rows=$(($(wc -l <"$WORK/explain/explain.csv" 2>/dev/null || echo 1) - 1))
[[ "$seed" == 3 && "$rows" -gt 0 && "$rows" == "$actions" ]] || { echo "FAIL: --explain: $rows rows, episode seed $seed with $actions actions"; fail=1; }
# Telemetry of a real run, to a file:// log, decoded by wdt_lcm_echo: one WDT_EPISODE per episode.
if [[ -n "$ECHO" ]]; then
  "$BENCH" --maps P --targets 1,4 --seeds 2 --methods oracle --out "$WORK/lcm" --maps-dir "$SRC/maps" \
    --models-dir "$SRC/models" --cache-dir "$WORK/cache" --quiet --no-pictures --lcm-step-every 5 \
    --lcm "file://$WORK/run.lcmlog?mode=w" >/dev/null 2>&1 || { echo "FAIL: telemetry run"; fail=1; }
  "$ECHO" --lcm "file://$WORK/run.lcmlog?mode=r" --quiet >"$WORK/echo.txt" 2>&1
  episodes=$(($(wc -l <"$WORK/lcm/episodes.csv") - 1))
  grep -q "episode=$episodes " "$WORK/echo.txt" || { echo "FAIL: want $episodes episode messages:"; tail -n 2 "$WORK/echo.txt"; fail=1; }
  grep -Eq "progress=[1-9]" "$WORK/echo.txt" || { echo "FAIL: no progress messages"; fail=1; }
  grep -Eq "step=[1-9]" "$WORK/echo.txt" || { echo "FAIL: no step messages"; fail=1; }
fi

# Ctrl-C: stops cleanly, exit 130, and the tables of what finished are written and marked.
"$BENCH" --maps P..U --seeds 20 --out "$WORK/int" --maps-dir "$SRC/maps" --models-dir "$SRC/models" \
  --cache-dir "$WORK/cache" --no-lcm --quiet --no-pictures >/dev/null 2>"$WORK/int.err" &
pid=$!
sleep 4
kill -INT $pid
wait $pid
rc=$?
[[ $rc -eq 130 ]] || { echo "FAIL: Ctrl-C exit $rc, want 130"; cat "$WORK/int.err"; fail=1; }
grep -q "Interrupted" "$WORK/int/table1.md" 2>/dev/null || { echo "FAIL: interrupted run left no marked table1.md"; fail=1; }

[[ $fail -eq 0 ]] && echo "wdt_bench CLI: all checks passed"
exit $fail
