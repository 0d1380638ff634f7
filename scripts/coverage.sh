#!/usr/bin/env bash
# scripts/coverage.sh -- line and branch coverage of src/ by the test suite
# (gcov + lcov).
#
# Usage: bash scripts/coverage.sh [BUILD_DIR] [MIN_LINE_PERCENT]
#   BUILD_DIR         default build-cov (a Debug build with --coverage)
#   MIN_LINE_PERCENT  fail when src/ line coverage is below it (default 90)
# Prints the per-file table and the totals; the HTML report is in
# BUILD_DIR/coverage/index.html.  The domain test runs on
# DRAWBAR_DOMAIN_POINTS=20000 points here (the full 100000 add no lines).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
build=${1:-build-cov}
min=${2:-90}

cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Debug \
      -DCMAKE_C_FLAGS="--coverage -O0" -DCMAKE_EXE_LINKER_FLAGS="--coverage" \
      -DCMAKE_SHARED_LINKER_FLAGS="--coverage" >/dev/null
cmake --build "$build" -j"$(nproc)" >/dev/null
lcov --quiet --zerocounters --directory "$build"
# the tests in parallel (each writes its own temporary files; libgcov
# merges concurrent updates of a .gcda file under a lock)
DRAWBAR_DOMAIN_POINTS=${DRAWBAR_DOMAIN_POINTS:-20000} DRAWBAR_INVARIANT_POINTS=${DRAWBAR_INVARIANT_POINTS:-20000} \
    ctest --test-dir "$build" -j"$(nproc)" >/dev/null ||
    echo "coverage: WARNING: some tests failed (ctest --test-dir $build); coverage of what ran:" >&2
lcov --quiet --capture --directory "$build" --rc lcov_branch_coverage=1 \
     --output-file "$build/all.info" 2>/dev/null
lcov --quiet --extract "$build/all.info" "$root/src/*" --rc lcov_branch_coverage=1 \
     --output-file "$build/src.info"
lcov --list "$build/src.info" --rc lcov_branch_coverage=1
genhtml --quiet --branch-coverage "$build/src.info" -o "$build/coverage" >/dev/null 2>&1 || true
summary=$(lcov --summary "$build/src.info" --rc lcov_branch_coverage=1 2>&1)
echo "$summary"
line=$(echo "$summary" | sed -n 's/.*lines\.*: *\([0-9.]*\)%.*/\1/p')
branch=$(echo "$summary" | sed -n 's/.*branches\.*: *\([0-9.]*\)%.*/\1/p')
# one line for CI logs
echo "coverage: TOTAL src/ lines ${line}% branches ${branch}% (${SECONDS} s)"
if awk -v l="$line" -v m="$min" 'BEGIN { exit !(l + 0 < m + 0) }'; then
    echo "coverage: src/ line coverage ${line}% is below ${min}%" >&2
    exit 1
fi
echo "coverage: src/ line coverage ${line}% (minimum ${min}%)"
