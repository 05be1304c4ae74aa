#!/usr/bin/env bash
# Records the benchmark's last run for the report: copies OUT/results.csv and
# OUT/runtime_vs_error.svg (written by `bench` and tools/plot_bench.sh) into DEST and writes
# DEST/machine.txt (date, cores, CPU) beside them. `make report-results` runs it; `make report`
# then shows these recorded files, so it needs no benchmark run.
# Usage: record_results.sh OUT DEST COMMAND
set -euo pipefail
out=$1
dest=$2
command=${3:-build/bin/bench}
for f in results.csv runtime_vs_error.svg; do
  [[ -f "$out/$f" ]] || { echo "record_results: $out/$f not found (run the benchmark first)" >&2; exit 1; }
done
mkdir -p "$dest"
cpu=$(lscpu 2>/dev/null | sed -n 's/^Model name: *//p' | head -n 1)
[[ -n "$cpu" ]] || cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1)
# Each file is written beside its final name and renamed: a failed run leaves the old record.
tmp=$(mktemp "$dest/machine.XXXXXX")
trap 'rm -f "$tmp" "$dest"/.record.*' EXIT
{
  echo "# Where and when docs/results/results.csv and runtime_vs_error.svg were measured."
  echo "# Written by \`make report-results\` (tools/record_results.sh); the results page shows it."
  echo "date=$(date -u -r "$out/results.csv" '+%Y-%m-%d %H:%M UTC')"
  echo "cores=$(nproc)"
  echo "cpu=${cpu:-unknown}"
  echo "command=$command"
} > "$tmp"
for f in results.csv runtime_vs_error.svg; do
  cp "$out/$f" "$dest/.record.$f"
  chmod 644 "$dest/.record.$f"
  mv "$dest/.record.$f" "$dest/$f"
done
chmod 644 "$tmp"
mv "$tmp" "$dest/machine.txt"
trap - EXIT
echo "record_results: $dest/results.csv, runtime_vs_error.svg, machine.txt ($(nproc) cores, ${cpu:-unknown})"
