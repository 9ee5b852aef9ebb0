#!/usr/bin/env bash
# Pipeline benchmark (not a test), this tree against the base commit in one run, --cores 2:
#   - dry run from clean (the DAG build before the first job),
#   - the full default pipeline from clean,
#   - the rerun after adding one vehicle,
#   - a no-op dry run (`snakemake -n` with nothing to do),
#   - the full run from clean of this tree with the base's studies only (the same work).
# Each figure is printed with its ratio to the base (BASE_REF, default the commit before the
# speed work of issue 10). Targets (issue 10): from clean <= 0.5x, one vehicle <= 0.6x, no-op
# dry run <= 3 s. Both run in temporary copies, so results/ and reports/ here are left alone.
#   bash benchmarks/pipeline_bench.sh            (KEEP=1 keeps the copies; ONLY=this skips base)
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
snakemake="$repo/.venv/bin/snakemake"
base_ref="${BASE_REF:-3d2f3f0}"
items=(Snakefile workflow config solver profiles reports matplotlibrc)
work="$(mktemp -d "${TMPDIR:-/tmp}/pipeline-bench.XXXXXX")"
[ "${KEEP:-0}" = 1 ] || trap 'rm -rf "$work"' EXIT

mkdir -p "$work/base" "$work/this"
git -C "$repo" archive "$base_ref" "${items[@]}" | tar -x -C "$work/base"
for item in "${items[@]}"; do
    [ -e "$repo/$item" ] && cp -rL "$repo/$item" "$work/this/"
done
for tree in base this; do
    rm -rf "$work/$tree/reports/report.html" "$work/$tree/results" "$work/$tree/.snakemake"
    find "$work/$tree" -name __pycache__ -prune -exec rm -rf {} +
done

declare -A seconds cpu jobs
timed() {  # timed <tree> <figure> <snakemake args...>: wall and CPU seconds of one snakemake
    local tree=$1 figure=$2 log="$work/$1-${2// /_}.log" usage="$work/$1-${2// /_}.time"
    shift 2
    (cd "$work/$tree" && /usr/bin/time -f "%e %U %S" -o "$usage" \
        "$snakemake" --cores 2 "$@" > "$log" 2>&1) || { cat "$log"; exit 1; }
    seconds[$tree/$figure]=$(awk '{printf "%.2f", $1}' "$usage")
    cpu[$tree/$figure]=$(awk '{printf "%.1f", $2 + $3}' "$usage")   # jobs included
    jobs[$tree/$figure]=$(awk '$1 == "total" {print $2; exit}' "$log")
}

echo "pipeline benchmark: $(nproc) cores, base $base_ref, $(date -u +%Y-%m-%dT%H:%MZ)"
trees=(base this)
[ "${ONLY:-}" = this ] && trees=(this)
for tree in "${trees[@]}"; do
    timed "$tree" "dry run from clean (DAG)" -n
    timed "$tree" "full run from clean" --quiet all
    sed 's/^name: .*/name: Benchmark Bike/' "$work/$tree/config/vehicles/gtr.yaml" \
        > "$work/$tree/config/vehicles/bench_bike.yaml"
    timed "$tree" "dry run, one vehicle added" -n
    timed "$tree" "after adding one vehicle" --quiet all
    timed "$tree" "no-op dry run" -n
done

# The same work as the base: this tree with the studies the base did not have switched off
# (issue 9's sensitivity and placement, issue 14's aero and accel), from clean.
mkdir -p "$work/same"
for item in "${items[@]}"; do
    [ -e "$repo/$item" ] && cp -rL "$repo/$item" "$work/same/"
done
rm -rf "$work/same/reports/report.html" "$work/same/results" "$work/same/.snakemake"
"$repo/.venv/bin/python" - "$work/same/config/config.yaml" <<'PY'
import sys
import yaml
path = sys.argv[1]
config = yaml.safe_load(open(path, encoding="utf-8"))
for name in ("sensitivity", "placement", "aero", "accel"):
    config.setdefault(name, {})["enabled"] = False
open(path, "w", encoding="utf-8").write(yaml.safe_dump(config, sort_keys=False))
PY
timed same "dry run from clean (DAG)" -n
timed same "full run from clean" --quiet all

ratio() { awk -v b="$1" -v t="$2" 'BEGIN {if (b + 0 > 0) printf "%.2f", t / b; else print "-"}'; }
# Wall time is what a user waits; CPU time (user + sys of snakemake and its jobs) is what the
# run costs, and stays comparable when other processes share the cores.
printf '%-28s %5s %9s %9s %6s   %9s %9s %6s\n' figure jobs "wall base" "this" ratio \
    "CPU base" "this" ratio
for figure in "dry run from clean (DAG)" "full run from clean" "after adding one vehicle" \
              "no-op dry run"; do
    b="${seconds[base/$figure]:-nan}" t="${seconds[this/$figure]}"
    cb="${cpu[base/$figure]:-nan}" ct="${cpu[this/$figure]}"
    n="${jobs[this/$figure]:-}"
    [ "$figure" = "after adding one vehicle" ] && n="${jobs[this/dry run, one vehicle added]:-}"
    [ "$figure" = "full run from clean" ] && n="${jobs[this/dry run from clean (DAG)]:-}"
    printf '%-28s %5s %8ss %8ss %5sx   %8ss %8ss %5sx\n' "$figure" "${n:-0}" "$b" "$t" \
        "$(ratio "$b" "$t")" "$cb" "$ct" "$(ratio "$cb" "$ct")"
done
b="${seconds[base/full run from clean]:-nan}" t="${seconds[same/full run from clean]}"
cb="${cpu[base/full run from clean]:-nan}" ct="${cpu[same/full run from clean]}"
printf '%-28s %5s %8ss %8ss %5sx   %8ss %8ss %5sx\n' "  the base's studies only" \
    "${jobs[same/dry run from clean (DAG)]:-0}" "$b" "$t" "$(ratio "$b" "$t")" "$cb" "$ct" \
    "$(ratio "$cb" "$ct")"
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg) (wall figures are only comparable on a quiet machine)"
echo "targets: from clean <= 0.50x, one vehicle <= 0.60x, no-op dry run <= 3 s"
