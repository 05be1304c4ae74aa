#!/usr/bin/env bash
# Turns a CSV file with a header row (the benchmark's results.csv) into an HTML table that the
# report includes (docs/results.md, \htmlinclude), styled like the report's Markdown tables.
# Numbers are right-aligned. Usage: csv_to_html.sh IN.csv OUT.html
set -euo pipefail
in=$1
out=$2
[[ -f "$in" ]] || { echo "csv_to_html: $in not found" >&2; exit 1; }
tmp=$(mktemp "$out.XXXXXX")
trap 'rm -f "$tmp"' EXIT
awk -F, '
  function esc(s) { gsub(/&/, "\\&amp;", s); gsub(/</, "\\&lt;", s); gsub(/>/, "\\&gt;", s); return s }
  BEGIN { print "<div style=\"overflow-x:auto\"><table class=\"markdownTable\" style=\"font-size:85%; white-space:nowrap\">" }
  NR == 1 {
    printf "<tr class=\"markdownTableHead\">"
    # Long names may break after an underscore; the cells never break.
    for (i = 1; i <= NF; ++i) { h = esc($i); gsub(/_/, "_<wbr>", h); printf "<th class=\"markdownTableHeadNone\" style=\"white-space:normal\">%s</th>", h }
    print "</tr>"
    next
  }
  {
    printf "<tr class=\"markdownTableRow%s\">", (NR % 2 ? "Odd" : "Even")
    for (i = 1; i <= NF; ++i) {
      align = ($i ~ /^-?[0-9.]+$/) ? " style=\"text-align:right\"" : ""
      printf "<td class=\"markdownTableBodyNone\"%s>%s</td>", align, esc($i)
    }
    print "</tr>"
  }
  END { print "</table></div>" }
' "$in" > "$tmp"
chmod 644 "$tmp"
mv "$tmp" "$out"
trap - EXIT
