#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# The command-line chain of issue 4: `rimu sim lab --pty` in the background, `rimu acquire` of a short profile into a
# session, `rimu bench SESSION --scenario 6 --json -`, and a check that every filter has a finite mean KTE.
# Usage: cli_chain.sh RIMU_EXE PROFILE WORKDIR [PROTOCOL]   (PROTOCOL: auto (default) or legacy)
set -u
rimu=$1
profile=$2
work=$3
protocol=${4:-auto}

mkdir -p "$work" || exit 1
session="$work/chain-$$.session"
paths="$work/sim-paths-$$.txt"
rm -f "$session" "$session-wal" "$session-shm" "$paths"
sim_pid=""

cleanup() {
    # The simulator must not outlive the test on any exit path (success, failure, signal).
    if [ -n "$sim_pid" ]; then
        kill "$sim_pid" 2>/dev/null
        wait "$sim_pid" 2>/dev/null
    fi
    rm -f "$paths" "$session" "$session-wal" "$session-shm"
}
trap cleanup EXIT
trap 'exit 2' INT TERM HUP

fail() {
    echo "cli_chain: $*" >&2
    exit 1
}

# The simulated lab: its RIMU speaks the framed protocol; --legacy-rimu makes it a silent legacy board.
if [ "$protocol" = legacy ]; then
    "$rimu" sim lab --pty --seed 7 --legacy-rimu >"$paths" &
else
    "$rimu" sim lab --pty --seed 7 >"$paths" &
fi
sim_pid=$!

# `rimu sim` prints "jig: PATH" and "rimu: PATH" as soon as the ptys exist.
jig=""
rimu_port=""
tries=0
while [ $tries -lt 100 ]; do
    jig=$(sed -n 's/^jig: //p' "$paths")
    rimu_port=$(sed -n 's/^rimu: //p' "$paths")
    [ -n "$jig" ] && [ -n "$rimu_port" ] && break
    kill -0 "$sim_pid" 2>/dev/null || fail "rimu sim exited before printing its ports"
    sleep 0.1
    tries=$((tries + 1))
done
[ -n "$jig" ] && [ -n "$rimu_port" ] || fail "rimu sim did not print its ports within 10 s"
echo "cli_chain: simulated jig $jig, RIMU $rimu_port"

summary=$("$rimu" acquire --rimu "$rimu_port" --jig "$jig" --profile "$profile" --out "$session" --no-reset-wait \
    --connect-timeout 20) || fail "rimu acquire failed: $summary"
echo "cli_chain: $summary"
case "$summary" in
    *"completed, RIMU protocol $( [ "$protocol" = legacy ] && echo legacy || echo framed )"*) ;;
    *) fail "unexpected acquire summary (protocol $protocol): $summary" ;;
esac
[ -s "$session" ] || fail "no session file $session"

# Scenario 6 (both accelerometers and gyros, the BNO055 magnetometer): the simulated LIS3MDL has no calibration file.
json=$("$rimu" bench "$session" --scenario 6 --json -) || fail "rimu bench failed"
# Every filter's mean KTE must be a finite number (non-finite values are written as null).
if command -v jq >/dev/null 2>&1; then
    count=$(printf '%s' "$json" | jq '[.filters[] | .kte_deg.mean | select(type == "number" and . > 0 and . < 90)] | length') ||
        fail "bench output is not JSON"
    total=$(printf '%s' "$json" | jq '.filters | length')
else
    count=$(printf '%s' "$json" | python3 -c 'import json,math,sys; f=json.load(sys.stdin)["filters"]; print(sum(1 for v in f.values() if isinstance(v["kte_deg"]["mean"], (int,float)) and 0 < v["kte_deg"]["mean"] < 90))') ||
        fail "bench output is not JSON"
    total=$(printf '%s' "$json" | python3 -c 'import json,sys; print(len(json.load(sys.stdin)["filters"]))')
fi
[ "$total" -gt 0 ] || fail "bench reported no filters"
[ "$count" -eq "$total" ] || fail "$count of $total filters have a finite mean KTE: $json"
echo "cli_chain: $total filters with a finite mean KTE"
exit 0
