#!/usr/bin/env bash
# gaitlab-cli end to end: JSON on stdout for good input, exit 2 with one "error: ..." line on
# stderr for bad input, exit 3 with the JSON still printed for a diverged run.
set -u
. "$(dirname "$0")/clitesting.sh" "$1"

expect_refused learn --method xyz
expect_refused learn --dphi 3.5
expect_refused learn --dphi nan
expect_refused learn --iterations -3
expect_refused learn --set nosuch=1
expect_refused learn --set mu=1e9
expect_refused bench --cpgs -4
expect_refused nonsense
# SPEC §12: bodies, gaits, theta and failed legs.
expect_refused learn --legs 5
expect_refused learn --legs 10
expect_refused learn --theta 7
expect_refused learn --theta -0.1
expect_refused learn --theta 2pi
expect_refused learn --legs 6 --gait bound
expect_refused learn --legs 8 --gait tripod
expect_refused learn --gait gallop
expect_refused learn --gait tripod --dphi 1
expect_refused learn --fail-leg 7
expect_refused learn --legs 4 --fail-leg 5
expect_refused learn --fail-leg 0
expect_refused learn --legs 4 --fail-leg 1 --fail-leg 2 --fail-leg 3 --fail-leg 4
expect_refused learn --fail-at 100
expect_refused learn --fail-leg 2 --fail-at 30000 --iterations 20000
expect_refused sweep --dphi 1:2:1 --theta 0:7:1
expect_refused bench --legs 5
expect_refused bench --fail-leg 1
expect_refused bench --gait tripod

"$cli" learn --method plm --dphi transition --seed 3 --iterations 20000 \
    --trace "$work/trace.csv" --every 100 >"$work/out" 2>"$work/err"
rc=$?
[ $rc -eq 0 ] || fail "learn exit $rc: $(cat "$work/err")"
for key in method dphi seed iterations period '"a"' started gait_error gait_error_mirrored \
    correct legs phase target amplitude '"m"'; do
    grep -q "$key" "$work/out" || fail "learn JSON lacks $key"
done
grep -q '"correct": true' "$work/out" || fail "PLM transition seed 3 is not correct"
[ "$(wc -l <"$work/trace.csv")" -eq 202 ] || fail "trace rows: $(wc -l <"$work/trace.csv") (want 202)"
head -1 "$work/trace.csv" | grep -q '^iteration,time,' || fail "trace header"

# A step too large for the CPG: the run diverges, reports it and exits 3.
"$cli" learn --method plm --dphi tripod --iterations 5000 --set dt=0.5 --set gamma=0.01 \
    >"$work/out" 2>"$work/err"
rc=$?
[ $rc -eq 3 ] || fail "diverged run exit $rc (want 3)"
grep -q '"diverged"' "$work/out" || fail "diverged JSON lacks 'diverged'"
grep -q '"quantity"' "$work/out" || fail "diverged JSON lacks the quantity"

"$cli" bench --method snm --cpgs 4 --iterations 100 >"$work/out" 2>"$work/err" || fail "bench exit"
for key in seconds ns_per_cpg_step cpgs iterations; do
    grep -q "$key" "$work/out" || fail "bench JSON lacks $key"
done

# An octopod's wave, and a hexapod that loses leg 2 at 8000 while learning the tripod.
"$cli" learn --legs 8 --gait wave --seed 2 --iterations 20000 >"$work/out" 2>"$work/err" ||
    fail "octopod learn exit: $(cat "$work/err")"
grep -q '"leg_count": 8' "$work/out" || fail "octopod JSON lacks leg_count 8"
grep -q '"leg": 8' "$work/out" || fail "octopod JSON lacks leg 8"
grep -q '"correct": true' "$work/out" || fail "octopod wave seed 2 is not correct"
"$cli" learn --gait tripod --fail-leg 2 --fail-at 8000 --iterations 20000 >"$work/out" \
    2>"$work/err" || fail "failed-leg learn exit: $(cat "$work/err")"
for key in '"failed_legs"' '"adapted"' '"statically_stable": true' '"failed": true' '"theta"'; do
    grep -q "$key" "$work/out" || fail "failed-leg JSON lacks $key"
done
grep -q '^adapted: ' "$work/err" || fail "no adaptation message on stderr"
# A quadruped that lost a leg has no statically stable gait: said in the JSON and on stderr.
"$cli" learn --legs 4 --gait walk --fail-leg 3 --iterations 2000 >"$work/out" 2>"$work/err" ||
    fail "quadruped learn exit: $(cat "$work/err")"
grep -q '"stable_gait_exists": false' "$work/out" || fail "quadruped JSON claims a stable gait"
grep -q '^warning: no statically stable gait' "$work/err" || fail "no warning for the quadruped"
# sweep over both angles: rows gain theta.
"$cli" sweep --legs 4 --dphi pi/2:pi:pi/2 --theta 0:pi:pi --seeds 1:2 --iterations 500 \
    >"$work/out" 2>"$work/err" || fail "sweep --theta exit: $(cat "$work/err")"
head -1 "$work/out" | grep -q '^dphi,theta,seed,' || fail "sweep header lacks theta"
[ "$(grep -vc '^#' "$work/out")" -eq 9 ] || fail "sweep rows: $(grep -vc '^#' "$work/out") (want 1 + 8)"

finish "gaitlab-cli contract"
