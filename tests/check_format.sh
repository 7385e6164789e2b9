#!/usr/bin/env bash
# Every C++ source the repository tracks follows .clang-format.
set -u
cd "$1" || exit 1
if ! command -v clang-format >/dev/null; then
    echo "clang-format is not installed (bash setup.sh installs it)"
    exit 1
fi
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    files=$(git ls-files '*.cpp' '*.h')
else
    files=$(find app core fileio widgets tests -name '*.cpp' -o -name '*.h')
fi
# shellcheck disable=SC2086
if ! clang-format --dry-run --Werror $files; then
    echo "run: clang-format -i \$(git ls-files '*.cpp' '*.h')"
    exit 1
fi
echo "$(echo "$files" | wc -w) files follow .clang-format"
