#!/usr/bin/env bash
# Fuzzes the loaders (issue 12): the C++ libFuzzer targets of fuzz/ (clang, ASan + UBSan) and the
# Python hypothesis tests named test_fuzz_*.py in the packages' test/ directories.
# Usage: scripts/fuzz.sh            full run: FUZZ_RUNS (1000000) executions per C++ target,
#                                   FUZZ_EXAMPLES (100000) per Python target; writes fuzz/results.md
#        scripts/fuzz.sh --smoke [JUNIT_XML]
#                                   each C++ target for FUZZ_SMOKE_S (5) seconds after replaying its
#                                   corpus; one JUnit testcase per target (make test runs this)
#        scripts/fuzz.sh --seeds    rewrites the octree seeds of fuzz/corpus/ with liboctomap
# Env: FUZZ_DEVEL (default ./devel: a built workspace, for the message headers and the Python
#      packages), FUZZ_BUILD_DIR (default ./build/fuzz).
# Exits non-zero when a target crashes (its input is left in FUZZ_BUILD_DIR/artifacts/<target>/).
set -uo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
export PATH=/usr/bin:$PATH
devel=${FUZZ_DEVEL:-$root/devel}
build=${FUZZ_BUILD_DIR:-$root/build/fuzz}
TARGETS=(octree_bt octree_ot octomap_msg regions_yaml searchable_yaml)
# package test file -> what it fuzzes (the rows of results.md)
PY_TARGETS=(
  "src/octomap_file_tools/test/test_fuzz_octree_file.py|octomap_file_tools .ot/.bt reader"
  "src/wm_json_bridge/test/test_fuzz_world_model.py|wm_json_bridge World Model JSON loader"
  "src/region_definition_tool/test/test_fuzz_regions_yaml.py|region_definition_tool regions YAML loader"
  "src/scd_common/test/test_fuzz_pcd.py|scd_common PCD reader"
)

die() { echo "fuzz.sh: ERROR: $*" >&2; exit 1; }

build_targets() {
  command -v clang++ >/dev/null || die "clang++ not found: run scripts/install_deps.sh"
  mkdir -p "$build"
  cmake -S fuzz -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DSCD_MSG_INCLUDE_DIR="$devel/include" \
    >"$build/cmake.log" 2>&1 || { tail -n 20 "$build/cmake.log"; die "cmake of fuzz/ failed"; }
  make -C "$build" -j2 >"$build/make.log" 2>&1 || { grep -E "error" "$build/make.log" | head; die "build failed"; }
}

# run_target NAME LIBFUZZER_ARGS...: prints "executions crashes"; the log is in $build/logs/NAME.log
run_target() {
  local name=$1
  shift
  local work=$build/work/$name artifacts=$build/artifacts/$name
  mkdir -p "$work" "$artifacts" "$build/logs"
  # New inputs go to work/ (first directory); the committed seeds and regression inputs are only read.
  # close_fd_mask=1: liboctomap prints a line to stdout for every tree it writes.
  "$build/fuzz_$name" "$work" "fuzz/corpus/$name" -artifact_prefix="$artifacts/" -close_fd_mask=1 \
    -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 "$@" >"$build/logs/$name.log" 2>&1
  local rc=$?
  local runs
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$build/logs/$name.log" | tail -n 1)
  echo "${runs:-0} $([ "$rc" -eq 0 ] && echo 0 || echo 1)"
}

regressions() { find "fuzz/corpus/$1" -name 'crash-*' | wc -l; }
# Python findings are kept as plain regression tests named test_regression_* beside the fuzz test.
py_regressions() { grep -c '^def test_regression_' "$1"; }

smoke() {
  local junit=${1:-$build/fuzz_smoke.xml} seconds=${FUZZ_SMOKE_S:-5} failures=0 cases=""
  build_targets
  local name result runs crashed
  for name in "${TARGETS[@]}"; do
    local start=$SECONDS
    result=$(run_target "$name" -max_total_time="$seconds")
    read -r runs crashed <<<"$result"
    echo "fuzz_$name: $runs executions in ~${seconds} s, $(regressions "$name") regression inputs replayed," \
      "$([ "$crashed" -eq 0 ] && echo "no crash" || echo "CRASHED (see $build/logs/$name.log)")"
    cases+="  <testcase classname=\"fuzz_smoke\" name=\"$name\" time=\"$((SECONDS - start))\">"
    if [ "$crashed" -ne 0 ]; then
      failures=$((failures + 1))
      cases+="<failure message=\"fuzz_$name crashed\">$(grep -m1 -E 'ERROR|SUMMARY' "$build/logs/$name.log" | sed 's/[<>&"]/_/g')</failure>"
      grep -E "ERROR|SUMMARY|#[0-9]+ 0x" "$build/logs/$name.log" | head -n 20
    fi
    cases+="</testcase>"$'\n'
  done
  mkdir -p "$(dirname "$junit")"
  printf '<?xml version="1.0" encoding="UTF-8"?>\n<testsuite name="fuzz_smoke" tests="%d" failures="%d">\n%s</testsuite>\n' \
    "${#TARGETS[@]}" "$failures" "$cases" >"$junit"
  [ "$failures" -eq 0 ]
}

# python_target FILE: prints "examples failing" summed over the file's hypothesis tests
python_target() {
  local file=$1 log
  log="$build/logs/$(basename "$file" .py).log"
  FUZZ_EXAMPLES=${FUZZ_EXAMPLES:-100000} /usr/bin/python3 -m pytest "$file" -q -p no:cacheprovider \
    --hypothesis-show-statistics >"$log" 2>&1
  local rc=$?
  local examples
  examples=$(grep -oE '[0-9]+ passing examples' "$log" | awk '{s += $1} END {print s + 0}')
  echo "$examples $([ "$rc" -eq 0 ] && echo 0 || echo 1)"
}

full() {
  local runs_wanted=${FUZZ_RUNS:-1000000} status=0 rows="" name result runs crashed
  build_targets
  for name in "${TARGETS[@]}"; do
    echo "== fuzz_$name: $runs_wanted executions"
    local start=$SECONDS
    result=$(run_target "$name" -runs="$runs_wanted")
    read -r runs crashed <<<"$result"
    [ "$crashed" -eq 0 ] || status=1
    echo "   $runs executions in $((SECONDS - start)) s, crashed: $crashed"
    rows+="| C++ \`fuzz_$name\` | $runs | $((SECONDS - start)) | $crashed | $(regressions "$name") | $(regressions "$name") |"$'\n'
  done
  set +u
  # shellcheck disable=SC1091
  source "$devel/setup.bash"
  set -u
  local entry file what
  mkdir -p "$build/logs"
  for entry in "${PY_TARGETS[@]}"; do
    file=${entry%%|*}
    what=${entry#*|}
    echo "== $file: ${FUZZ_EXAMPLES:-100000} examples per test"
    local start=$SECONDS
    result=$(python_target "$file")
    read -r runs crashed <<<"$result"
    [ "$crashed" -eq 0 ] || status=1
    echo "   $runs examples in $((SECONDS - start)) s, failed: $crashed"
    rows+="| Python: $what (\`$(basename "$file")\`) | $runs | $((SECONDS - start)) | $crashed | $(py_regressions "$file") | $(py_regressions "$file") |"$'\n'
  done
  write_results "$rows"
  return "$status"
}

write_results() {
  local rev
  rev=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
  {
    echo "# Fuzzing results"
    echo
    echo "Written by \`make fuzz\` (scripts/fuzz.sh) on $(date -u +%Y-%m-%d), commit $rev (plus the working tree),"
    echo "$(. /etc/os-release && echo "$PRETTY_NAME"), $(clang++ --version | head -n 1), Python hypothesis"
    echo "$(/usr/bin/python3 -c 'import hypothesis; print(hypothesis.__version__)'). C++: libFuzzer with AddressSanitizer"
    echo "and UBSan (every finding aborts); Python: hypothesis, a test fails on any exception other than the loader's"
    echo "documented error. Executions: libFuzzer's executed units, hypothesis's passing examples."
    echo "Crashes in the corpus: inputs kept as \`fuzz/corpus/<target>/crash-*\`, replayed on every run"
    echo "(a run that crashes on them fails), each with a regression test; Python findings: tests named"
    echo "\`test_regression_*\` in the fuzz test's file."
    echo
    echo "| target | executions | time [s] | crashes this run | crashes found before (in corpus) | fixed |"
    echo "| --- | --- | --- | --- | --- | --- |"
    printf '%s' "$1"
    echo
    if [ -f fuzz/findings.md ]; then
      echo "## What the fuzzers found, and the fixes"
      echo
      sed -n '3,$p' fuzz/findings.md
    fi
  } >fuzz/results.md
  echo "wrote fuzz/results.md"
}

seeds() {
  build_targets
  mkdir -p fuzz/corpus/{octree_bt,octree_ot,octomap_msg}
  "$build/make_seeds" fuzz/corpus >/dev/null
  cp config/regions_example.yaml fuzz/corpus/regions_yaml/seed_regions_example.yaml
  cp config/searchable_space_example.yaml fuzz/corpus/searchable_yaml/seed_searchable_example.yaml
}

case "${1:-}" in
  --smoke) smoke "${2:-}" ;;
  --seeds) seeds ;;
  "") full ;;
  *) die "unknown argument '$1' (see the usage at the top of scripts/fuzz.sh)" ;;
esac
