#!/usr/bin/env bash
# Records the benchmark's last run for the report: copies OUT/results.csv,
# OUT/runtime_vs_error.svg and OUT/scaling.svg (written by `bench` and tools/plot_bench.sh),
# and OUT/peer_table.md when the run timed llvmpipe, into DEST and writes
# DEST/machine.txt (date, cores, CPU) beside them. `make report-results` runs it; `make report`
# then shows these recorded files, so it needs no benchmark run.
# Usage: record_results.sh OUT DEST COMMAND
set -euo pipefail
out=$1
dest=$2
command=${3:-build/bin/bench}
files=(results.csv runtime_vs_error.svg scaling.svg)
[[ -f "$out/peer_table.md" ]] && files+=(peer_table.md)
for f in "${files[@]}"; do
  [[ -f "$out/$f" ]] || { echo "record_results: $out/$f not found (run the benchmark first)" >&2; exit 1; }
done
mkdir -p "$dest"
cpu=$(lscpu 2>/dev/null | sed -n 's/^Model name: *//p' | head -n 1)
[[ -n "$cpu" ]] || cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1)
# Each file is written beside its final name and renamed: a failed run leaves the old record.
tmp=$(mktemp "$dest/machine.XXXXXX")
trap 'rm -f "$tmp" "$dest"/.record.*' EXIT
{
  echo "# Where and when docs/results/results.csv and its plots were measured."
  echo "# Written by \`make report-results\` (tools/record_results.sh); the results page shows it."
  echo "date=$(date -u -r "$out/results.csv" '+%Y-%m-%d %H:%M UTC')"
  echo "cores=$(nproc)"
  echo "cpu=${cpu:-unknown}"
  echo "command=$command"
  # Others share the machine: its load averages (1, 5, 15 min) as the run ended.
  echo "load=$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo unknown)"
} > "$tmp"
rm -f "$dest/peer_table.md"  # a run without llvmpipe leaves no stale table behind
for f in "${files[@]}"; do
  cp "$out/$f" "$dest/.record.$f"
  chmod 644 "$dest/.record.$f"
  mv "$dest/.record.$f" "$dest/$f"
done
chmod 644 "$tmp"
mv "$tmp" "$dest/machine.txt"
trap - EXIT
echo "record_results: $dest/: ${files[*]}, machine.txt ($(nproc) cores, ${cpu:-unknown})"
