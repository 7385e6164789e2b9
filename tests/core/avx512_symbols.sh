#!/usr/bin/env bash
# The AVX-512 lane loops are compiled for x86-64-v4 as whole files (core/CMakeLists.txt). An
# inline function those files emitted out of line would be a weak symbol the linker may pick
# for every caller in the program, running AVX-512 code on a CPU without it. So those objects
# must define only their entry points (plmLanesAvx512, snmBlockKernelAvx512) and local symbols.
# usage: avx512_symbols.sh libgaitlab_core.a
set -euo pipefail
library=$1
members=$(ar t "$library" | grep 'kernelavx512\.cpp\.o$' || true)
if [ "$(echo "$members" | grep -c .)" -ne 2 ]; then
    echo "expected plmkernelavx512 and snmkernelavx512 objects in $library, found: $members"
    exit 1
fi
status=0
entries=0
while read -r type name; do
    case "$type" in
    T)
        if [[ "$name" =~ ^gaitlab::(plmLanesAvx512\(int, bool\)|snmBlockKernelAvx512\(int, bool\))$ ]]; then
            entries=$((entries + 1))
        else
            echo "exported by an AVX-512 object: $type $name"
            status=1
        fi
        ;;
    [tdbrn]) ;; # local
    [WVuiv])
        echo "weak or unique symbol in an AVX-512 object: $type $name"
        status=1
        ;;
    *)
        echo "exported by an AVX-512 object: $type $name"
        status=1
        ;;
    esac
done < <(for m in $members; do
    tmp=$(mktemp -d)
    (cd "$tmp" && ar x "$library" "$m" && nm -C --defined-only "$m" | cut -d' ' -f2-)
    rm -rf "$tmp"
done)
if [ "$entries" -ne 2 ]; then
    echo "expected 2 entry points, found $entries"
    status=1
fi
[ "$status" -eq 0 ] && echo "AVX-512 objects export only their 2 entry points"
exit "$status"
