#!/usr/bin/env bash
# A few runs of each benchmark program; fails when one fails or writes
# nothing it should.
set -euo pipefail
tables=$1
ompl=$2
stages=$3
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

"$tables" --runs 2 --only windows-0-2-0,poles --planners CTopPRM,BlockingSpheres,PRM --motion-validators swept_sphere \
  --sweep-runs 1 --sweep-samples 100,300 --time-limit 5 --out "$out/tables" > /dev/null 2> "$out/err.txt"
grep -q '| 0-2-0 | 2 | CTopPRM |' "$out/tables/tables.md"
grep -q '| poles poles2 (n = 4) | BlockingSpheres |' "$out/tables/tables.md"
test "$(wc -l < "$out/tables/runs.jsonl")" -eq $((2 * 3 * 4))
test -s "$out/tables/samples.png"
# From a folder of its own: it writes nothing but its logs in --out.
mkdir "$out/cwd"
(cd "$out/cwd" && "$ompl" --runs 2 --only windows-0-2-0 --planners CTopPRM,PRM --time-limit 2 --out "$out/ompl" 2> /dev/null)
test -z "$(ls -A "$out/cwd")"
ompl_benchmark_statistics "$out/ompl/windows-0-2-0-default.log" -d "$out/ompl/db.sqlite" > /dev/null
test "$(sqlite3 "$out/ompl/db.sqlite" 'SELECT COUNT(*) FROM runs;')" -eq 4
"$stages" --benchmark_filter='UVDCheck|StateCheck|MotionCheck' --benchmark_min_time=0.01 > "$out/stages.txt" 2>&1
grep -q 'MotionCheck' "$out/stages.txt"
echo "benchmark smoke runs passed"
