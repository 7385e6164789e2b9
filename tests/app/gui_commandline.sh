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
# SPEC §12: the window takes the body, the gait family and lost legs as gaitlab-cli does.
expect_refused --screenshot "$work/s.png" --legs 5
expect_refused --screenshot "$work/s.png" --legs 6 --gait bound
expect_refused --screenshot "$work/s.png" --gait tripod --dphi 1
expect_refused --screenshot "$work/s.png" --theta 7
expect_refused --screenshot "$work/s.png" --fail-leg 7
expect_refused --screenshot "$work/s.png" --fail-leg 2 --fail-leg 2
expect_refused --screenshot "$work/s.png" --legs 4 --fail-leg 1 --fail-leg 2 --fail-leg 3 \
    --fail-leg 4
expect_refused --screenshot "$work/s.png" --fail-at 100
[ ! -e "$work/s.png" ] || fail "a refused body wrote a file"
"$cli" --screenshot "$work/octopod.png" --legs 8 --gait wave --fail-leg 5 --fail-at 1000 \
    --iterations 2000 --size 1024x700 >"$work/out" 2>"$work/err" ||
    fail "octopod screenshot: $(cat "$work/err")"
[ -s "$work/octopod.png" ] || fail "octopod screenshot missing"

mkfifo "$work/fifo"
expect_refused --screenshot "$work/fifo" --iterations 0 --size 640x480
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

# Issue 11: sizes below the window's minimum and above the maximum are refused with the limit
# named; the image format comes from the suffix; --record checks its options before work.
expect_refused --screenshot "$work/s.png" --size 200x200
grep -q "minimum 640x480" "$work/err" || fail "--size 200x200: $(cat "$work/err")"
expect_refused --screenshot "$work/s.png" --size 10x10
grep -q "minimum 640x480" "$work/err" || fail "--size 10x10: $(cat "$work/err")"
expect_refused --screenshot "$work/s.png" --size 99999x99999
grep -q "maximum 8192x8192" "$work/err" || fail "--size 99999x99999: $(cat "$work/err")"
expect_refused --screenshot "$work/v.bmp" --iterations 0
expect_refused --record "$work/v.avi" --seconds 1
expect_refused --record "$work/v.gif" --seconds 0
expect_refused --record "$work/v.gif" --seconds 1 --view nothing
expect_refused --seconds 1
[ ! -e "$work/v.bmp" ] && [ ! -e "$work/v.gif" ] || fail "a refused run wrote a file"

"$cli" --screenshot "$work/v.jpg" --iterations 100 --size 1024x700 >"$work/out" 2>"$work/err" ||
    fail "jpeg screenshot: $(cat "$work/err")"
head -c 3 "$work/v.jpg" | od -An -tx1 | grep -q "ff d8 ff" || fail "--screenshot v.jpg is not JPEG"
"$cli" --screenshot "$work/v.svg" --iterations 100 --size 1024x700 >"$work/out" 2>"$work/err" ||
    fail "svg screenshot: $(cat "$work/err")"
grep -q "<svg" "$work/v.svg" || fail "--screenshot v.svg is not SVG"
"$cli" --record "$work/v.gif" --seconds 0.5 --view pulses --iterations 200 --size 1024x700 \
    >"$work/out" 2>"$work/err" || fail "--record: $(cat "$work/err")"
head -c 6 "$work/v.gif" | grep -q "GIF89a" || fail "--record v.gif is not a GIF"
grep -q "100%" "$work/err" || fail "--record showed no progress: $(cat "$work/err")"

# --help and --screenshot need no display and no QT_QPA_PLATFORM from the user.
env -u QT_QPA_PLATFORM -u DISPLAY -u WAYLAND_DISPLAY "$cli" --help >"$work/out" 2>"$work/err" ||
    fail "headless --help: exit $? $(cat "$work/err")"
grep -q -- "--record" "$work/out" || fail "--help does not list --record"
env -u QT_QPA_PLATFORM -u DISPLAY -u WAYLAND_DISPLAY "$cli" --screenshot "$work/h.png" \
    --iterations 10 --size 1024x700 >"$work/out" 2>"$work/err" ||
    fail "headless --screenshot: exit $? $(cat "$work/err")"
[ -s "$work/h.png" ] || fail "headless --screenshot wrote nothing"

finish "gaitlab command line"
