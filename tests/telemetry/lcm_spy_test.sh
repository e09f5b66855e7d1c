#!/usr/bin/env bash
# tools/lcm-spy for real: lcm-spy's window on a virtual X display (Xvfb), fed by a real wdt_bench
# run over udpm (ttl=0) inside a network namespace of this test's own (as udpm_netns_test.sh).
#   lcm_spy_test.sh SOURCE_DIR BUILD_DIR WDT_BENCH WDT_LCM_ECHO JAVAC JAR PNG_OUT
# Checks that
#  - without a multicast route the launcher refuses with a one-line error and exit code 2;
#  - lcm-spy loads exactly WDT's types ("Found <number of lcmtypes/*.lcm> LCM types") and the
#    test's table probe plugin (tests/telemetry/SpyTableProbe.java, put on CLASSPATH);
#  - its channel table shows WDT_PROGRESS, WDT_EPISODE, WDT_STEP with their decoded types, none
#    undecodable, and exactly the episodes and steps that the same run logged to file:// holds;
#  - lcm-logplayer replays that log into lcm-spy (the counts double);
#  - it is still running a few seconds after the run, with the WDT_EPISODE viewer open;
#  - a screenshot of the display is a real picture (many colours), kept at PNG_OUT.
# Exits 77 (ctest SKIP_RETURN_CODE) when a tool is missing (Xvfb, java, ImageMagick's import)
# or network namespaces are unavailable (not root).
set -euo pipefail

readonly SKIP=77
src=${1:?usage: $0 SOURCE_DIR BUILD_DIR WDT_BENCH WDT_LCM_ECHO JAVAC JAR PNG_OUT}
build=$2 bench=$3 echo_bin=$4 javac_bin=$5 jar_bin=$6 png_out=$7
here=$(cd "$(dirname "$0")" && pwd)

skip() { echo "SKIP: $*"; exit $SKIP; }
for tool in Xvfb java import identify ip lcm-logplayer; do
  command -v "$tool" >/dev/null 2>&1 ||
    skip "'$tool' not found (tools/setup/apt-packages.txt: xvfb, default-jdk-headless, imagemagick, iproute2, liblcm-bin)"
done
[[ $(id -u) -eq 0 ]] || skip "needs root to create a network namespace (ip netns add)"

ns="wdt-spy-$$"
tmp=$(mktemp -d)
xvfb_pid="" spy_pid=""
stop() {  # stop PID: TERM, then KILL after 3 s
  [[ -n $1 ]] || return 0
  kill "$1" 2>/dev/null || return 0
  for _ in $(seq 30); do kill -0 "$1" 2>/dev/null || return 0; sleep 0.1; done
  kill -9 "$1" 2>/dev/null || true
}
cleanup() {
  stop "$spy_pid"
  stop "$xvfb_pid"
  ip netns del "$ns" 2>/dev/null || true
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*"
  for f in spy.out spy.err bench.err; do
    [[ -s $tmp/$f ]] && { echo "--- $f"; tail -n 40 "$tmp/$f"; }
  done
  exit 1
}
# wait_for SECONDS COMMAND...: polls COMMAND every 0.2 s.
wait_for() {
  local deadline=$((SECONDS + $1)); shift
  until "$@"; do ((SECONDS < deadline)) || return 1; sleep 0.2; done
}

if ! ip netns add "$ns" 2>"$tmp/netns.err"; then
  skip "network namespaces unavailable: $(head -n1 "$tmp/netns.err")"
fi
in_ns() { ip netns exec "$ns" "$@"; }
in_ns ip link set lo up
url="udpm://239.255.76.67:7667?ttl=0"
export WDT_BUILD=$build

# A virtual display; -displayfd lets Xvfb pick a free display number and tell it.
ip netns exec "$ns" Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp 3>"$tmp/display" 2>"$tmp/xvfb.err" &
xvfb_pid=$!
wait_for 20 grep -qs '[0-9]' "$tmp/display" || fail "Xvfb did not start: $(tail -n 3 "$tmp/xvfb.err")"
export DISPLAY=":$(tr -dc '0-9' <"$tmp/display")"
echo "ok: Xvfb on $DISPLAY"

# 1. No multicast route yet: a one-line error, exit 2 (instead of an empty window).
set +e
in_ns "$src/tools/lcm-spy" --lcm-url="$url" >"$tmp/noroute.out" 2>"$tmp/noroute.err"
rc=$?
set -e
[[ $rc -eq 2 ]] || fail "without a multicast route tools/lcm-spy exited $rc, want 2: $(cat "$tmp/noroute.err")"
[[ $(wc -l <"$tmp/noroute.err") -eq 1 ]] && grep -q "^tools/lcm-spy: no route to the multicast group" "$tmp/noroute.err" ||
  fail "no one-line 'no route' error: $(cat "$tmp/noroute.err")"
echo "ok: without a route: $(cat "$tmp/noroute.err")"
in_ns ip route add 224.0.0.0/4 dev lo

# 2. lcm-spy with the table probe plugin on CLASSPATH, opening the WDT_EPISODE viewer.
mkdir -p "$tmp/probe"
"$javac_bin" -nowarn -cp /usr/share/java/lcm.jar -d "$tmp/probe" "$here/SpyTableProbe.java"
"$jar_bin" cf "$tmp/probe.jar" -C "$tmp/probe" .
# (ip netns exec and the launcher exec, so $! is java's own process id.)
CLASSPATH="$tmp/probe.jar" WDT_SPY_PROBE_OPEN=WDT_EPISODE \
  ip netns exec "$ns" "$src/tools/lcm-spy" --lcm-url="$url" >"$tmp/spy.out" 2>"$tmp/spy.err" &
spy_pid=$!
# Spy subscribes before it looks for plugins, so "Found N plugins" means it is listening.
wait_for 60 grep -q "^Found [0-9]* plugins" "$tmp/spy.out" || fail "lcm-spy did not start"
n_types=$(find "$src/lcmtypes" -name '*.lcm' | wc -l)
grep -qx "Found $n_types LCM types" "$tmp/spy.out" ||
  fail "lcm-spy did not load WDT's $n_types types: $(grep 'LCM types' "$tmp/spy.out" || true)"
grep -qx "Found 1 plugins" "$tmp/spy.out" || fail "the table probe plugin was not loaded"
echo "ok: lcm-spy started: $(grep -x 'Found .* LCM types' "$tmp/spy.out")"

# 3. The same small benchmark run twice: recorded to a file:// log (the reliable recording,
#    docs/telemetry.md), then live over udpm. Same seeds, same run: the log's counts are what
#    lcm-spy must show. Fields are cached in the build folder, so only the first run traces them.
mkdir -p "$build/test-cache"
bench_run() {  # bench_run OUT URL [ip netns exec NS]
  local out=$1 lcm=$2; shift 2
  timeout 240 "$@" "$bench" --maps P --targets 1,4 --seeds 1 --methods oracle --out "$out" \
    --maps-dir "$src/maps" --models-dir "$src/models" --cache-dir "$build/test-cache" \
    --no-pictures --quiet --lcm "$lcm" >"$tmp/bench.out" 2>"$tmp/bench.err" || fail "wdt_bench exited $?"
}
bench_run "$tmp/logged" "file://$tmp/run.lcmlog?mode=w"
"$echo_bin" --lcm "file://$tmp/run.lcmlog?speed=0" --quiet >"$tmp/echo.out" 2>&1 || fail "wdt_lcm_echo on the log"
counts=$(tail -n 1 "$tmp/echo.out")
episodes=$(sed -n 's/.* episode=\([0-9]*\) .*/\1/p' <<<"$counts")
steps=$(sed -n 's/.* step=\([0-9]*\) .*/\1/p' <<<"$counts")
[[ $episodes -eq 2 && $steps -gt 0 ]] || fail "the file:// log holds '$counts', want 2 episodes and steps"
echo "ok: recorded to file://: $counts"
bench_run "$tmp/live" "$url" ip netns exec "$ns"

# 4. lcm-spy's table: the three channels decoded by their types, none undecodable, and exactly the
#    log's episodes and steps. Then lcm-logplayer replays the log: the counts double.
row() { grep "^spy-table $1 " "$tmp/spy.out" | tail -n 1; }
shows() {  # shows CHANNEL TYPE COUNT ("+" for any count > 0)
  local want=$3
  [[ $want == + ]] && want="[1-9][0-9]*"
  row "$1" | grep -Eqx "spy-table $1 $2 $want 0"
}
wait_for 10 shows WDT_EPISODE episode_t "$episodes" || fail "lcm-spy's WDT_EPISODE row: '$(row WDT_EPISODE)', want $episodes"
wait_for 5 shows WDT_STEP step_t "$steps" || fail "lcm-spy's WDT_STEP row: '$(row WDT_STEP)', want $steps"
shows WDT_PROGRESS progress_t + || fail "lcm-spy's WDT_PROGRESS row: '$(row WDT_PROGRESS)'"
echo "ok: lcm-spy decoded the live run: $(row WDT_EPISODE | cut -d' ' -f2-); $(row WDT_STEP | cut -d' ' -f2-)"
timeout 60 ip netns exec "$ns" env LCM_DEFAULT_URL="$url" lcm-logplayer -s 10 "$tmp/run.lcmlog" \
  >"$tmp/player.out" 2>&1 || fail "lcm-logplayer exited $?: $(tail -n 3 "$tmp/player.out")"
wait_for 10 shows WDT_EPISODE episode_t $((2 * episodes)) || fail "after the replay: '$(row WDT_EPISODE)'"
wait_for 5 shows WDT_STEP step_t $((2 * steps)) || fail "after the replay: '$(row WDT_STEP)'"
echo "ok: lcm-logplayer replayed the log into lcm-spy: $(row WDT_STEP | cut -d' ' -f2-)"
! grep -Eq "^spy-table .* [1-9][0-9]*$" "$tmp/spy.out" || fail "lcm-spy counted undecodable messages"
! grep -q "^spy-table .*??" "$tmp/spy.out" || fail "lcm-spy shows a channel of unknown type"
wait_for 10 grep -qx "spy-viewer WDT_EPISODE" "$tmp/spy.out" || fail "the WDT_EPISODE viewer did not open"

# 5. Still up a few seconds later, then a screenshot of the whole display.
sleep 3
kill -0 "$spy_pid" 2>/dev/null || fail "lcm-spy exited"
if grep -Eq "Exception|Error" "$tmp/spy.out" "$tmp/spy.err"; then fail "lcm-spy reported an error"; fi
mkdir -p "$(dirname "$png_out")"
import -window root "png:$png_out.tmp" || fail "import (ImageMagick) could not take a screenshot"
mv "$png_out.tmp" "$png_out"
# Non-trivial: lcm-spy's two windows on the black root give text, grid and frame colours; one
# colour (an empty or black screen) or a handful would mean no window was drawn.
colours=$(identify -format '%k' "$png_out")
brightness=$(identify -format '%[fx:int(100*mean)]' "$png_out")
echo "screenshot: $png_out ($colours colours, mean brightness $brightness%)"
((colours >= 8)) || fail "the screenshot has $colours colours: no lcm-spy window drawn"
((brightness >= 10)) || fail "the screenshot is nearly black (mean $brightness%): no lcm-spy window drawn"
echo "ok: lcm-spy showed WDT's channels"
