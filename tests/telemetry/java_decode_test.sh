#!/usr/bin/env bash
# The lcm-spy jar decodes what the C++ publisher writes: publish a small run into a file:// log,
# decode it with JavaDecodeCheck.java against wdt_lcmtypes.jar, compare with closed-form values.
#   java_decode_test.sh TELEMETRY_UDPM_PUBLISHER WDT_LCMTYPES_JAR LCM_JAR JAVAC JAVA
set -euo pipefail
pub_bin=$1 jar=$2 lcm_jar=$3 javac_bin=$4 java_bin=$5
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

"$pub_bin" "file://$tmp/run.lcmlog?mode=w" 2 6 3 1 0 >"$tmp/pub.out"
cp=$jar:$lcm_jar
"$javac_bin" -nowarn -cp "$cp" -d "$tmp" "$here/JavaDecodeCheck.java"
"$java_bin" -cp "$cp:$tmp" JavaDecodeCheck "$tmp/run.lcmlog" >"$tmp/java.out"
cat "$tmp/java.out"

# 2 episodes x (steps 0 and 3 of 6) + 2 episodes + 2 progress = 8 messages, in publish order.
cat >"$tmp/want" <<'WANT'
step seed=0 step=0 y=0.000 snr1=1100.0 aoa1=100.0 aod1=600.0 link=0
step seed=0 step=3 y=1.500 snr1=1103.0 aoa1=103.0 aod1=603.0 link=0
episode m0 P1 seed=0 actions=10 npl=1.2500 drift=0.5000 length=7.0000
progress 1/2 elapsed=0.500
step seed=1 step=0 y=0.000 snr1=1100.0 aoa1=100.0 aod1=600.0 link=1
step seed=1 step=3 y=1.500 snr1=1103.0 aoa1=103.0 aod1=603.0 link=1
episode m1 P2 seed=1 actions=11 npl=1.3750 drift=0.5000 length=7.0000
progress 2/2 elapsed=1.000
events 8
WANT
diff -u "$tmp/want" "$tmp/java.out"
echo "ok: the jar decodes the C++ publisher's messages"
