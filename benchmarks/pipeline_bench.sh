#!/usr/bin/env bash
# Pipeline benchmark (not a test): wall time of the full default pipeline from clean with
# --cores 2, then of the rerun after adding one vehicle. Targets (issue 3): <= 90 s, <= 20 s.
# Runs in a temporary copy of the repository, so results/ and reports/ here are left alone.
#   bash benchmarks/pipeline_bench.sh            (KEEP=1 keeps the copy)
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
snakemake="$repo/.venv/bin/snakemake"
work="$(mktemp -d "${TMPDIR:-/tmp}/pipeline-bench.XXXXXX")"
[ "${KEEP:-0}" = 1 ] || trap 'rm -rf "$work"' EXIT

for item in Snakefile workflow config solver profiles reports matplotlibrc; do
    [ -e "$repo/$item" ] && cp -rL "$repo/$item" "$work/"
done
rm -rf "$work/reports/report.html"
find "$work" -name __pycache__ -prune -exec rm -rf {} +
cd "$work"

jobs_planned() {  # number of jobs a dry run plans (0 when nothing is to be done)
    local out
    out="$("$snakemake" --cores 2 -n 2>/dev/null || true)"
    awk '$1 == "total" {print $2; exit}' <<< "$out"
}

run() {  # run <label>: time one `snakemake --cores 2`
    local planned start end ms
    planned="$(jobs_planned)"
    start=$(date +%s%N)
    "$snakemake" --cores 2 --quiet all > "$work/$1.log" 2>&1 || { cat "$work/$1.log"; exit 1; }
    end=$(date +%s%N)
    ms=$(( (end - start) / 1000000 ))
    printf '%-28s %4s jobs  %4d.%01d s\n' "$1" "${planned:-0}" $((ms / 1000)) $((ms % 1000 / 100))
}

echo "pipeline benchmark: $(nproc) cores, $(date -u +%Y-%m-%dT%H:%MZ), copy in $work"
run "full run from clean"
sed 's/^name: .*/name: Benchmark Bike/' config/vehicles/gtr.yaml > config/vehicles/bench_bike.yaml
run "after adding one vehicle"
left="$(jobs_planned)"
echo "left to do afterwards: ${left:-0} jobs (targets: <= 90 s from clean, <= 20 s incremental)"
