#!/usr/bin/env bash
# gaitlab's own command line (issue 10): bad options exit 2 with one "error:" line like the
# CLI, --size and --iterations have documented maxima, and --screenshot goes through the one
# save path (a FIFO is never replaced, a full disk keeps the old file and names the reason).
set -u
. "$(dirname "$0")/clitesting.sh" "$1"
mkdir -m 700 "$work/runtime"
export QT_QPA_PLATFORM=offscreen XDG_CONFIG_HOME="$work/config" XDG_DATA_HOME="$work/data" \
    XDG_RUNTIME_DIR="$work/runtime"
# An accepted command line opens the window and waits: bounded, so that a regression fails
# instead of hanging.
printf '#!/bin/sh\nexec timeout 30 "%s" "$@"\n' "$cli" >"$work/gaitlab"
chmod +x "$work/gaitlab"
cli=$work/gaitlab

expect_refused --no-such-option
expect_refused --seed 1 --seed 2
expect_refused --seed -1
expect_refused --seed 18446744073709551616
expect_refused --iterations 100
expect_refused --screenshot "$work/s.png" --size 99999x99999
expect_refused --screenshot "$work/s.png" --size 46341x46341
expect_refused --screenshot "$work/s.png" --size 8193x600
expect_refused --screenshot "$work/s.png" --iterations 10000000001
[ ! -e "$work/s.png" ] || fail "a refused screenshot wrote a file"

mkfifo "$work/fifo"
expect_refused --screenshot "$work/fifo" --iterations 0 --size 400x300
grep -q "^error: $work/fifo is not a regular file$" "$work/err" || fail "fifo: $(cat "$work/err")"
[ -p "$work/fifo" ] || fail "--screenshot replaced the FIFO"

printf 'old\n' >"$work/shot.png"
(
    trap '' XFSZ
    ulimit -f 8
    exec "$cli" --screenshot "$work/shot.png" --iterations 0 --size 1200x800
) >"$work/out" 2>"$work/err"
rc=$?
[ $rc -eq 2 ] || fail "full disk screenshot: exit $rc (want 2)"
grep -q "^error: cannot write $work/shot.png: File too large$" "$work/err" ||
    fail "full disk screenshot message: $(cat "$work/err")"
[ "$(cat "$work/shot.png")" = old ] || fail "full disk: the old screenshot was not kept"

"$cli" --screenshot "$work/shot.png" --iterations 100 --size 640x480 >"$work/out" 2>"$work/err"
rc=$?
[ $rc -eq 0 ] || fail "screenshot exit $rc: $(cat "$work/err")"
tail -c 8 "$work/shot.png" | od -An -c | grep -q 'I   E   N   D' || fail "no PNG end marker"

finish "gaitlab command line"
