#!/usr/bin/env bash
# cpack -G DEB from the existing build into a temporary folder, then checks the package: its
# Depends are Debian runtime packages found by dpkg-shlibdeps (no -dev package), and it holds
# the programs, man pages, completion, desktop entry, metainfo and icon under /usr.
# Exits 77 (skipped) where dpkg-shlibdeps (dpkg-dev) is not installed.
#   deb_check.sh BUILD_DIR APP_ID GUI(ON|OFF)
set -u
build=$1 appid=$2 gui=$3
if ! command -v dpkg-shlibdeps >/dev/null 2>&1 || ! command -v dpkg-deb >/dev/null 2>&1; then
    echo "dpkg-shlibdeps not installed (dpkg-dev): .deb not checked"
    exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

if ! cpack --config "$build/CPackConfig.cmake" -G DEB -B "$work" >"$work/cpack.log" 2>&1; then
    cat "$work/cpack.log"
    echo "FAIL: cpack -G DEB"
    exit 1
fi
deb=$(find "$work" -maxdepth 1 -name '*.deb' | head -n 1)
[ -n "$deb" ] || { cat "$work/cpack.log"; echo "FAIL: no .deb"; exit 1; }
echo "package: $(basename "$deb")"
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
[ "$(dpkg-deb -f "$deb" Package)" = gaitlab ] || fail "package is not named gaitlab"
echo "$depends" | grep -q 'libc6 (>=' || fail "Depends has no versioned libc6: shlibdeps did not run"
echo "$depends" | grep -q 'libqt6core6' || fail "Depends has no libqt6core6"
echo "$depends" | grep -Eq -- '-dev([ ,]|$)' && fail "Depends names a -dev package"
if [ "$gui" = ON ]; then
    for package in libqt6widgets6 libqt6charts6 qt6-qpa-plugins; do
        echo "$depends" | grep -q "$package" || fail "Depends has no $package"
    done
fi
dpkg-deb -c "$deb" | awk '{ print $6 }' >"$work/files"
expect() { grep -qx "$1" "$work/files" || fail "not in the package: $1"; }
expect ./usr/bin/gaitlab-cli
expect ./usr/share/man/man1/gaitlab-cli.1.gz
expect ./usr/share/bash-completion/completions/gaitlab-cli
if [ "$gui" = ON ]; then
    expect ./usr/bin/gaitlab
    expect ./usr/share/man/man1/gaitlab.1.gz
    expect "./usr/share/applications/$appid.desktop"
    expect "./usr/share/metainfo/$appid.metainfo.xml"
    expect "./usr/share/icons/hicolor/scalable/apps/$appid.svg"
    expect "./usr/share/icons/hicolor/48x48/apps/$appid.png"
fi
grep -q '^\./usr/local' "$work/files" && fail "the package installs into /usr/local"

if [ $failures -gt 0 ]; then
    echo "$failures failures"
    exit 1
fi
echo "deb_check: all checks passed"
