#!/usr/bin/env bash
# Times `lumis report` (the study page, apps/lumis/study_report.h) on the test fixture and on a
# synthetic study of 12 estimators × 9 spp × 4 seeds (bench/synthetic_study.js); the issue's
# budget is 2 s. Usage: bench/report_bench.sh [path/to/lumis] (default build/lumis).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
lumis=${1:-$here/build/lumis}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cp -r "$here/tests/apps/data/study" "$work/fixture"
cp -r "$here/tests/apps/data/study" "$work/synthetic"
node "$here/bench/synthetic_study.js" "$work/synthetic/study.json" 12 9 4 \
  images/bsdf images/light images/mis-power

TIMEFORMAT=%R
for study in fixture synthetic; do
  times=()
  for run in 1 2 3 4 5; do
    times+=("$( { time "$lumis" report "$work/$study" >/dev/null; } 2>&1 )")
  done
  best=$(printf '%s\n' "${times[@]}" | sort -g | head -1)
  printf '%-10s study.json %7d bytes  index.html %8d bytes  lumis report: best of 5 %s s\n' \
    "$study" "$(stat -c %s "$work/$study/study.json")" \
    "$(stat -c %s "$work/$study/index.html")" "$best"
done
