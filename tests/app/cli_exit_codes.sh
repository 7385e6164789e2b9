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

finish "gaitlab-cli contract"
