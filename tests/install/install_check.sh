#!/usr/bin/env bash
# Installs the existing build into a temporary prefix (cmake --install, nothing is rebuilt) and
# checks it is a Linux desktop program: the layout, the desktop entry and the AppStream
# metainfo (validated where desktop-file-validate and appstreamcli are installed), the icon
# sizes, the man pages, the bash completion, and the installed gaitlab-cli learn and offscreen
# gaitlab --screenshot, run with nothing of the build or source tree around.
#   install_check.sh BUILD_DIR SOURCE_DIR APP_ID VERSION GUI(ON|OFF)
set -u
build=$1 source=$2 appid=$3 version=$4 gui=$5
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
have() { command -v "$1" >/dev/null 2>&1; }

if ! cmake --install "$build" --prefix "$prefix" >"$work/install.log" 2>&1; then
    cat "$work/install.log"
    echo "FAIL: cmake --install"
    exit 1
fi

# Layout: what must be there, and nothing outside the expected folders (no headers, no
# static libraries, no tests).
expect_file() { [ -f "$prefix/$1" ] || fail "not installed: $1"; }
expect_file bin/gaitlab-cli
[ -x "$prefix/bin/gaitlab-cli" ] || fail "bin/gaitlab-cli is not executable"
expect_file share/man/man1/gaitlab-cli.1.gz
expect_file share/bash-completion/completions/gaitlab-cli
expect_file share/doc/gaitlab/README.md
icon_sizes="16 22 24 32 48 64 128 256"
if [ "$gui" = ON ]; then
    expect_file bin/gaitlab
    expect_file share/man/man1/gaitlab.1.gz
    expect_file "share/applications/$appid.desktop"
    expect_file "share/metainfo/$appid.metainfo.xml"
    expect_file "share/icons/hicolor/scalable/apps/$appid.svg"
    for size in $icon_sizes; do
        png="share/icons/hicolor/${size}x$size/apps/$appid.png"
        expect_file "$png"
        # PNG header: width and height are the big-endian words at bytes 16 and 20.
        dims=$(od -An -tu1 -j16 -N8 "$prefix/$png" 2>/dev/null |
            awk '{ printf "%dx%d", $3 * 256 + $4, $7 * 256 + $8 }')
        [ "$dims" = "${size}x$size" ] || fail "$png is $dims, not ${size}x$size"
    done
    [ "$(find "$prefix/share/gaitlab/presets" -name '*.gaitlab' | wc -l)" -eq \
        "$(find "$(dirname "$0")/../../resources/presets" -name '*.gaitlab' | wc -l)" ] ||
        fail "the presets are not all in share/gaitlab/presets"
    grep -q '<svg' "$prefix/share/icons/hicolor/scalable/apps/$appid.svg" || fail "icon is no SVG"
fi
unexpected=$(cd "$prefix" && find . -type f | grep -Ev '^\./(bin/gaitlab(-cli)?|share/(man/man1|bash-completion/completions|doc/gaitlab|applications|metainfo|icons/hicolor|gaitlab/presets)/.*)$')
[ -z "$unexpected" ] || fail "unexpected files installed: $unexpected"

# The desktop entry and the metainfo.
if [ "$gui" = ON ]; then
    desktop=$prefix/share/applications/$appid.desktop
    metainfo=$prefix/share/metainfo/$appid.metainfo.xml
    grep -qx 'Exec=gaitlab' "$desktop" || fail "desktop entry does not run gaitlab"
    grep -qx "Icon=$appid" "$desktop" || fail "desktop entry does not name the icon $appid"
    if have desktop-file-validate; then
        desktop-file-validate "$desktop" >"$work/dfv" 2>&1 || fail "desktop-file-validate: $(cat "$work/dfv")"
        echo "desktop-file-validate: ok $(cat "$work/dfv")"
    else
        echo "desktop-file-validate not installed: desktop entry not validated"
    fi
    if have appstreamcli; then
        appstreamcli validate --no-net "$metainfo" >"$work/asv" 2>&1 || fail "appstreamcli: $(cat "$work/asv")"
        echo "appstreamcli validate --no-net: $(tail -n 1 "$work/asv")"
    else
        echo "appstreamcli not installed: metainfo not validated"
    fi
    grep -q "<launchable type=\"desktop-id\">$appid.desktop</launchable>" "$metainfo" ||
        fail "metainfo does not launch $appid.desktop"
    grep -q "<release version=\"$version\"" "$metainfo" || fail "metainfo has no release $version"
    # The screenshot is the README's.
    shot=$(grep -o '](resources/screenshots/[^)]*)' "$source/README.md" | head -n 1 | tr -d '()]')
    if [ -z "$shot" ] || ! grep -q "<image type=\"source\"[^>]*>https://[^<]*/$shot</image>" "$metainfo"; then
        fail "metainfo screenshot is not the README's ($shot)"
    fi
    grep -q '<description>' "$metainfo" || fail "metainfo has no description"
fi

# The man pages: made from --help, and clean under man's warnings where man is installed.
pages=gaitlab-cli
[ "$gui" = ON ] && pages="$pages gaitlab"
for page in $pages; do
    file=$prefix/share/man/man1/$page.1.gz
    [ -f "$file" ] || continue
    gzip -dc "$file" >"$work/$page.1" || fail "$page.1.gz is no gzip file"
    grep -q '^\.TH ' "$work/$page.1" || fail "$page.1 has no .TH"
    for section in NAME SYNOPSIS DESCRIPTION '"OPTIONS"'; do
        grep -q "^\.SH $section" "$work/$page.1" || fail "$page.1 has no section $section"
    done
    if have man; then
        warnings=$(LC_ALL=C.UTF-8 MANROFFSEQ='' MANWIDTH=80 man --warnings -E UTF-8 -l -Tutf8 \
            -Z "$file" 2>&1 >/dev/null)
        [ -z "$warnings" ] || fail "man warns on $page.1: $warnings"
    fi
done
cli=$prefix/bin/gaitlab-cli
for command in learn walk bench sweep; do
    grep -q "^\.SH \"GAITLAB\\\\-CLI ${command^^}\"" "$work/gaitlab-cli.1" ||
        fail "gaitlab-cli.1 has no section for $command"
    # Every option of the command's --help is in the page.
    for option in $("$cli" "$command" --help | grep -o '^  --[a-z-]*'); do
        escaped=$(printf '%s' "$option" | sed 's/-/\\-/g')
        grep -qF "\\fB$escaped\\fR" "$work/gaitlab-cli.1" ||
            fail "gaitlab-cli.1 lacks $command $option"
    done
done

# The bash completion completes commands, options and values.
complete_line() { # words...: prints the completions of the last word
    bash -c '
        source "$1"; shift
        COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1))
        _gaitlab_cli; printf "%s\n" "${COMPREPLY[@]}"' \
        complete "$prefix/share/bash-completion/completions/gaitlab-cli" "$@" 2>&1
}
[ "$(complete_line gaitlab-cli le)" = learn ] || fail "completion: 'le' -> $(complete_line gaitlab-cli le)"
[ "$(complete_line gaitlab-cli learn --ite)" = --iterations ] || fail "completion: learn --ite"
[ "$(complete_line gaitlab-cli walk --method '' | tr '\n' ' ')" = "plm snm " ] ||
    fail "completion: walk --method"
[ "$(complete_line gaitlab-cli learn --dphi tr | sort | tr '\n' ' ')" = "transition tripod trot " ] ||
    fail "completion: learn --dphi tr -> $(complete_line gaitlab-cli learn --dphi tr)"
[ "$(complete_line gaitlab-cli sweep --set eps_o)" = eps_out= ] || fail "completion: --set eps_o"
complete_line gaitlab-cli sweep --st | grep -q . && fail "completion: sweep offers walk's --step-length"

# The installed programs, run with a clean environment far from the build and source trees.
# (The sanitizer build's options are kept, so its leak checker runs on the installed programs.)
run() {
    (cd "$work" && env -i PATH=/usr/bin:/bin HOME="$work/home" XDG_CONFIG_HOME="$work/home/.config" \
        XDG_DATA_HOME="$work/home/.local/share" XDG_RUNTIME_DIR="$work/run" QT_QPA_PLATFORM=offscreen \
        ${ASAN_OPTIONS:+ASAN_OPTIONS="$ASAN_OPTIONS"} ${UBSAN_OPTIONS:+UBSAN_OPTIONS="$UBSAN_OPTIONS"} \
        "$@")
}
mkdir -p "$work/home" "$work/run" && chmod 700 "$work/run"
[ "$(run "$cli" --version)" = "gaitlab-cli $version" ] || fail "gaitlab-cli --version: $(run "$cli" --version)"
run "$cli" learn --help | grep -q 'Default: 20000' || fail "gaitlab-cli learn --help has no defaults"
run "$cli" learn --method plm --dphi wave --seed 3 --iterations 3000 >"$work/learn.json" 2>"$work/learn.err" ||
    fail "installed gaitlab-cli learn failed: $(cat "$work/learn.err")"
if ! grep -q '"correct"' "$work/learn.json" || ! grep -q '"period"' "$work/learn.json"; then
    fail "installed gaitlab-cli learn printed no result: $(head -c 300 "$work/learn.json")"
fi
if have readelf && readelf -d "$cli" | grep -qiE 'r(un)?path.*'"$build"; then
    fail "installed gaitlab-cli still has the build folder in its RUNPATH"
fi
if [ "$gui" = ON ]; then
    gui_bin=$prefix/bin/gaitlab
    [ "$(run "$gui_bin" --version)" = "GaitLab $version" ] ||
        fail "gaitlab --version: $(run "$gui_bin" --version 2>&1)"
    run "$gui_bin" --screenshot "$work/shot.png" --method plm --dphi transition --iterations 500 \
        --size 1280x800 >"$work/shot.log" 2>&1 || fail "installed gaitlab --screenshot: $(cat "$work/shot.log")"
    dims=$(od -An -tu1 -j16 -N8 "$work/shot.png" 2>/dev/null |
        awk '{ printf "%dx%d", $3 * 256 + $4, $7 * 256 + $8 }')
    [ "$dims" = 1280x800 ] || fail "installed gaitlab --screenshot gave '$dims', not a 1280x800 PNG"
fi

if [ $failures -gt 0 ]; then
    echo "$failures failures"
    exit 1
fi
echo "install_check: all checks passed ($prefix)"
