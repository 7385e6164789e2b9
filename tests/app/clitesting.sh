# Shared by the gaitlab-cli end-to-end scripts (sourced, not run): the CLI under test, a
# scratch folder removed on exit, failure counting, and the check for refused input.
cli=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# Bad input exits 2 with exactly one "error: ..." line on stderr and nothing on stdout.
expect_refused() {
    "$cli" "$@" >"$work/out" 2>"$work/err"
    local rc=$?
    [ $rc -eq 2 ] || fail "exit $rc (want 2): $*"
    [ "$(wc -l <"$work/err")" -eq 1 ] || fail "stderr is not one line: $* -> $(cat "$work/err")"
    grep -q '^error: ' "$work/err" || fail "no 'error:' line: $*"
    [ ! -s "$work/out" ] || fail "stdout not empty: $*"
}

# Ends the script: non-zero if any check failed.
finish() {
    if [ $failures -gt 0 ]; then
        echo "$failures failures"
        exit 1
    fi
    echo "$1: all checks passed"
}
