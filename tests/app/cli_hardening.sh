#!/usr/bin/env bash
# gaitlab-cli against hostile surroundings (issue 10): devices and FIFOs are never replaced,
# a full disk or a failing stdout is an error that keeps the old file, every sweep ends, and
# absurd amounts of work are refused up front.
set -u
. "$(dirname "$0")/clitesting.sh" "$1"

# 1. A trace onto something that is not a regular file is refused and the thing stays.
mkfifo "$work/fifo"
expect_refused learn --iterations 10 --trace "$work/fifo"
grep -q "^error: $work/fifo is not a regular file$" "$work/err" || fail "fifo: $(cat "$work/err")"
[ -p "$work/fifo" ] || fail "learn --trace replaced the FIFO"
expect_refused walk --iterations 10 --seconds 1 --trace "$work/fifo"
[ -p "$work/fifo" ] || fail "walk --trace replaced the FIFO"
expect_refused learn --iterations 10 --trace "$work"
[ -d "$work" ] || fail "learn --trace replaced a folder"

# 3. A full disk (a file-size limit of 24 KiB) keeps the old trace and exits 2 naming why.
printf 'old\n' >"$work/trace.csv"
(
    trap '' XFSZ
    ulimit -f 24
    exec "$cli" learn --iterations 20000 --trace "$work/trace.csv" --every 10
) >"$work/out" 2>"$work/err"
rc=$?
[ $rc -eq 2 ] || fail "full disk: exit $rc (want 2)"
grep -q "^error: cannot write $work/trace.csv: File too large$" "$work/err" ||
    fail "full disk message: $(cat "$work/err")"
[ "$(cat "$work/trace.csv")" = old ] || fail "full disk: the old trace was not kept"
[ ! -s "$work/out" ] || fail "full disk: JSON printed for a failed run"
[ "$(find "$work" -name 'trace.csv?*' | wc -l)" -eq 0 ] || fail "full disk: temporary file left"

# ... and with no room at all, the reason is still the system's, not "Unknown error".
# (stderr through a pipe: a file would be under the same limit)
(
    trap '' XFSZ
    ulimit -f 0
    exec "$cli" learn --iterations 100 --trace "$work/trace.csv" 2>&1 >/dev/null
) | cat >"$work/err"
rc=${PIPESTATUS[0]}
[ $rc -eq 2 ] || fail "no room: exit $rc (want 2)"
grep -q "^error: cannot write $work/trace.csv: File too large$" "$work/err" ||
    fail "no room message: $(cat "$work/err")"
[ "$(cat "$work/trace.csv")" = old ] || fail "no room: the old trace was not kept"

# 3. stdout that cannot be written is an error too.
"$cli" learn --iterations 100 >/dev/full 2>"$work/err"
rc=$?
[ $rc -eq 2 ] || fail "learn >/dev/full: exit $rc (want 2)"
grep -q '^error: cannot write to standard output: No space left on device$' "$work/err" ||
    fail "stdout message: $(cat "$work/err")"
"$cli" sweep --dphi 1:1:1 --seeds 1:2 --iterations 100 >/dev/full 2>"$work/err"
[ $? -eq 2 ] || fail "sweep >/dev/full does not exit 2"

# 2. Every lane diverges: the sweep still ends and writes diverged rows.
timeout 30 "$cli" sweep --method snm --set dt=0.5 --dphi 1:1:1 --seeds 1:1 --iterations 1 \
    >"$work/out" 2>"$work/err"
rc=$?
[ $rc -eq 0 ] || fail "all-diverged sweep: exit $rc (124 = it never ended)"
grep -q '^1,3.141592653589793,1,0,0,.*,1$' "$work/out" || fail "all-diverged sweep row: $(cat "$work/out")"
timeout 30 "$cli" sweep --method plm --set dt=0.5 --dphi 1:2:0.5 --seeds 1:20 --iterations 3000 \
    >"$work/out" 2>"$work/err"
[ $? -eq 0 ] || fail "all-diverged sweep of 3 x 20 did not end"
[ "$(grep -c ',1$' "$work/out")" -eq 60 ] || fail "all-diverged sweep: not 60 diverged rows"
# ... and bench says that its instances diverged instead of timing them silently.
"$cli" bench --method snm --set dt=0.5 --cpgs 4 --iterations 100 >"$work/out" 2>"$work/err"
rc=$?
[ $rc -eq 3 ] || fail "diverged bench: exit $rc (want 3)"
grep -q '"instances": 4' "$work/out" || fail "diverged bench JSON: $(cat "$work/out")"
grep -q '^error: 4 of 4 instances diverged' "$work/err" || fail "bench: $(cat "$work/err")"

# 6. Long runs say how far they are: walk (learning, then walking) prints progress.
"$cli" walk --iterations 1000000 --seconds 1 >"$work/out" 2>"$work/err"
[ $? -eq 0 ] || fail "walk of 1e6 iterations: $(cat "$work/err")"
grep -q '^progress: 100%' "$work/err" || fail "walk shows no progress: $(cat "$work/err")"
# ... and absurd work is refused up front, naming the estimate.
expect_refused sweep --dphi 0.1:3.1:0.0003 --seeds 0:99999 --iterations 10000000000
grep -q 'instance-iterations is more than the limit of 1e+11' "$work/err" ||
    fail "work limit message: $(cat "$work/err")"

finish "gaitlab-cli hardening"
