#!/usr/bin/env bash
# The twin's own tools against bad command lines (docs/errors.md): numeric options out of range
# and parse errors end with exit 2 and one line "<tool>: error: ..."; wdt_trace refuses a target
# outside the floor and a folder given as a map, and warns once about an unwritable field cache.
# Arguments: <work dir> <source dir> then tool=path pairs (tools that are not built are skipped).
set -u
WORK="$1"; SRC="$2"; shift 2
declare -A TOOL
for kv in "$@"; do [[ -n "${kv#*=}" ]] && TOOL[${kv%%=*}]="${kv#*=}"; done
rm -rf "$WORK"; mkdir -p "$WORK"
fail=0
bad() { echo "FAIL: $*"; fail=1; }
expect_error() {  # expect_error <tool> <fragment> <args...>
  local tool="$1" frag="$2"; shift 2
  [[ -n "${TOOL[$tool]:-}" ]] || return 0
  # Address space capped: a tool that did start threads for --threads -1 fails fast, not the host.
  (ulimit -v 8000000; exec timeout 60 "${TOOL[$tool]}" "$@") >"$WORK/out.txt" 2>"$WORK/err.txt"
  local rc=$?
  if [[ $rc -ne 2 ]]; then bad "$tool '$*' exited $rc, want 2"; cat "$WORK/err.txt"; return; fi
  if [[ $(wc -l <"$WORK/err.txt") -ne 1 ]]; then bad "$tool '$*' printed not one line:"; cat "$WORK/err.txt"; return; fi
  grep -qF -- "$tool: error: $frag" "$WORK/err.txt" || { bad "$tool '$*' error lacks '$tool: error: $frag':"; cat "$WORK/err.txt"; }
}

# A one-room map whose target 2 lies outside the floor.
sed -e "s#^mesh: room.obj#mesh: $SRC/tests/data/scene/room.obj#" -e 's/{id: 2, x: 0.6, y: 2.4}/{id: 2, x: 50, y: 50}/' \
  "$SRC/tests/data/scene/room.yaml" >"$WORK/room.yaml"
mkdir -p "$WORK/folder.yaml"

# --threads -1 must never reach the thread pool (it once started threads without end).
expect_error wdt_trace "--threads: must be in 0..256 (got -1)" "$WORK/room.yaml" --threads -1 --out "$WORK/t"
expect_error wdt_trace "--target: must be in 1..10000 (got -2)" "$WORK/room.yaml" --target -2 --out "$WORK/t"
expect_error wdt_trace "--rays: must be in 16..100000000 (got 5)" "$WORK/room.yaml" --rays 5 --out "$WORK/t"
expect_error wdt_trace "--depth: must be in 0..6 (got 7)" "$WORK/room.yaml" --depth 7 --out "$WORK/t"
expect_error wdt_trace "The following argument was not expected: --bogus" "$WORK/room.yaml" --bogus
expect_error wdt_trace "Could not convert" "$WORK/room.yaml" --threads two
expect_error wdt_trace "$WORK/room.yaml: targets (id 2): target (50.000000, 50.000000) is outside the floor" \
  "$WORK/room.yaml" --target 2 --out "$WORK/t"
expect_error wdt_trace "$WORK/folder.yaml: is a folder, not a map file" "$WORK/folder.yaml" --out "$WORK/t"
expect_error wdt_trace "$WORK: is a folder, not a map" "$WORK" --out "$WORK/t"
expect_error wdt_trace "--out: must not be empty" "$WORK/room.yaml" --out ""
echo "a file" >"$WORK/a_file"
expect_error wdt_trace "$WORK/a_file/sub: --out: cannot create the folder" "$WORK/room.yaml" --out "$WORK/a_file/sub"
if [[ -n "${TOOL[wdt_trace]:-}" ]]; then
  # A field cache that cannot be written: one warning, the pictures anyway.
  "${TOOL[wdt_trace]}" "$WORK/room.yaml" --target 1 --threads 2 --cache "$WORK/a_file" --out "$WORK/t" \
    >"$WORK/trace.txt" 2>&1
  rc=$?; [[ $rc -eq 0 ]] || { bad "wdt_trace with a file as the cache exited $rc"; cat "$WORK/trace.txt"; }
  [[ $(grep -c "field cache not written" "$WORK/trace.txt") -eq 1 ]] || { bad "want one cache warning"; cat "$WORK/trace.txt"; }
  [[ -s "$WORK/t/room1_snr.png" ]] || bad "wdt_trace wrote no picture with an unwritable cache"
fi

expect_error wdt_mapgen "--seed: must be in 0..9223372036854775807 (got -1)" --topology l_shape --seed -1 --out "$WORK/m"
expect_error wdt_mapgen "The following argument was not expected: --bogus" --bogus
expect_error wdt_targets "--threads: must be in 0..256 (got -1)" --maps A --maps-dir "$WORK/m" --threads -1
expect_error wdt_targets "Could not convert" --threads x
expect_error wdt_lcm_echo "--count: must be in 0..1000000000000 (got -1)" --count -1 --lcm memq://
expect_error wdt_lcm_echo "--timeout: must be in 0..1e+07 (got -5)" --timeout -5 --lcm memq://
expect_error wdt_lcm_echo "The following argument was not expected: --bogus" --bogus

[[ $fail -eq 0 ]] && echo "tools CLI: all checks passed"
exit $fail
