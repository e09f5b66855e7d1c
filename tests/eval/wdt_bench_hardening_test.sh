#!/usr/bin/env bash
# wdt_bench against the defects a new user found (docs/errors.md): every check runs the real
# binary on tiny runs (map P, target 1, oracle) and checks the exit status and the one-line error.
set -u
BENCH="$1"; SRC="$2"; WORK="$3"
rm -rf "$WORK"; mkdir -p "$WORK"
fail=0
BASE=(--maps-dir "$SRC/maps" --no-lcm)  # without --models-dir and --cache-dir, for the checks that set them
COMMON=("${BASE[@]}" --models-dir "$SRC/models" --cache-dir "$WORK/cache")
TINY=(--maps P --targets 1 --seeds 1 --methods oracle)
bad() { echo "FAIL: $*"; fail=1; }
expect_error() {  # expect_error <fragment> <args...>: exit 2, exactly one line on stderr, containing fragment
  local frag="$1"; shift
  local common=("${COMMON[@]}")
  [[ " $* " == *" --models-dir "* ]] && common=("${BASE[@]}" --cache-dir "$WORK/cache")
  "$BENCH" "${common[@]}" --quiet "$@" >"$WORK/out.txt" 2>"$WORK/err.txt"
  local rc=$?
  if [[ $rc -ne 2 ]]; then bad "'$*' exited $rc, want 2"; cat "$WORK/err.txt"; return; fi
  if [[ $(wc -l <"$WORK/err.txt") -ne 1 ]]; then bad "'$*' printed not one line:"; cat "$WORK/err.txt"; return; fi
  grep -qF -- "$frag" "$WORK/err.txt" || { bad "'$*' error lacks '$frag':"; cat "$WORK/err.txt"; }
}

# 1. Numeric options: one shared range check (a negative --threads once started threads without end).
expect_error "wdt_bench: error: --threads: must be in 0..256 (got -1)" "${TINY[@]}" --threads -1
expect_error "--threads: must be in 0..256 (got 100000)" "${TINY[@]}" --threads 100000
expect_error "--seeds: must be in 1..100000 (got 2000000000)" "${TINY[@]:0:4}" --seeds 2000000000 --methods oracle
expect_error "--horizon: must be in 1..100000 (got 0)" "${TINY[@]}" --horizon 0
expect_error "--lcm-step-every: must be in 0..1000000 (got -3)" "${TINY[@]}" --lcm-step-every -3
expect_error "--actuation-heading: must be in 0..180 (got nan)" "${TINY[@]}" --actuation-heading nan
# 10. Parse errors exit 2 with one line (CLI11 alone exits 104..114).
expect_error "wdt_bench: error:" "${TINY[@]}" --no-such-option
expect_error "--seeds" --maps P --seeds abc
expect_error "--seeds" --maps P --seeds
expect_error "--out: must not be empty" "${TINY[@]}" --out ""
expect_error "--methods: no methods given" --maps P --targets 1 --seeds 1 --methods ""

# 4. Named methods must load; a .wdtm path is a learned method named by its stem.
expect_error "unknown method 'no_such_model'" "${TINY[@]:0:6}" --methods oracle,no_such_model
head -c 100 "$SRC/models/pirl.wdtm" >"$WORK/broken.wdtm"
expect_error "$WORK/broken.wdtm" "${TINY[@]:0:6}" --methods "$WORK/broken.wdtm"
expect_error "$WORK/absent.wdtm: model file not found" "${TINY[@]:0:6}" --methods "$WORK/absent.wdtm"
mkdir -p "$WORK/models_trunc"; cp "$WORK/broken.wdtm" "$WORK/models_trunc/pirl.wdtm"
expect_error "pirl.wdtm" "${TINY[@]:0:6}" --methods pirl --models-dir "$WORK/models_trunc"
cp "$SRC/models/pirl.wdtm" "$WORK/my_policy.wdtm"
"$BENCH" "${COMMON[@]}" --quiet --maps P --targets 1 --seeds 1 --methods "$WORK/my_policy.wdtm" --out "$WORK/path" \
  >"$WORK/path.txt" 2>&1 || { bad ".wdtm path run failed"; cat "$WORK/path.txt"; }
grep -q "^my_policy,P,1,0," "$WORK/path/episodes.csv" 2>/dev/null || bad ".wdtm path not run as method my_policy"
expect_error "--methods: two methods named 'pirl'" "${TINY[@]:0:6}" --methods "pirl,$WORK/my_policy.wdtm,$SRC/models/pirl.wdtm"
# The default set may still show a missing model, with a warning.
mkdir -p "$WORK/no_models"
"$BENCH" --maps-dir "$SRC/maps" --models-dir "$WORK/no_models" --cache-dir "$WORK/cache" --no-lcm --quiet \
  --maps P --targets 1 --seeds 1 --out "$WORK/default" >"$WORK/default.txt" 2>&1
rc=$?; [[ $rc -eq 0 ]] || { bad "default set with missing models exited $rc"; cat "$WORK/default.txt"; }
grep -q "pirl shows as missing" "$WORK/default.txt" || bad "no warning for a missing default model"
grep -q "| pirl | missing" "$WORK/default/table2.md" 2>/dev/null || bad "missing default model not in table2.md"

# 2. An unwritable --out is refused before any work (no field traced, no episode run).
echo "a file" >"$WORK/a_file"
expect_error "$WORK/a_file: --out: exists and is not a folder" "${TINY[@]}" --out "$WORK/a_file"
expect_error "--out: cannot create the folder" "${TINY[@]}" --out "$WORK/a_file/sub"
"$BENCH" "${BASE[@]}" "${TINY[@]}" --cache-dir "$WORK/cache_untouched" --out "$WORK/a_file/sub" >/dev/null 2>"$WORK/err.txt"
[[ -e "$WORK/cache_untouched" ]] && bad "work was done before the unwritable --out was noticed"
grep -q "tracing\|episodes" "$WORK/err.txt" && bad "progress printed before the unwritable --out was noticed"

# 3. A field cache that cannot be written: one warning, the run goes on.
"$BENCH" "${BASE[@]}" "${TINY[@]}" --quiet --cache-dir "$WORK/a_file" --out "$WORK/nocache" >"$WORK/nocache.txt" 2>&1
rc=$?; [[ $rc -eq 0 ]] || { bad "run with a file as the cache exited $rc"; cat "$WORK/nocache.txt"; }
[[ $(grep -c "field cache not written" "$WORK/nocache.txt") -eq 1 ]] || { bad "want one field-cache warning"; cat "$WORK/nocache.txt"; }
grep -q "Table I" "$WORK/nocache.txt" || bad "no tables with an unwritable cache"

# 10. A first run shows a progress line while it traces the field.
"$BENCH" "${BASE[@]}" "${TINY[@]}" --cache-dir "$WORK/fresh_cache" --out "$WORK/fresh" >/dev/null 2>"$WORK/fresh.err"
grep -Eq "^(.*\[K)?tracing P1 .*cells/s" "$WORK/fresh.err" || { bad "no progress line while tracing"; cat "$WORK/fresh.err"; }

# 6. Two map files with one name are refused, naming both files.
mkdir -p "$WORK/copy"; cp "$SRC/maps/P.yaml" "$SRC/maps/P.obj" "$SRC/maps/P.mtl" "$WORK/copy/" 2>/dev/null
expect_error "$WORK/copy/P.yaml: name: map name 'P' is also the name of $SRC/maps/P.yaml" \
  --maps P --maps "$WORK/copy/P.yaml" --targets 1 --seeds 1 --methods oracle
# The output folder is replaced as a whole, so a folder of other files is refused, untouched.
expect_error "$WORK/copy: --out: exists and holds other files (no results.json)" "${TINY[@]}" --out "$WORK/copy"
[[ -s "$WORK/copy/P.yaml" ]] || bad "a folder of other files was replaced"
# ... but one file given twice is one map.
"$BENCH" "${COMMON[@]}" --quiet --maps P --maps "$SRC/maps/P.yaml" --targets 1 --seeds 1 --methods oracle \
  --out "$WORK/twice" >/dev/null 2>&1 || bad "the same map given twice was refused"

# 5. Map paths with spaces and commas: whole, repeated, or quoted inside a list.
mkdir -p "$WORK/my maps"; cp "$SRC/maps/Q.obj" "$SRC/maps/Q.mtl" "$WORK/my maps/" 2>/dev/null
sed 's/^name: Q$/name: Q_copy/' "$SRC/maps/Q.yaml" >"$WORK/my maps/Q, copy.yaml"
"$BENCH" "${COMMON[@]}" --quiet --maps P --maps "$WORK/my maps/Q, copy.yaml" --targets 1 --seeds 1 --methods oracle \
  --no-pictures --out "$WORK/spaces" >"$WORK/spaces.txt" 2>&1 || { bad "path with spaces and a comma refused"; cat "$WORK/spaces.txt"; }
grep -q "^oracle,Q_copy,1,0," "$WORK/spaces/episodes.csv" 2>/dev/null || bad "map with spaces in its path did not run"
"$BENCH" "${COMMON[@]}" --quiet --maps "P,\"$WORK/my maps/Q, copy.yaml\"" --targets 1 --seeds 1 --methods oracle \
  --no-pictures --out "$WORK/quoted" >"$WORK/quoted.txt" 2>&1 || { bad "quoted path in a list refused"; cat "$WORK/quoted.txt"; }
[[ $(grep -c "^oracle," "$WORK/quoted/episodes.csv" 2>/dev/null) -eq 2 ]] || bad "quoted list did not run both maps"

# 8. The output folder is replaced as one set: no pictures of an earlier run beside new tables.
"$BENCH" "${COMMON[@]}" --quiet "${TINY[@]}" --out "$WORK/set" >/dev/null 2>&1
[[ -s "$WORK/set/trajectories/P1.png" ]] || bad "first run wrote no picture"
"$BENCH" "${COMMON[@]}" --quiet "${TINY[@]}" --no-pictures --out "$WORK/set" >/dev/null 2>&1
[[ -e "$WORK/set/trajectories/P1.png" ]] && bad "an older picture sits beside the new tables"
[[ -s "$WORK/set/table1.md" ]] || bad "second run wrote no table1.md"
ls -a "$WORK" | grep -q "\.set\.staging\|\.set\.old" && bad "staging or old folder left behind"

# 7 + 8. SIGTERM stops like Ctrl-C (exit 143, tables of what finished, marked), and a second run
# on the folder in use is refused (100000 oracle episodes: several seconds even at 10000 per second).
"$BENCH" "${COMMON[@]}" --quiet --maps P --targets 1 --seeds 100000 --methods oracle --no-pictures \
  --out "$WORK/term" >/dev/null 2>"$WORK/term.err" &
pid=$!
for _ in $(seq 50); do [[ -e "$WORK/.term.lock" ]] && break; sleep 0.1; done
sleep 1.5
expect_error "--out: in use by another run" "${TINY[@]}" --out "$WORK/term"
kill -TERM $pid
wait $pid
rc=$?
[[ $rc -eq 143 ]] || { bad "SIGTERM exit $rc, want 143"; cat "$WORK/term.err"; }
grep -q "Interrupted" "$WORK/term/table1.md" 2>/dev/null || bad "SIGTERM left no marked table1.md"
rows=$(($(wc -l <"$WORK/term/episodes.csv" 2>/dev/null || echo 1) - 1))
[[ $rows -ge 1 && $rows -lt 100000 ]] || bad "SIGTERM kept $rows episodes, want the finished ones (1..99999)"
# The lock is released on exit: the folder can be used again.
"$BENCH" "${COMMON[@]}" --quiet "${TINY[@]}" --out "$WORK/term" >/dev/null 2>&1 || bad "lock not released after exit"

# 10. docs/telemetry.md documents wdt_bench's telemetry options as the binary has them.
"$BENCH" --help >"$WORK/help.txt" 2>&1
doc_opts=$(sed -n '/^## Options (wdt_bench)/,/^## /p' "$SRC/docs/telemetry.md" | grep -o '^| `--[a-z-]*' | sed 's/^| `//')
[[ -n "$doc_opts" ]] || bad "docs/telemetry.md has no wdt_bench option table"
for o in $doc_opts; do grep -q -- "$o " "$WORK/help.txt" || bad "docs/telemetry.md documents $o, which wdt_bench lacks"; done
default=$(grep -o -- '--lcm-step-every INT=[0-9]*' "$WORK/help.txt" | sed 's/.*=//')
grep -q -- "--lcm-step-every N\` | .*(default $default;" "$SRC/docs/telemetry.md" || bad "docs/telemetry.md: --lcm-step-every default is not $default"

[[ $fail -eq 0 ]] && echo "wdt_bench hardening: all checks passed"
exit $fail
