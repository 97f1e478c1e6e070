#!/usr/bin/env bash
# Runs every test of the workspace: gtests and rostests registered in the packages' CMakeLists
# (through catkin's run_tests), then the pytest suites of each package and of tests/. All results land
# as JUnit XML in build/test_results; scripts/test_totals.py sums them. Exits non-zero on any failure, on
# any error, or when no test ran at all.
set -uo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
# shellcheck source=scripts/ros_env.sh
source scripts/ros_env.sh
results=$root/build/test_results
rm -rf "$results"
mkdir -p "$results/pytest"

echo "== gtest + rostest (catkin run_tests) =="
# -j1: rostests each start nodes and a master; running them one at a time keeps timings sane on 2 cores.
catkin_make run_tests -j1 >"$root/build/run_tests.log" 2>&1
run_tests_rc=$?
grep -E '^\[ *(RUN|OK|FAILED|PASSED) *\]|RESULT:|\* TESTS:|\* FAILURES:|\* ERRORS:' "$root/build/run_tests.log" | tail -n 400
if [ "$run_tests_rc" -ne 0 ]; then
  echo "catkin run_tests exited with $run_tests_rc (build or launch failure); last lines:"
  tail -n 40 "$root/build/run_tests.log"
fi

echo "== pytest (each package's test/ directory, tests/, eval/tests/) =="
# One pytest process per directory: packages' test helpers (conftest.py, shared fixtures) have
# the same module names, which cannot share one interpreter.
pytest_rc=0
for dir in src/*/test tests eval/tests; do
  [ -d "$dir" ] && [ -n "$(find "$dir" -name 'test_*.py' -print -quit)" ] || continue
  name=$(echo "$dir" | tr '/' '_')
  echo "-- $dir"
  /usr/bin/python3 -m pytest "$dir" -q -p no:cacheprovider --junitxml="$results/pytest/$name.xml" \
    -o junit_family=xunit1
  rc=$?
  # 5: no tests collected in a directory that has test files: a defect, not a pass.
  [ "$rc" -eq 0 ] || pytest_rc=1
done

echo "== fuzz smoke (scripts/fuzz.sh --smoke: each libFuzzer target a few seconds, ASan + UBSan) =="
# One JUnit testcase per target, counted in the totals; a crash fails the run.
scripts/fuzz.sh --smoke "$results/fuzz/fuzz_smoke.xml"
fuzz_rc=$?

echo "== totals =="
/usr/bin/python3 scripts/test_totals.py "$results"
totals_rc=$?
[ "$totals_rc" -eq 2 ] && echo "run_tests.sh: no test ran" >&2
if [ "$totals_rc" -ne 0 ] || [ "$run_tests_rc" -ne 0 ] || [ "$pytest_rc" -ne 0 ] || [ "$fuzz_rc" -ne 0 ]; then
  exit 1
fi
exit 0
