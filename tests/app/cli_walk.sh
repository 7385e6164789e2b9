#!/usr/bin/env bash
# gaitlab-cli walk end to end (SPEC §11): the JSON keys, a disabled leg in the report, the
# trace, and exit 2 with one "error: ..." line for bad walk arguments.
set -u
. "$(dirname "$0")/clitesting.sh" "$1"

expect_refused walk --dphi wave --step-length 0.5
expect_refused walk --dphi wave --step-length abc
expect_refused walk --dphi wave --disable-leg 7
expect_refused walk --dphi wave --disable-leg 0
expect_refused walk --dphi wave --seconds -1
expect_refused walk --dphi wave --trace /nonexistent-dir/trace.csv

"$cli" walk --method plm --dphi tripod --seed 1 --iterations 20000 --seconds 10 \
    --disable-leg 5 --trace "$work/walk.csv" >"$work/out" 2>"$work/err"
rc=$?
[ $rc -eq 0 ] || fail "walk exit $rc: $(cat "$work/err")"
for key in distance speed heading_drift_deg min_stability_margin unstable_fraction steps \
    disabled_legs legs_never_down method dphi seed step_length; do
    grep -q "\"$key\"" "$work/out" || fail "walk JSON lacks $key"
done
python3 - "$work/out" <<'PY' || fail "walk JSON values"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["disabled_legs"] == [5], j["disabled_legs"]
assert j["legs_never_down"] == [5], j["legs_never_down"]
assert len(j["steps"]) == 6 and j["steps"][4] == 0 and min(j["steps"][:4]) >= 3, j["steps"]
assert j["distance"] > 0.2, j["distance"]
assert abs(j["heading_drift_deg"]) < 10
PY
# header + initial row + 1000 iterations
[ "$(wc -l <"$work/walk.csv")" -eq 1002 ] || fail "trace rows: $(wc -l <"$work/walk.csv")"
head -1 "$work/walk.csv" | grep -q '^iteration,time,x,y,heading,.*foot6_stance$' || fail "trace header"

"$cli" walk --dphi wave --seconds 5 --ideal >"$work/out" 2>"$work/err" || fail "ideal walk exit"
grep -q '"gait": "ideal"' "$work/out" || fail "ideal walk not reported as ideal"

finish "gaitlab-cli walk"
