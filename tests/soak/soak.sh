#!/usr/bin/env bash
# Soak test (issue 6): gaitlab-cli learn for 1e5 and 1e7 iterations with both methods. Each
# long run must end finite (exit 0, no "diverged" in its JSON) and its peak resident memory
# (VmHWM, from /usr/bin/time -v) must stay within 8 MB of the short run's: memory is flat.
# Times are reported, not asserted.
#   bash tests/soak/soak.sh [path/to/gaitlab-cli] [long iterations]
set -euo pipefail
cli=${1:-build/app/gaitlab-cli}
long=${2:-10000000}
short=100000
status=0
printf '%-6s %12s %12s %10s\n' method iterations peak_rss_kb seconds
for method in plm snm; do
    peak_short=0
    for iterations in "$short" "$long"; do
        log=$(mktemp)
        json=$(mktemp)
        code=0
        /usr/bin/time -v "$cli" learn --method "$method" --dphi transition --seed 1 \
            --iterations "$iterations" >"$json" 2>"$log" || code=$?
        rss=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$log")
        wall=$(sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$log")
        printf '%-6s %12s %12s %10s\n' "$method" "$iterations" "$rss" "$wall"
        if [ "$code" -ne 0 ] || grep -q '"diverged"' "$json"; then
            echo "soak: $method $iterations exited $code or diverged" >&2
            status=1
        fi
        if [ "$iterations" = "$short" ]; then
            peak_short=$rss
        elif [ "$rss" -gt $((peak_short + 8192)) ]; then
            echo "soak: $method peak RSS grew from $peak_short kB to $rss kB" >&2
            status=1
        fi
        rm -f "$log" "$json"
    done
done
exit $status
