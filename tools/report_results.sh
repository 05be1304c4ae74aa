#!/usr/bin/env bash
# Turns the recorded benchmark run (DIR/results.csv and DIR/machine.txt, see
# record_results.sh) into the HTML fragments the results page includes (docs/results.md,
# \htmlinclude): results_machine.html (where and when it was measured),
# results_headline.html (the fast renderer on 2 threads and on 1, the plain renderer and
# Mesa's llvmpipe on each benchmark mesh and size, the ratios Motor/llvmpipe, and the fast
# renderer's largest stage on one thread),
# results_then_now.html (each scene's default frame time against the 2022 report's
# "about 14 minutes"), results_skips.html (the fast renderer with each skip switched off in
# turn, for the "Making it fast" page, docs/making_it_fast.md) and results_table.html (every
# row, by csv_to_html.sh).
# Usage: report_results.sh DIR OUTDIR
set -euo pipefail
dir=$1
outdir=$2
here=$(dirname "$0")
for f in results.csv machine.txt; do
  [[ -f "$dir/$f" ]] || { echo "report_results: $dir/$f not found (make report-results records it)" >&2; exit 1; }
done
mkdir -p "$outdir"
value() { sed -n "s/^$1=//p" "$dir/machine.txt" | head -n 1; }
esc() { sed 's/&/\&amp;/g; s/</\&lt;/g; s/>/\&gt;/g' <<<"$1"; }

tmp=$(mktemp "$outdir/.machine.XXXXXX")
trap 'rm -f "$outdir"/.machine.* "$outdir"/.then_now.* "$outdir"/.skips.* "$outdir"/.headline.*' EXIT
load=$(value load)
printf '<p><b>Measured</b> %s on a %s-core machine (%s), with <code>%s</code>; each frame on the threads its row says (the plain renderer and the reference on one).%s</p>\n' \
  "$(esc "$(value date)")" "$(esc "$(value cores)")" "$(esc "$(value cpu)")" "$(esc "$(value command)")" \
  "${load:+ The machine was shared: load averages $(esc "$load") (1, 5 and 15 minutes) as the run ended.}" > "$tmp"
chmod 644 "$tmp"
mv "$tmp" "$outdir/results_machine.html"

# The headline: per benchmark mesh and size, what a user gets (the fast renderer on every
# core: 2 threads here, as chapter-08 --frames and the window draw) beside the fast renderer
# on 1 thread, the plain renderer the chapters teach, and llvmpipe with back-face culling (the
# fairer peer: the fast renderer culls too), with each ratio Motor/llvmpipe (below 1: Motor
# is faster); and the fast renderer's largest stage on one thread, with its share.
tmp=$(mktemp "$outdir/.headline.XXXXXX")
awk -F, '
  function cell(s) { return "<td class=\"markdownTableBodyNone\" style=\"text-align:right; white-space:nowrap\">" s "</td>" }
  function text(s) { return "<td class=\"markdownTableBodyNone\" style=\"white-space:nowrap\">" s "</td>" }
  function head(s) { return "<th class=\"markdownTableHeadNone\">" s "</th>" }
  function ms(v) { return v == "" ? "—" : v }
  function ratio(a, b) { return (a == "" || b == "" || b + 0 <= 0) ? "—" : sprintf("%.2f", a / b) }
  NR == 1 {
    for (i = 1; i <= NF; ++i) { col[$i] = i; if ($i ~ /^stage_/) stage[++stages] = $i }
    next
  }
  $col["scene"] ~ /^bench:/ {
    key = $col["scene"] SUBSEP $col["width"] "×" $col["height"]
    if (!(key in seen)) { seen[key] = 1; keys[++n] = key; tris[key] = $col["triangles"] }
    t[key, $col["variant"]] = $col["median_ms"]
    if ($col["variant"] == "fast-1t" && stages > 0) {
      total = 0; best = 0
      for (s = 1; s <= stages; ++s) { v = $col[stage[s]] + 0; total += v; if (v > best) { best = v; name = stage[s] } }
      if (total > 0) { sub(/^stage_/, "", name); sub(/_ms$/, "", name); top[key] = sprintf("%s %.0f%%", name, 100 * best / total) }
    }
  }
  END {
    print "<div style=\"overflow-x:auto\"><table class=\"markdownTable\" style=\"font-size:90%\">"
    printf "<tr class=\"markdownTableHead\">%s%s%s", head("mesh"), head("triangles"), head("size")
    printf "%s%s%s", head("fast renderer, 2 threads (ms)"), head("fast renderer, 1 thread"), head("plain renderer, 1 thread")
    printf "%s%s", head("llvmpipe with culling, 2 threads"), head("llvmpipe with culling, 1 thread")
    printf "%s%s%s</tr>\n", head("Motor / llvmpipe, 2 threads"), head("Motor / llvmpipe, 1 thread"), head("largest stage, 1 thread")
    order["bench:bunny3k"] = 1; order["bench:bunny69k"] = 2; order["bench:bunny1m"] = 3
    rows = 0
    for (o = 1; o <= 3; ++o)
      for (k = 1; k <= n; ++k) {
        split(keys[k], part, SUBSEP)
        if (order[part[1]] != o) continue
        key = keys[k]; mesh = part[1]; sub(/^bench:/, "", mesh)
        label = mesh == "bunny3k" ? "3.7k bunny" : mesh == "bunny69k" ? "69k bunny" : mesh == "bunny1m" ? "1.1M bunny" : mesh
        printf "<tr class=\"markdownTableRow%s\">%s%s%s", (++rows % 2 ? "Odd" : "Even"), text(label), cell(tris[key]), text(part[2])
        printf "%s%s%s", cell("<b>" ms(t[key, "fast-2t"]) "</b>"), cell(ms(t[key, "fast-1t"])), cell(ms(t[key, "default"]))
        printf "%s%s", cell(ms(t[key, "llvmpipe-2t-cull"])), cell(ms(t[key, "llvmpipe-1t-cull"]))
        printf "%s%s%s</tr>\n", cell("<b>" ratio(t[key, "fast-2t"], t[key, "llvmpipe-2t-cull"]) "</b>"), \
          cell(ratio(t[key, "fast-1t"], t[key, "llvmpipe-1t-cull"])), text(top[key] == "" ? "—" : top[key])
      }
    print "</table></div>"
    if (rows == 0) print "<p>(The recorded run has no rows of the benchmark scene.)</p>"
  }
' "$dir/results.csv" > "$tmp"
chmod 644 "$tmp"
mv "$tmp" "$outdir/results_headline.html"

# The 2022 report: "about 14 minutes" for the bunny, 14 × 60 000 ms.
tmp=$(mktemp "$outdir/.then_now.XXXXXX")
awk -F, '
  NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
  $col["variant"] == "default" { rows[++n] = $0 }
  END {
    print "<table class=\"markdownTable\">"
    print "<tr class=\"markdownTableHead\"><th class=\"markdownTableHeadNone\">scene</th><th class=\"markdownTableHeadNone\">triangles</th><th class=\"markdownTableHeadNone\">size</th><th class=\"markdownTableHeadNone\">median frame (ms)</th><th class=\"markdownTableHeadNone\">times faster than ≈ 14 min</th></tr>"
    print "<tr class=\"markdownTableRowOdd\"><td class=\"markdownTableBodyNone\">2022 report, the bunny (AMD FX-8370)</td><td class=\"markdownTableBodyNone\" style=\"text-align:right\">—</td><td class=\"markdownTableBodyNone\">400×400</td><td class=\"markdownTableBodyNone\" style=\"text-align:right\">≈ 840000</td><td class=\"markdownTableBodyNone\" style=\"text-align:right\">1</td></tr>"
    for (k = 1; k <= n; ++k) {
      split(rows[k], f, ",")
      ms = f[col["median_ms"]]
      printf "<tr class=\"markdownTableRow%s\"><td class=\"markdownTableBodyNone\">%s</td><td class=\"markdownTableBodyNone\" style=\"text-align:right\">%s</td><td class=\"markdownTableBodyNone\">%s×%s</td><td class=\"markdownTableBodyNone\" style=\"text-align:right\">%s</td><td class=\"markdownTableBodyNone\" style=\"text-align:right\">%s</td></tr>\n", \
        (k % 2 ? "Even" : "Odd"), f[col["scene"]], f[col["triangles"]], f[col["width"]], f[col["height"]], ms, \
        (ms > 0 ? sprintf("%.0f", 840000 / ms) : "—")
    }
    print "</table>"
  }
' "$dir/results.csv" > "$tmp"
chmod 644 "$tmp"
mv "$tmp" "$outdir/results_then_now.html"

# The skips: per configuration that switches every skip off in turn (it has a
# fast-2t-no-cull-back row), each variant's median against fast-2t's (how many times longer
# the frame takes without that skip), and how many pixels of any fast row differ from
# render()'s frame in any bit (plain_diff).
tmp=$(mktemp "$outdir/.skips.XXXXXX")
awk -F, '
  function cell(s) { return "<td class=\"markdownTableBodyNone\" style=\"text-align:right; white-space:nowrap\">" s "</td>" }
  function head(s) { return "<th class=\"markdownTableHeadNone\">" s "</th>" }
  NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
  {
    key = $col["scene"] " " $col["width"] "×" $col["height"]
    ms[key, $col["variant"]] = $col["median_ms"]
    if ($col["variant"] == "fast-2t-no-cull-back" && !(key in shown)) { shown[key] = 1; keys[++n] = key }
    d = $col["plain_diff"]
    if ($col["variant"] ~ /^(fast|reshade)-/ && d != "" && d + 0 >= 0 && (!(key in diff) || d + 0 > diff[key] + 0)) diff[key] = d
  }
  END {
    split("fast-2t|fast-2t-no-cull-frustum|fast-2t-no-cull-back|fast-2t-no-cull-small|fast-2t-no-visbuffer|fast-2t-no-specialise|fast-2t-no-skips|fast-1t|fast-1t-no-skips|reshade-2t|default", v, "|")
    label["fast-2t"] = "every skip on, 2 threads"
    label["fast-2t-no-cull-frustum"] = "without the view-volume test of whole meshes"
    label["fast-2t-no-cull-back"] = "without culling the back faces of closed meshes"
    label["fast-2t-no-cull-small"] = "without dropping triangles whose box holds no pixel centre"
    label["fast-2t-no-visbuffer"] = "without the visibility buffer (shade every fragment that passes the depth test)"
    label["fast-2t-no-specialise"] = "without the specialised, vectorised shading (and its specular skip)"
    label["fast-2t-no-skips"] = "without any of the skips above"
    label["fast-1t"] = "every skip on, 1 thread"
    label["fast-1t-no-skips"] = "no skip, 1 thread"
    label["reshade-2t"] = "re-shading from the visibility buffer after the blue light is toggled, 2 threads"
    label["default"] = "the plain renderer, render(), 1 thread"
    print "<div style=\"overflow-x:auto\"><table class=\"markdownTable\" style=\"font-size:85%\">"
    printf "<tr class=\"markdownTableHead\">%s", head("variant")
    for (k = 1; k <= n; ++k) printf "%s", head(keys[k])
    print "</tr>"
    for (r = 1; r in v; ++r) {
      name = v[r]
      printf "<tr class=\"markdownTableRow%s\"><td class=\"markdownTableBodyNone\" style=\"min-width:13em\">%s<br><code style=\"white-space:nowrap\">%s</code></td>", (r % 2 ? "Odd" : "Even"), label[name], name
      for (k = 1; k <= n; ++k) {
        t = ms[keys[k], name]; base = ms[keys[k], "fast-2t"]
        if (t == "") { printf "%s", cell("—"); continue }
        ratio = (name == "fast-2t" || base <= 0) ? "" : sprintf(" (×%.2f)", t / base)
        printf "%s", cell(t " ms" ratio)
      }
      print "</tr>"
    }
    printf "<tr class=\"markdownTableRow%s\"><td class=\"markdownTableBodyNone\">pixels of the fast rows that differ in any bit from render()&#39;s frame</td>", (r % 2 ? "Odd" : "Even")
    for (k = 1; k <= n; ++k) printf "%s", cell(diff[keys[k]] == "" ? "—" : diff[keys[k]])
    print "</tr>"
    print "</table></div>"
    if (n == 0) print "<p>(The recorded run has no rows that switch the skips off.)</p>"
  }
' "$dir/results.csv" > "$tmp"
chmod 644 "$tmp"
mv "$tmp" "$outdir/results_skips.html"
trap - EXIT

"$here/csv_to_html.sh" "$dir/results.csv" "$outdir/results_table.html"
