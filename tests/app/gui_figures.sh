#!/usr/bin/env bash
# gaitlab --figures (issue 12): without a display it picks the offscreen platform by itself,
# writes figNN.png/.svg/.txt, Table 6 and the index for a subset (--only), each PNG a PNG,
# each SVG well-formed XML, each caption with its thesis figure and numbers; bad --only is
# refused like every other option.
set -u
. "$(dirname "$0")/clitesting.sh" "$1"
mkdir -m 700 "$work/runtime"
unset QT_QPA_PLATFORM DISPLAY WAYLAND_DISPLAY
export XDG_CONFIG_HOME="$work/config" XDG_DATA_HOME="$work/data" XDG_RUNTIME_DIR="$work/runtime"

expect_refused --figures "$work/x" --only fig02
expect_refused --figures "$work/x" --only fig12,nonsense
expect_refused --only fig12
[ ! -e "$work/x" ] || fail "a refused --figures wrote something"

out=$work/figures
start=$(date +%s)
timeout 120 "$cli" --figures "$out" --only fig12,fig16,fig27,table06 --seed 3 \
    >"$work/out" 2>"$work/err"
rc=$?
[ $rc -eq 0 ] || fail "--figures exit $rc: $(cat "$work/err")"
echo "subset written in $(($(date +%s) - start)) s"
grep -q "^figures: wrote $out/index.html in " "$work/err" || fail "no summary: $(cat "$work/err")"
for id in fig12 fig16 fig27; do
    file "$out/$id.png" | grep -q 'PNG image data, 1[0-9]\{3\} x [0-9]\{3,4\}' ||
        fail "$id.png: $(file "$out/$id.png")"
    [ "$(stat -c %s "$out/$id.png")" -gt 20000 ] || fail "$id.png is tiny"
    xmllint --noout "$out/$id.svg" 2>"$work/xml" || fail "$id.svg: $(head -3 "$work/xml")"
    [ "$(xmllint --xpath 'count(//*[local-name()="path" or local-name()="polyline"])' \
        "$out/$id.svg")" -gt 20 ] || fail "$id.svg draws nothing"
    grep -q "^Mirrors: Fig. ${id#fig} of J. Feber, Self-Organizing Neural Gait Generator" \
        "$out/$id.txt" || fail "$id.txt: no citation"
    [ $id = fig12 ] || grep -q "seed 3" "$out/$id.txt" || fail "$id.txt: not seed 3"
    grep -q "$id.png" "$out/index.html" || fail "index.html lacks $id"
    grep -q "($id.png)" "$out/README.md" || fail "README.md lacks $id"
done
for id in fig01 fig11 fig14; do
    [ ! -e "$out/$id.png" ] || fail "--only wrote $id"
done
# The numbers the thesis states: a -> -1/T of the sine, stamps of 25 frames per second.
grep -q "−1/T = -0.1592" "$out/fig12.txt" || fail "fig12: no -1/T"
grep -Eq "a0 = -0.4: a = -0.15[89]" "$out/fig12.txt" || fail "fig12: a not at -1/(2 pi)"
grep -q "25 frames per second" "$out/fig16.txt" || fail "fig16: no stamps"
[ "$(wc -l <"$out/table06.csv")" -eq 7 ] || fail "table06.csv: $(cat "$out/table06.csv")"
grep -q '^64,20000,[0-9.]*,[0-9.]*,11.329,' "$out/table06.csv" || fail "table06.csv N = 64"
grep -q '^1024,20000,' "$out/table06.csv" || fail "table06.csv N = 1024"
grep -q '| 4 | .* | 9.425 |' "$out/table06.md" || fail "table06.md"

finish gui_figures
