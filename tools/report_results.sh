#!/usr/bin/env bash
# Turns the recorded benchmark run (DIR/results.csv and DIR/machine.txt, see
# record_results.sh) into the HTML fragments the results page includes (docs/results.md,
# \htmlinclude): results_machine.html (where and when it was measured),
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
trap 'rm -f "$outdir"/.machine.* "$outdir"/.then_now.* "$outdir"/.skips.*' EXIT
printf '<p><b>Measured</b> %s on a %s-core machine (%s), with <code>%s</code>; each frame on one thread, except where a row says more (the fast renderer'"'"'s rows).</p>\n' \
  "$(esc "$(value date)")" "$(esc "$(value cores)")" "$(esc "$(value cpu)")" "$(esc "$(value command)")" > "$tmp"
chmod 644 "$tmp"
mv "$tmp" "$outdir/results_machine.html"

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
