#!/usr/bin/env bash
# wdt_bench --shard K/N and wdt_bench merge: the merged reports of 3 parts are byte-identical to a
# single run of the same command; bad shards and bad merges give one-line errors and exit 2.
# wdt_bench --maps gen:1: a generated floor runs, is written out by --write-maps, and the written
# floor, run as a map file, gives the same episodes.
set -u
BENCH="$1"; SRC="$2"; WORK="$3"
rm -rf "$WORK"; mkdir -p "$WORK"
fail=0
common=(--maps-dir "$SRC/maps" --models-dir "$SRC/models" --cache-dir "$WORK/cache" --no-lcm --quiet)
expect_error() {  # expect_error <fragment> <args...>
  local frag="$1"; shift
  "$BENCH" "$@" >"$WORK/out.txt" 2>"$WORK/err.txt"
  local rc=$?
  if [[ $rc -ne 2 ]]; then echo "FAIL: '$*' exited $rc, want 2"; fail=1; return; fi
  if [[ $(wc -l <"$WORK/err.txt") -ne 1 ]]; then echo "FAIL: '$*' printed not one line:"; cat "$WORK/err.txt"; fail=1; return; fi
  if ! grep -q -- "$frag" "$WORK/err.txt"; then echo "FAIL: '$*' error lacks '$frag':"; cat "$WORK/err.txt"; fail=1; fi
}
expect_error "--shard: bad shard '0/3'" --maps P "${common[@]}" --shard 0/3
expect_error "--shard: bad shard '4/3'" --maps P "${common[@]}" --shard 4/3
expect_error "--shard: bad shard 'x'" --maps P "${common[@]}" --shard x
expect_error "--maps: bad generated floors 'gen:0'" --maps gen:0 "${common[@]}"
expect_error "--maps: bad generated floors 'gen:2:x'" --maps gen:2:x "${common[@]}"
expect_error "--write-maps: no generated floors" --maps P --targets 1 --seeds 1 --methods oracle "${common[@]}" \
  --write-maps "$WORK/none" --out "$WORK/none_run"

# One run, and the same command in 3 parts (oracle, WAN and V-SLAM: episodes of unequal length).
run=(--maps P --targets 1,7 --seeds 2 --methods oracle,wan,vslam "${common[@]}")
"$BENCH" "${run[@]}" --out "$WORK/single" >"$WORK/single.txt" 2>&1 || { echo "FAIL: single run"; cat "$WORK/single.txt"; fail=1; }
for k in 1 2 3; do
  "$BENCH" "${run[@]}" --shard "$k/3" --out "$WORK/part$k" >"$WORK/part$k.txt" 2>&1 ||
    { echo "FAIL: shard $k/3"; cat "$WORK/part$k.txt"; fail=1; }
  [[ -s "$WORK/part$k/records.wdts" ]] || { echo "FAIL: shard $k/3 wrote no records"; fail=1; }
done
# The parts are disjoint and cover the run: 3 methods x 2 tasks x 2 seeds = 12 episodes, 4 each.
grep -q "shard 2/3: 4 episodes" "$WORK/part2.txt" || { echo "FAIL: shard 2/3 did not run 4 episodes"; cat "$WORK/part2.txt"; fail=1; }
"$BENCH" merge "$WORK/part3" "$WORK/part1" "$WORK/part2" --out "$WORK/merged" >"$WORK/merged.txt" 2>&1 ||
  { echo "FAIL: merge"; cat "$WORK/merged.txt"; fail=1; }
diff -r "$WORK/single" "$WORK/merged" >"$WORK/diff.txt" || { echo "FAIL: merged reports differ from the single run:"; head -20 "$WORK/diff.txt"; fail=1; }
[[ -s "$WORK/merged/trajectories/P7.png" ]] || { echo "FAIL: merged run has no trajectory picture"; fail=1; }
# Tables I and II printed by the merge as by the run.
diff <(grep "^|" "$WORK/single.txt") <(grep "^|" "$WORK/merged.txt") >/dev/null || { echo "FAIL: merge printed other tables"; fail=1; }

expect_error "shard 2/3 is missing" merge "$WORK/part1" "$WORK/part3" --out "$WORK/bad"
expect_error "is also" merge "$WORK/part1" "$WORK/part1" "$WORK/part2" "$WORK/part3" --out "$WORK/bad"
"$BENCH" --maps P --targets 1 --seeds 2 --methods oracle "${common[@]}" --shard 1/3 --out "$WORK/other" >/dev/null 2>&1
expect_error "is a shard of another run" merge "$WORK/part1" "$WORK/other" "$WORK/part3" --out "$WORK/bad"
expect_error "not found" merge "$WORK/part1" "$WORK/nothing" --out "$WORK/bad"
printf 'garbage' >"$WORK/garbage.wdts"; mkdir -p "$WORK/garbage"; cp "$WORK/garbage.wdts" "$WORK/garbage/records.wdts"
expect_error "not a wdt_bench --shard records file" merge "$WORK/garbage" --out "$WORK/bad"
cp "$WORK/part2/records.wdts" "$WORK/flip.wdts"; mkdir -p "$WORK/flip"
python3 -c "import sys; b=bytearray(open(sys.argv[1],'rb').read()); b[len(b)//2]^=1; open(sys.argv[2],'wb').write(b)" \
  "$WORK/flip.wdts" "$WORK/flip/records.wdts"
expect_error "checksum mismatch" merge "$WORK/part1" "$WORK/flip" "$WORK/part3" --out "$WORK/bad"
[[ -e "$WORK/bad" ]] && { echo "FAIL: a failed merge left $WORK/bad"; fail=1; }

# A generated floor: named g<SEED>-001, run like any map, written out, and the same when re-run
# from the written map file.
gen=(--targets 1,4 --seeds 1 --methods oracle "${common[@]}")
"$BENCH" --maps gen:1:7 "${gen[@]}" --out "$WORK/gen" --write-maps "$WORK/genmaps" >"$WORK/gen.txt" 2>&1 ||
  { echo "FAIL: gen:1:7 run"; cat "$WORK/gen.txt"; fail=1; }
for f in g7-001.yaml g7-001.obj g7-001.mtl g7-001.png; do
  [[ -s "$WORK/genmaps/$f" ]] || { echo "FAIL: --write-maps did not write $f"; fail=1; }
done
grep -q "^| g7-001 | LOS" "$WORK/gen/table4.md" || { echo "FAIL: table4 lacks the per-floor rows of g7-001"; fail=1; }
[[ $(grep -c "category: los" "$WORK/genmaps/g7-001.yaml") -eq 3 && $(grep -c "category: nlos1" "$WORK/genmaps/g7-001.yaml") -eq 3 &&
   $(grep -c "category: nlos2" "$WORK/genmaps/g7-001.yaml") -eq 4 ]] || { echo "FAIL: generated floor lacks 3/3/4 categorised targets"; fail=1; }
"$BENCH" --maps "$WORK/genmaps/g7-001.yaml" "${gen[@]}" --out "$WORK/genfile" >"$WORK/genfile.txt" 2>&1 ||
  { echo "FAIL: the written floor does not run"; cat "$WORK/genfile.txt"; fail=1; }
cmp -s "$WORK/gen/episodes.csv" "$WORK/genfile/episodes.csv" || { echo "FAIL: the written floor gives other episodes"; fail=1; }
# Second run: floors and fields from the cache, identical reports.
"$BENCH" --maps gen:1:7 "${gen[@]}" --out "$WORK/gen2" >"$WORK/gen2.txt" 2>&1
grep -q "0 fields traced" "$WORK/gen2.txt" || { echo "FAIL: second gen run traced again"; cat "$WORK/gen2.txt"; fail=1; }
diff -r "$WORK/gen" "$WORK/gen2" >/dev/null || { echo "FAIL: gen:1:7 twice gives different reports"; fail=1; }

[[ $fail -eq 0 ]] && echo "wdt_bench shard/merge/gen: all checks passed"
exit $fail
