#!/usr/bin/env bash
# Telemetry over real UDP multicast (udpm, ttl=0), confined to a network namespace of this test's
# own: nothing leaves the host, nothing reaches the host's other interfaces.
#   udpm_netns_test.sh WDT_LCM_ECHO TELEMETRY_UDPM_PUBLISHER
# 1. In a fresh namespace whose loopback has no multicast route, the publisher must fail with a
#    one-line "cannot initialise LCM" error (the case apps turn into a warning).
# 2. With `ip route add 224.0.0.0/4 dev lo`, wdt_lcm_echo (URL taken from LCM_DEFAULT_URL) must
#    receive exactly the progress/episode/step counts the publisher sent from 3 threads with
#    step_every = 3.
# Exits 77 (ctest SKIP_RETURN_CODE) when not root or network namespaces are unavailable.
set -euo pipefail

readonly SKIP=77
echo_bin=${1:?usage: $0 WDT_LCM_ECHO TELEMETRY_UDPM_PUBLISHER}
pub_bin=${2:?usage: $0 WDT_LCM_ECHO TELEMETRY_UDPM_PUBLISHER}

if [[ $(id -u) -ne 0 ]]; then
  echo "SKIP: needs root to create a network namespace (ip netns add)"
  exit $SKIP
fi
if ! command -v ip >/dev/null 2>&1; then
  echo "SKIP: 'ip' (iproute2) not found"
  exit $SKIP
fi

ns="wdt-test-$$"
tmp=$(mktemp -d)
echo_pid=""
cleanup() {
  if [[ -n $echo_pid ]]; then kill "$echo_pid" 2>/dev/null || true; fi
  ip netns del "$ns" 2>/dev/null || true
  rm -rf "$tmp"
}
trap cleanup EXIT

if ! ip netns add "$ns" 2>"$tmp/netns.err"; then
  echo "SKIP: network namespaces unavailable: $(head -n1 "$tmp/netns.err")"
  exit $SKIP
fi
in_ns() { ip netns exec "$ns" "$@"; }
in_ns ip link set lo up

url="udpm://239.255.76.67:7667?ttl=0"
episodes=12 steps=30 every=3 threads=3 pause_us=200

# 1. No multicast route yet: LCM cannot be initialised, and the error is one line.
set +e
in_ns "$pub_bin" "$url" 1 1 1 1 0 >"$tmp/noroute.out" 2>"$tmp/noroute.err"
rc=$?
set -e
if [[ $rc -ne 3 ]]; then
  echo "FAIL: without a multicast route the publisher exited $rc, expected 3"
  cat "$tmp/noroute.out" "$tmp/noroute.err"
  exit 1
fi
if ! grep -q "^telemetry_udpm_publisher: error: .*cannot initialise LCM on 'udpm://" "$tmp/noroute.err"; then
  echo "FAIL: no one-line 'cannot initialise LCM' error without a route:"
  cat "$tmp/noroute.err"
  exit 1
fi
echo "ok: without a multicast route: $(grep '^telemetry_udpm_publisher' "$tmp/noroute.err")"

# 2. With the route on lo: publish and receive.
in_ns ip route add 224.0.0.0/4 dev lo
per_episode=$(( (steps + every - 1) / every ))
expect_step=$(( episodes * per_episode ))
expect_total=$(( episodes + episodes + expect_step ))

LCM_DEFAULT_URL="$url" in_ns "$echo_bin" --quiet --count "$expect_total" --timeout 30 \
  --ready-file "$tmp/ready" >"$tmp/echo.out" 2>"$tmp/echo.err" &
echo_pid=$!
for _ in $(seq 100); do
  [[ -e $tmp/ready ]] && break
  if ! kill -0 "$echo_pid" 2>/dev/null; then break; fi
  sleep 0.1
done
if [[ ! -e $tmp/ready ]]; then
  echo "FAIL: wdt_lcm_echo did not subscribe"
  cat "$tmp/echo.out" "$tmp/echo.err"
  exit 1
fi

in_ns "$pub_bin" "$url" "$episodes" "$steps" "$every" "$threads" "$pause_us" >"$tmp/pub.out"
set +e
wait "$echo_pid"
echo_rc=$?
set -e
echo_pid=""
sent=$(cat "$tmp/pub.out")
received=$(tail -n1 "$tmp/echo.out")
echo "publisher: $sent"
echo "receiver:  $received"
if [[ $echo_rc -ne 0 ]]; then
  echo "FAIL: wdt_lcm_echo exited $echo_rc"
  cat "$tmp/echo.err"
  exit 1
fi
want_sent="sent progress=$episodes episode=$episodes step=$expect_step failed=0"
want_received="received progress=$episodes episode=$episodes step=$expect_step undecodable=0"
if [[ $sent != "$want_sent" ]]; then
  echo "FAIL: publisher counters: expected '$want_sent'"
  exit 1
fi
if [[ $received != "$want_received" ]]; then
  echo "FAIL: receiver counts: expected '$want_received'"
  exit 1
fi
echo "ok: $expect_total messages over udpm in namespace $ns"
