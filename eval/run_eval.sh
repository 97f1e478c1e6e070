#!/usr/bin/env bash
# The evaluation bench (issue 5): `make eval` runs this after a build. Simulates the scenarios,
# builds their octrees, runs detect over the Table 9 grid and the prototype, scores, and writes
# eval/results/{eval.md, summary.json, *.png}. Cached in eval/cache/ (content hashes): a rerun
# is fast. Extra arguments go to eval/run_eval.py (see --help), e.g. --sets repro --no-grid.
# DEVEL=/tmp/ws_me/devel eval/run_eval.sh uses a private build instead of ./devel.
set -eo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
export PATH=/usr/bin:$PATH
devel=${DEVEL:-$root/devel}
if [ ! -f "$devel/setup.bash" ]; then
  echo "run_eval.sh: $devel/setup.bash not found: build the workspace first (make build)" >&2
  exit 1
fi
# shellcheck disable=SC1091
source "$devel/setup.bash"
cd "$root"
exec /usr/bin/python3 eval/run_eval.py "$@"
