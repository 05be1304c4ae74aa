#!/usr/bin/env bash
# Runs the commands whose output the chapter texts quote, and writes each output as a
# fragment the texts include (\verbinclude NAME.txt, \htmlinclude NAME.html), so that no
# text holds program output pasted by hand. `make report` calls it after it has built and
# run the chapter programs. A .txt fragment starts with the command that produced it
# (`$ build/bin/chapter-01 ...`); timings end with a line naming the machine they were
# measured on, which is the machine that built the report.
#
# Usage (from anywhere; paths are taken from the repository root):
#   report_outputs.sh BUILD_DIR INCLUDE_DIR [OUT_DIR]
# BUILD_DIR holds bin/chapter-NN; fragments go to INCLUDE_DIR; OUT_DIR (default out) is
# where Fig. 7's picture goes (OUT_DIR/chapter-08/), and the runs that only print, or that
# would overwrite a figure with a variant, write into OUT_DIR/report-runs/.
set -euo pipefail
cd "$(dirname "$0")/.."
[[ $# -ge 2 ]] || { echo "usage: report_outputs.sh BUILD_DIR INCLUDE_DIR [OUT_DIR]" >&2; exit 2; }
build=$1
include=$2
out=${3:-out}
bin=$build/bin
runs=$out/report-runs
for n in 01 02 03 04 05 06 08; do
  [[ -x $bin/chapter-$n ]] || { echo "report_outputs: $bin/chapter-$n not built" >&2; exit 1; }
done
mkdir -p "$include" "$runs" "$out/chapter-08"
tmp=$(mktemp -d "$include/.outputs.XXXXXX")
trap 'rm -rf "$tmp"' EXIT

# One line on where a timing was taken: this machine, now.
machine() {
  local cpu
  cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo 2>/dev/null | head -n 1)
  printf '(measured by make report on the machine that built this report: %s, %s cores, load average %s, %s)\n' \
    "${cpu:-unknown CPU}" "$(nproc)" "$(cut -d' ' -f1 /proc/loadavg 2>/dev/null || echo '?')" \
    "$(date -u '+%Y-%m-%d %H:%M UTC')"
}

# run EXPECTED_STATUS CMD...: prints "$ CMD" and what CMD printed (stdout and stderr), and
# fails unless CMD exits with EXPECTED_STATUS.
run() {
  local want=$1 status=0
  shift
  echo "\$ $*"
  "$@" 2>&1 || status=$?
  if [[ $status -ne $want ]]; then
    echo "report_outputs: '$*' exited with $status, expected $want" >&2
    return 1
  fi
}

# publish NAME: moves the finished fragment into place (never half-written).
publish() {
  chmod 644 "$tmp/$1"
  mv "$tmp/$1" "$include/$1"
}

median() { sort -g | awk '{ v[NR] = $1 } END { if (NR) print (NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2) }'; }

# Chapter 01: the one-line error of each bad mesh.
for mesh in assets/meshes/bad/*; do
  run 1 "$bin/chapter-01" --mesh "$mesh"
done > "$tmp/chapter01_bad_meshes.txt"
publish chapter01_bad_meshes.txt

# Chapter 01: the program's load stage, over 11 fresh runs (each a first load).
{
  cmd=("$bin/chapter-01" --out "$runs/chapter-01")
  echo "\$ ${cmd[*]}      # 11 times; its load line each time"
  for _ in $(seq 11); do "${cmd[@]}" | grep -E '^  load ' || { echo "report_outputs: no load line from chapter-01" >&2; exit 1; }; done \
    > "$tmp/loads"
  cat "$tmp/loads"
  printf 'median of the 11 load times: %s ms\n' "$(awk '{ print $2 }' "$tmp/loads" | median)"
  machine
} > "$tmp/chapter01_load_times.txt"
publish chapter01_load_times.txt

# Chapter 02: camera 2, both readings (the program prints all four cameras).
{
  run 0 "$bin/chapter-02" --out "$runs/chapter-02" > "$tmp/c2"
  head -n 1 "$tmp/c2"
  echo "..."
  awk '/^  camera 2$/ { on = 1 } /^  camera 3$/ { on = 0 } on' "$tmp/c2"
  echo "..."
} > "$tmp/chapter02_camera2.txt"
grep -q "camera 2 as printed" "$tmp/chapter02_camera2.txt" || { echo "report_outputs: chapter-02 printed no camera 2" >&2; exit 1; }
publish chapter02_camera2.txt

# Chapter 03: how many vertices each picture's camera sees.
{
  run 0 "$bin/chapter-03" --out "$runs/chapter-03" > "$tmp/c3"
  grep -E '^\$|^  project ' "$tmp/c3"
} > "$tmp/chapter03_in_view.txt"
grep -q "project camera2_printed .* 0 vertices in view" "$tmp/chapter03_in_view.txt" \
  || { echo "report_outputs: chapter-03 printed no empty camera2_printed picture" >&2; exit 1; }
publish chapter03_in_view.txt

# Chapter 05: the cube's corners, area- against angle-weighted, and the bunny's largest and
# mean difference.
{
  run 0 "$bin/chapter-05" --out "$runs/chapter-05" > "$tmp/c5"
  head -n 1 "$tmp/c5"
  awk '/^  cube corner/ { on = 1 } on && /^  [0-9] / { print; next } on && !/^  cube corner/ { on = 0 } /^  cube corner/ { print }
       /^  area vs angle/ { print }' "$tmp/c5"
} > "$tmp/chapter05_normals.txt"
[[ $(grep -cE '^  [0-7] \(' "$tmp/chapter05_normals.txt") -eq 8 ]] \
  || { echo "report_outputs: chapter-05 printed no table of the cube's eight corners" >&2; exit 1; }
publish chapter05_normals.txt

# Chapter 04: the scan conversion's time and fragments, culled or not, exact or
# incremental stepping.
{
  for args in "" "--cull off" "--stepping incremental"; do
    # shellcheck disable=SC2086  # the options are words
    run 0 "$bin/chapter-04" --frames 101 $args --out "$runs/chapter-04" | grep -E '^\$|^  scan conversion '
  done > "$tmp/c4"
  cat "$tmp/c4"
  awk '/^  scan conversion / { ms[++n] = $3; for (i = 1; i <= NF; ++i) if ($(i + 1) == "fragments,") f[n] = $i }
       END {
         printf "no culling / culling: %.2f times the fragments (%d / %d), %.2f times the time\n", f[2] / f[1], f[2], f[1], ms[2] / ms[1]
         printf "incremental / direct stepping: %.2f times the time\n", ms[3] / ms[1]
       }' "$tmp/c4"
  machine
} > "$tmp/chapter04_scan_times.txt"
publish chapter04_scan_times.txt

# Chapter 04: the report's truncating buffer against the top-left rule on a fan.
{
  run 0 "$bin/chapter-04" --frames 1 --out "$runs/chapter-04" | grep -E '^\$|^  truncation demo '
} > "$tmp/chapter04_truncation.txt"
grep -q "truncation demo" "$tmp/chapter04_truncation.txt" || { echo "report_outputs: chapter-04 printed no truncation demo" >&2; exit 1; }
publish chapter04_truncation.txt

# Chapter 06: each picture's time, median of 21 renders.
{
  run 0 "$bin/chapter-06" --repeat 21 --out "$runs/chapter-06" > "$tmp/c6"
  grep -E '^\$|median of' "$tmp/c6"
  awk '/median of/ { ms[$1] = $2 }
       END {
         p = ms["bunny_phong_material2"]; g = ms["bunny_gouraud_material2"]; f = ms["bunny_flat_material2"]
         if (p > 0 && g > 0 && f > 0) printf "material 2: Phong / Gouraud %.1f times, Phong / flat %.1f times\n", p / g, p / f
       }' "$tmp/c6"
  machine
} > "$tmp/chapter06_times.txt"
publish chapter06_times.txt

# Chapter 08: the plain renderer's frame times (median of 20 frames), as a table, with the
# report's "about 14 minutes" against the first row.
rows=(
  "the report's bunny, 400×400, per-pixel Phong, camera 1 (Fig. 9)|"
  "the same, Gouraud|--shading gouraud"
  "the same, flat|--shading flat"
  "camera 2 (Fig. 10)|--camera 2"
  "the textured cube (Fig. 8)|--scene scenes/cube.json"
  "the benchmark scene, 400×400|--scene scenes/bench.json"
  "the report's bunny at 1920×1080, Phong|--size 1920x1080"
)
{
  echo '<table class="markdownTable">'
  echo '<tr class="markdownTableHead"><th class="markdownTableHeadNone">frame</th><th class="markdownTableHeadNone">command</th><th class="markdownTableHeadNone">median of 20 frames (ms)</th><th class="markdownTableHeadNone">fastest … slowest (ms)</th></tr>'
  k=0
  for row in "${rows[@]}"; do
    label=${row%%|*}
    args=${row#*|}
    # shellcheck disable=SC2086  # the options are words
    line=$("$bin/chapter-08" $args --renderer plain --frames 20 | grep -E '^frames=') \
      || { echo "report_outputs: chapter-08 $args --renderer plain --frames 20 printed no frames= line" >&2; exit 1; }
    median_ms=$(sed -n 's/.*median_ms=\([0-9.]*\).*/\1/p' <<<"$line")
    min_ms=$(sed -n 's/.*min_ms=\([0-9.]*\).*/\1/p' <<<"$line")
    max_ms=$(sed -n 's/.*max_ms=\([0-9.]*\).*/\1/p' <<<"$line")
    [[ $k -eq 0 ]] && first_ms=$median_ms
    k=$((k + 1))
    printf '<tr class="markdownTableRow%s"><td class="markdownTableBodyNone">%s</td><td class="markdownTableBodyNone"><code>%s</code></td><td class="markdownTableBodyNone" style="text-align:right">%s</td><td class="markdownTableBodyNone" style="text-align:right; white-space:nowrap">%s … %s</td></tr>\n' \
      "$([[ $((k % 2)) -eq 1 ]] && echo Odd || echo Even)" "$label" "${args:+$args }--renderer plain --frames 20" \
      "$median_ms" "$min_ms" "$max_ms"
  done
  echo '</table>'
  awk -v ms="$first_ms" -v m="$(machine | sed 's/&/\&amp;/g; s/</\&lt;/g')" -v program="$bin/chapter-08" '
    function grouped(n,   s) { s = sprintf("%.0f", n); while (s ~ /[0-9][0-9][0-9][0-9]/) sub(/[0-9][0-9][0-9]($|,)/, ",&", s); return s }
    BEGIN {
      printf "<p>Each row is one run of <code>%s</code> with the options shown %s. ", program, m
      printf "The report'\''s 14 minutes are 840,000 ms: %s times the first row.</p>\n", grouped(840000 / ms) }'
} > "$tmp/chapter08_times.html"
publish chapter08_times.html

# Chapter 08, Fig. 7 on the command line: the report's keys played, and what it printed.
{
  run 0 "$bin/chapter-08" --keys 2RB --assets assets --out "$out/chapter-08/fig7_keys_2RB.png"
} > "$tmp/fig7_command_line.txt"
publish fig7_command_line.txt
