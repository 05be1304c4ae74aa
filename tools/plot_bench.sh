#!/usr/bin/env bash
# Draws the scene benchmark's plots from DIR/results.csv (default out/bench), into DIR:
# runtime_vs_error.svg (run time against error per configuration, the Pareto front labelled)
# and scaling.svg (time against pixels and triangles, log-log, and each stage's share).
# tools/plot_bench.py draws them; see its docstring.
set -euo pipefail
exec python3 "$(dirname "$0")/plot_bench.py" "${1:-out/bench}"
