#!/usr/bin/env bash
# Runs every test of the workspace: gtests and rostests registered in the packages' CMakeLists
# (through catkin's run_tests), then the pytest suites under src/ and tests/. All results land as
# JUnit XML in build/test_results; catkin_test_results sums them. Exits non-zero on any failure, on
# any error, or when no test ran at all.
set -uo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
export PATH=/usr/bin:$PATH
# setup.bash reads unset variables, so it runs without -u.
set +u
# shellcheck disable=SC1091
source devel/setup.bash
set -u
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

echo "== pytest (src/ and tests/) =="
/usr/bin/python3 -m pytest src tests -q -p no:cacheprovider --import-mode=importlib \
  --junitxml="$results/pytest/pytest.xml" -o junit_family=xunit1
pytest_rc=$?

echo "== totals =="
summary=$(catkin_test_results --all "$results" 2>&1 | tail -n 200)
echo "$summary" | grep -vE '^Skipping' | tail -n 60
line=$(echo "$summary" | grep -E '^Summary:' | tail -n 1)
tests=$(echo "$line" | sed -nE 's/.* ([0-9]+) tests.*/\1/p')
errors=$(echo "$line" | sed -nE 's/.* ([0-9]+) errors.*/\1/p')
failures=$(echo "$line" | sed -nE 's/.* ([0-9]+) failures.*/\1/p')
skipped=$(echo "$line" | sed -nE 's/.* ([0-9]+) skipped.*/\1/p')
tests=${tests:-0}; errors=${errors:-0}; failures=${failures:-0}; skipped=${skipped:-0}
failed=$((errors + failures))
passed=$((tests - failed - skipped))
echo "$passed passed, $failed failed, $skipped skipped"

if [ "$tests" -eq 0 ]; then
  echo "run_tests.sh: no test ran" >&2
  exit 1
fi
if [ "$failed" -ne 0 ] || [ "$run_tests_rc" -ne 0 ] || { [ "$pytest_rc" -ne 0 ] && [ "$pytest_rc" -ne 5 ]; }; then
  exit 1
fi
exit 0
