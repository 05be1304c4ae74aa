#!/usr/bin/env bash
# Turns the recorded benchmark run (DIR/results.csv and DIR/machine.txt, see
# record_results.sh) into the HTML fragments the results page includes (docs/results.md,
# \htmlinclude): results_machine.html (where and when it was measured),
# results_then_now.html (each scene's default frame time against the 2022 report's
# "about 14 minutes") and results_table.html (every row, by csv_to_html.sh).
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
trap 'rm -f "$outdir"/.machine.* "$outdir"/.then_now.*' EXIT
printf '<p><b>Measured</b> %s on a %s-core machine (%s), with <code>%s</code>; each frame on one thread.</p>\n' \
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
trap - EXIT

"$here/csv_to_html.sh" "$dir/results.csv" "$outdir/results_table.html"
