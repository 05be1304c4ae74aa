#!/usr/bin/env python3
"""tools/plot_bench.py draws both plots from a recorded run, and from one where two points of
a Pareto front fall on the same pixel (two variants with the same time and error: it once
failed there, comparing their rows to sort them)."""
import csv
import pathlib
import subprocess
import sys
import tempfile
import xml.dom.minidom

ROOT = pathlib.Path(__file__).resolve().parents[2]


def plot(rows, fields):
    with tempfile.TemporaryDirectory() as out:
        with open(pathlib.Path(out) / "results.csv", "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=fields)
            writer.writeheader()
            writer.writerows(rows)
        run = subprocess.run([sys.executable, str(ROOT / "tools" / "plot_bench.py"), out],
                             capture_output=True, text=True)
        assert run.returncode == 0, f"plot_bench.py failed:\n{run.stdout}{run.stderr}"
        for name in ("runtime_vs_error.svg", "scaling.svg"):
            svg = pathlib.Path(out) / name
            assert svg.is_file(), f"{name} not written"
            xml.dom.minidom.parse(str(svg))  # well-formed


def main():
    with open(ROOT / "docs" / "results" / "results.csv", newline="") as f:
        reader = csv.DictReader(f)
        fields, rows = reader.fieldnames, list(reader)
    plot(rows, fields)
    # The fastest fast row of the first configuration, twice under two names: both on the front.
    first = rows[0]["scene"], rows[0]["width"], rows[0]["height"]
    same = [r for r in rows if (r["scene"], r["width"], r["height"]) == first and r["variant"].startswith("fast")]
    best = min(same, key=lambda r: float(r["median_ms"]))
    twin = dict(best, variant=best["variant"] + "-twin")
    plot(rows + [twin], fields)
    print("plot_bench: both plots drawn, also with two front points on one pixel")


if __name__ == "__main__":
    main()
