#!/usr/bin/env python3
"""Draws the scene benchmark's plots (the results page shows them) from its table,
DIR/results.csv (written by `bench`, recorded by record_results.sh), as plain SVG in DIR:

  runtime_vs_error.svg  one panel per configuration measured under every variant: median
      frame time against RMSE, the Pareto front of Motor's variants joined and labelled
      (labels placed so that none overlaps another, a point or the front's line), every
      other variant and llvmpipe (the peer) by marker in the legend and by name in the table
      beside the panel, with each row's time as a multiple of llvmpipe's with culling.
      The front: Motor's whole frames that no other beats in both time and error (RMSE);
      re-shading after a light toggle is faster than any frame but is not one, and llvmpipe
      is what the front is held against, not one of the variants.
  scaling.svg  where the time goes: frame time against pixels (one
      panel per mesh) and against triangles (one panel per size) on log-log axes, the fast
      renderer's stages on one thread dashed beside the totals, a slope-1 guide (a cost that
      grows linearly runs parallel to it), and each stage's share of the one-thread frame.

Usage: plot_bench.py DIR
"""

import csv
import math
import os
import sys

FONT = "DejaVu Sans, sans-serif"
CHAR = 0.60  # width of an average character, in em (DejaVu Sans is about 0.55-0.62)

KINDS = {  # how each kind of row is drawn in the Pareto panels
    "plain": ("circle", "#7f7f7f", "the plain renderer (render(), 1 thread), a variant"),
    "fast": ("triangle", "#1f77b4", "the fast renderer (render_fast()), a variant"),
    "reshade": ("triangle-down", "#17becf", "re-shading after a light toggle (not a whole frame)"),
    "reference": ("square", "#000000", "the reference renderer (double precision)"),
    "peer-cull": ("diamond", "#ff7f0e", "Mesa llvmpipe with back-face culling"),
    "peer": ("diamond-open", "#ff7f0e", "Mesa llvmpipe, no culling"),
}
FRONT = "#d62728"
STAGE_COLOURS = ["#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#bcbd22", "#17becf"]
TOTALS = [  # (variant, colour, width, legend) of the totals in the scaling plot
    ("fast-2t", "#1f77b4", 2.5, "fast renderer, 2 threads"),
    ("fast-1t", "#000000", 2.5, "fast renderer, 1 thread"),
    ("llvmpipe-2t-cull", "#ff7f0e", 2.0, "llvmpipe with culling, 2 threads"),
    ("llvmpipe-1t-cull", "#d62728", 2.0, "llvmpipe with culling, 1 thread"),
    ("default", "#7f7f7f", 1.5, "plain renderer (the chapters'), 1 thread"),
]


def esc(text):
    return str(text).replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def text_width(text, size):
    return len(text) * size * CHAR


class Svg:
    def __init__(self, width, height):
        self.width, self.height, self.parts = width, height, []

    def add(self, element):
        self.parts.append(element)

    def text(self, x, y, content, size=11, anchor="start", fill="#000", weight="normal"):
        self.add(f'<text x="{x:.1f}" y="{y:.1f}" font-size="{size}" text-anchor="{anchor}" '
                 f'fill="{fill}" font-weight="{weight}">{esc(content)}</text>')

    def line(self, x1, y1, x2, y2, stroke, width=1.0, dash=""):
        extra = f' stroke-dasharray="{dash}"' if dash else ""
        self.add(f'<line x1="{x1:.1f}" y1="{y1:.1f}" x2="{x2:.1f}" y2="{y2:.1f}" stroke="{stroke}" '
                 f'stroke-width="{width}"{extra}/>')

    def polyline(self, points, stroke, width=1.5, dash=""):
        if len(points) < 2:
            return
        extra = f' stroke-dasharray="{dash}"' if dash else ""
        pts = " ".join(f"{x:.1f},{y:.1f}" for x, y in points)
        self.add(f'<polyline points="{pts}" fill="none" stroke="{stroke}" stroke-width="{width}"{extra}/>')

    def rect(self, x, y, w, h, fill, stroke="none"):
        self.add(f'<rect x="{x:.1f}" y="{y:.1f}" width="{w:.1f}" height="{h:.1f}" fill="{fill}" stroke="{stroke}"/>')

    def marker(self, shape, x, y, colour, r=4.5):
        if shape == "circle":
            self.add(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="{r}" fill="{colour}"/>')
        elif shape == "square":
            self.rect(x - r, y - r, 2 * r, 2 * r, colour)
        elif shape in ("triangle", "triangle-down"):
            s = 1 if shape == "triangle" else -1
            pts = f"{x:.1f},{y - s * r * 1.2:.1f} {x - r:.1f},{y + s * r * 0.8:.1f} {x + r:.1f},{y + s * r * 0.8:.1f}"
            self.add(f'<polygon points="{pts}" fill="{colour}"/>')
        else:  # diamond, diamond-open
            fill = "white" if shape.endswith("open") else colour
            pts = f"{x:.1f},{y - r * 1.3:.1f} {x + r:.1f},{y:.1f} {x:.1f},{y + r * 1.3:.1f} {x - r:.1f},{y:.1f}"
            self.add(f'<polygon points="{pts}" fill="{fill}" stroke="{colour}" stroke-width="1.5"/>')

    def save(self, path):
        body = "\n".join(self.parts)
        doc = (f'<svg xmlns="http://www.w3.org/2000/svg" width="{self.width:.0f}" height="{self.height:.0f}" '
               f'viewBox="0 0 {self.width:.0f} {self.height:.0f}" font-family="{FONT}">\n'
               f'<rect width="100%" height="100%" fill="white"/>\n{body}\n</svg>\n')
        tmp = path + ".tmp"
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(doc)
        os.replace(tmp, path)


class LogAxis:
    """Maps a positive value onto [a, b] pixels on a log scale spanning lo..hi (padded)."""

    def __init__(self, lo, hi, a, b):
        lo, hi = math.log10(lo), math.log10(hi)
        pad = max(0.08 * (hi - lo), 0.15)
        self.lo, self.hi, self.a, self.b = lo - pad, hi + pad, a, b

    log = True

    def __call__(self, v):
        return self.a + (math.log10(v) - self.lo) / (self.hi - self.lo) * (self.b - self.a)

    def inside(self, v):
        return self.lo <= math.log10(v) <= self.hi

    def ticks(self):
        """1-2-5 ticks inside the range, fewer when the range is wide."""
        steps = (1, 2, 5) if self.hi - self.lo < 3.5 else (1,)
        out = []
        for e in range(math.floor(self.lo), math.ceil(self.hi) + 1):
            for m in steps:
                v = m * 10 ** e
                if self.lo <= math.log10(v) <= self.hi:
                    out.append(v)
        return out


class LinearAxis:
    """Maps a value onto [a, b] pixels on a linear scale from 0 to hi (padded): for a time
    range narrow enough that a log axis would only crowd it."""

    log = False

    def __init__(self, hi, a, b):
        self.hi, self.a, self.b = hi * 1.1, a, b
        step = 10 ** math.floor(math.log10(self.hi / 5))
        self.step = next(m * step for m in (1, 2, 5, 10) if self.hi / (m * step) <= 7)

    def __call__(self, v):
        return self.a + v / self.hi * (self.b - self.a)

    def inside(self, v):
        return 0 <= v <= self.hi

    def ticks(self):
        return [i * self.step for i in range(int(self.hi / self.step) + 1)]


def time_axis(values, a, b):
    """Log when the times span more than a factor of 5, else linear from 0."""
    lo, hi = min(values), max(values)
    return LogAxis(lo, hi, a, b) if hi > 5 * lo else LinearAxis(hi, a, b)


def number(v):
    if v >= 1e6:
        return f"{v / 1e6:g}M"
    if v >= 1e3:
        return f"{v / 1e3:g}k"
    return f"{v:g}"


def frame(svg, x0, y0, w, h, xaxis, yaxis, xlabel, ylabel, title, xticks=None, yticks=None):
    """Grid, ticks and labels of one panel; xticks/yticks are (value, label) lists."""
    svg.rect(x0, y0, w, h, "none", "#444")
    for v, label in xticks or [(v, number(v)) for v in xaxis.ticks()]:
        x = xaxis(v)
        svg.line(x, y0, x, y0 + h, "#e3e3e3")
        svg.text(x, y0 + h + 14, label, 10, "middle")
    for v, label in yticks or [(v, number(v)) for v in yaxis.ticks()]:
        y = yaxis(v)
        svg.line(x0, y, x0 + w, y, "#e3e3e3")
        svg.text(x0 - 5, y + 3.5, label, 10, "end")
    svg.text(x0 + w / 2, y0 + h + 30, xlabel, 11, "middle")
    svg.add(f'<text x="{x0 - 44:.1f}" y="{y0 + h / 2:.1f}" font-size="11" text-anchor="middle" '
            f'transform="rotate(-90 {x0 - 44:.1f} {y0 + h / 2:.1f})">{esc(ylabel)}</text>')
    svg.text(x0 + w / 2, y0 - 8, title, 12, "middle", weight="bold")


def overlaps(a, b):
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def place_labels(points, obstacles, area, size):
    """Greedy placement: for each (x, y, text), the first of a ring of candidate spots at
    growing distance whose box stays inside `area` and overlaps no placed label and no
    obstacle (the markers, the front's line). Where every spot touches an obstacle, the
    first that overlaps no label is taken (a leader line then shows whose it is); where
    even that fails, the point goes unlabelled (its row is named in the table beside the
    panel) and a line on stderr says so. No two labels ever overlap.
    Returns (x, y, anchor, text, leader) per labelled point."""
    placed, boxes = [], []
    for px, py, label in points:
        w, h = text_width(label, size), size * 1.15
        choice = None
        for avoid in (obstacles, []):
            for dist in (7, 12, 20, 30, 44, 60, 80, 110, 150, 200):
                for dx, dy in ((1, -1), (1, 1), (-1, -1), (-1, 1), (1, 0), (-1, 0), (0, -1.4), (0, 1.6)):
                    lx = px + dx * dist
                    ly = py + dy * dist
                    if dx > 0:
                        box, anchor = (lx, ly - h / 2, lx + w, ly + h / 2), "start"
                    elif dx < 0:
                        box, anchor = (lx - w, ly - h / 2, lx, ly + h / 2), "end"
                    else:
                        box, anchor = (lx - w / 2, ly - h / 2, lx + w / 2, ly + h / 2), "middle"
                    inside = box[0] >= area[0] and box[2] <= area[2] and box[1] >= area[1] and box[3] <= area[3]
                    if inside and not any(overlaps(box, b) for b in boxes + avoid):
                        choice = (lx, ly + size * 0.35, anchor, label, dist > 12)
                        boxes.append(box)
                        break
                if choice:
                    break
            if choice:
                break
        if choice is None:
            print(f"plot: no free place for the label '{label}': it is named in the table only", file=sys.stderr)
            continue
        placed.append(choice)
    return placed


def kind_of(variant, kind):
    if kind == "peer":
        return "peer-cull" if variant.endswith("-cull") else "peer"
    if variant == "double-reference":
        return "reference"
    if variant.startswith("reshade"):
        return "reshade"
    return "fast" if variant.startswith("fast") else "plain"


def read_table(directory):
    path = os.path.join(directory, "results.csv")
    if not os.path.exists(path):
        raise SystemExit(f"plot: {path} not found (run the benchmark first)")
    with open(path, encoding="utf-8", newline="") as f:
        return list(csv.DictReader(f))


def pareto_configurations(table):
    """Per configuration measured under every variant (it has a subpixel-0 row), its rows
    as {ms, rmse, kind, variant}, kind being front, other or peer."""
    groups = {}
    for r in table:
        groups.setdefault((r["scene"], int(r["width"]), int(r["height"])), []).append(r)
    out = []
    for (scene, width, height), rows in groups.items():
        if not any(r["variant"] == "subpixel-0" for r in rows):
            continue
        points = [{"ms": float(r["median_ms"]), "rmse": float(r["rmse"]), "variant": r["variant"]} for r in rows]
        competes = [not p["variant"].startswith(("reshade", "llvmpipe")) for p in points]
        for p, c in zip(points, competes):
            beaten = any(c2 and q is not p and q["ms"] <= p["ms"] and q["rmse"] <= p["rmse"]
                         and (q["ms"] < p["ms"] or q["rmse"] < p["rmse"]) for q, c2 in zip(points, competes))
            p["kind"] = "peer" if p["variant"].startswith("llvmpipe") else "front" if c and not beaten else "other"
        out.append((f"{scene} {width}×{height}", points))
    return out


FLOOR = 1e-3  # RMSE 0 (the reference itself, llvmpipe where it agrees) cannot go on a log axis


def pareto_panel(svg, rows, title, top):
    x0, y0, w, h = 70, top + 30, 430, 300
    xaxis = time_axis([r["ms"] for r in rows], x0, x0 + w)
    errs = [max(r["rmse"], FLOOR) for r in rows]
    yaxis = LogAxis(min(errs), max(errs), y0 + h, y0)
    yticks = [(v, number(v)) for v in yaxis.ticks() if v > FLOOR * 1.5]
    yticks.append((FLOOR, "0"))
    frame(svg, x0, y0, w, h, xaxis, yaxis, "median frame time (ms" + (", log)" if xaxis.log else ")"),
          "RMSE against the reference (log)",
          title, yticks=yticks)
    xy = [(xaxis(r["ms"]), yaxis(max(r["rmse"], FLOOR))) for r in rows]
    # By position only: two front points at the same pixel must not compare their rows.
    front = sorted(((p, r) for p, r in zip(xy, rows) if r["kind"] == "front"), key=lambda pr: pr[0])
    svg.polyline([p for p, _ in front], FRONT, 2)
    for (x, y), r in zip(xy, rows):
        shape, colour, _ = KINDS[kind_of(r["variant"], r["kind"])]
        svg.marker(shape, x, y, FRONT if r["kind"] == "front" else colour, 5 if r["kind"] == "front" else 4)
    obstacles = [(x - 6, y - 7, x + 6, y + 7) for x, y in xy]
    for ((ax, ay), _), ((bx, by), _) in zip(front, front[1:]):  # the front's line, every few pixels
        steps = max(1, int(math.hypot(bx - ax, by - ay) / 5))
        for i in range(steps + 1):
            x, y = ax + (bx - ax) * i / steps, ay + (by - ay) * i / steps
            obstacles.append((x - 1.5, y - 1.5, x + 1.5, y + 1.5))
    labels = place_labels([(x, y, r["variant"]) for (x, y), r in front], obstacles,
                          (x0 + 2, y0 + 2, x0 + w - 2, y0 + h - 2), 10)
    for ((px, py), _), (lx, ly, anchor, label, leader) in zip(front, labels):
        if leader:
            svg.line(px, py, lx, ly - 3.5, FRONT, 0.7)
        svg.text(lx, ly, label, 10, anchor, FRONT)
    # The table beside the panel: every row, fastest first, as a multiple of llvmpipe's.
    peer = next((r["ms"] for r in rows if r["variant"] == "llvmpipe-2t-cull"), None)
    tx, ty = x0 + w + 20, y0 + 4
    svg.text(tx, ty, "variant", 9.5, weight="bold")
    svg.text(tx + 215, ty, "ms", 9.5, "end", weight="bold")
    svg.text(tx + 262, ty, "RMSE", 9.5, "end", weight="bold")
    if peer:
        svg.text(tx + 310, ty, "× llvm 2t", 9.5, "end", weight="bold")
    step = min(13.0, (h + 20) / max(len(rows), 1))
    for i, r in enumerate(sorted(rows, key=lambda r: r["ms"])):
        y = ty + (i + 1) * step
        shape, colour, _ = KINDS[kind_of(r["variant"], r["kind"])]
        on_front = r["kind"] == "front"
        svg.marker(shape, tx + 4, y - 3.5, FRONT if on_front else colour, 3)
        fill = FRONT if on_front else "#000"
        svg.text(tx + 12, y, r["variant"], 9.5, fill=fill, weight="bold" if on_front else "normal")
        svg.text(tx + 215, y, f"{r['ms']:.3g}", 9.5, "end", fill)
        svg.text(tx + 262, y, f"{r['rmse']:.3g}", 9.5, "end", fill)
        if peer:
            svg.text(tx + 310, y, f"{r['ms'] / peer:.2f}", 9.5, "end", fill)
    return y0 + h + 50


def legend(svg, x, y, entries, columns, width):
    """entries: (draw(svg, x, y), text); laid out in `columns` columns of `width` pixels."""
    for i, (draw, label) in enumerate(entries):
        cx, cy = x + (i % columns) * width, y + (i // columns) * 16
        draw(svg, cx, cy)
        svg.text(cx + 26, cy + 4, label, 10.5)
    return y + ((len(entries) + columns - 1) // columns) * 16


def plot_pareto(out, table):
    panels = pareto_configurations(table)
    if not panels:  # a run with --table or --only: no front to draw, and no stale plot left
        path = os.path.join(out, "runtime_vs_error.svg")
        if os.path.exists(path):
            os.remove(path)
        return None
    svg = Svg(860, 60 + 390 * len(panels))
    present = {kind_of(r["variant"], r["kind"]) for _, rows in panels for r in rows}
    kinds = [k for k in KINDS if k in present]
    entries = [(lambda s, x, y, k=k: s.marker(KINDS[k][0], x + 8, y, KINDS[k][1]), KINDS[k][2]) for k in kinds]
    entries.insert(0, (lambda s, x, y: (s.line(x, y, x + 18, y, FRONT, 2), s.marker("circle", x + 9, y, FRONT, 4)),
                       "the Pareto front of Motor's variants (labelled; no variant beats one in both)"))
    top = legend(svg, 70, 16, entries, 2, 400) + 10
    for title, rows in panels:
        top = pareto_panel(svg, rows, title, top)
    svg.height = top
    svg.save(os.path.join(out, "runtime_vs_error.svg"))
    return os.path.join(out, "runtime_vs_error.svg")


MESHES = [("bench:bunny3k", "3.7k bunny"), ("bench:bunny69k", "69k bunny"), ("bench:bunny1m", "1.1M bunny")]
SIZES = [((400, 400), "400×400"), ((1920, 1080), "1920×1080"), ((3840, 2160), "3840×2160")]


def scaling_panel(svg, series, x0, y0, w, h, xlabel, title, xticks):
    """series: (points [(x, ms)], colour, width, dash); x is pixels or triangles."""
    xs = [x for pts, *_ in series for x, _ in pts]
    ys = [y for pts, *_ in series for _, y in pts]
    if not xs:
        svg.text(x0 + w / 2, y0 + h / 2, "(not measured in this run)", 11, "middle")
        return
    xaxis = LogAxis(min(xs), max(xs), x0, x0 + w)
    yaxis = LogAxis(min(ys), max(ys), y0 + h, y0)
    frame(svg, x0, y0, w, h, xaxis, yaxis, xlabel, "ms per frame (log)", title,
          xticks=[(v, label) for v, label in xticks if xaxis.inside(v)])
    # Slope 1 through the lowest total's first point: a linear cost runs parallel to it.
    base = min((pts[0] for pts, *_ in series if pts), key=lambda p: p[1])
    span = min(max(xs) / base[0], 10 ** yaxis.hi / base[1])  # kept inside the panel
    if span > 1:
        svg.line(xaxis(base[0]), yaxis(base[1]), xaxis(base[0] * span), yaxis(base[1] * span), "#b0b0b0", 1.2, "2 4")
    for pts, colour, width, dash in series:
        pts = sorted(pts)
        svg.polyline([(xaxis(x), yaxis(y)) for x, y in pts], colour, width, dash)
        for x, y in pts:
            svg.marker("circle", xaxis(x), yaxis(y), colour, 2.5 if dash else 3.2)


def plot_scaling(out, rows):
    stages = [c for c in (rows[0].keys() if rows else []) if c.startswith("stage_")]
    table = {}
    for r in rows:
        table[(r["variant"], r["scene"], int(r["width"]), int(r["height"]))] = r
    triangles = {r["scene"]: int(r["triangles"]) for r in rows}

    def ms(variant, scene, size, column="median_ms"):
        r = table.get((variant, scene, *size))
        return float(r[column]) if r and r.get(column) not in (None, "") else None

    def series_for(points_of):
        out_series = []
        for variant, colour, width, _ in TOTALS:
            out_series.append((points_of(variant, "median_ms"), colour, width, ""))
        for i, s in enumerate(stages):
            out_series.append((points_of("fast-1t", s), STAGE_COLOURS[i % len(STAGE_COLOURS)], 1.3, "5 3"))
        return out_series

    pw, ph, gap = 250, 200, 85
    svg = Svg(80 + 3 * (pw + gap), 100)
    measured = {r["variant"] for r in rows}
    entries = [(lambda s, x, y, c=c, wd=wd: s.line(x, y, x + 20, y, c, wd), label)
               for variant, c, wd, label in TOTALS if variant in measured]
    entries += [(lambda s, x, y, c=STAGE_COLOURS[i % len(STAGE_COLOURS)]: s.line(x, y, x + 20, y, c, 1.3, "5 3"),
                 f"fast renderer, 1 thread: {s[6:-3]} stage") for i, s in enumerate(stages)]
    entries.append((lambda s, x, y: s.line(x, y, x + 20, y, "#b0b0b0", 1.2, "2 4"),
                    "slope 1: a cost proportional to the axis"))
    top = legend(svg, 80, 18, entries, 3, 330) + 30
    pixel_ticks = [(w * h, label) for (w, h), label in SIZES]
    for i, (scene, name) in enumerate(MESHES):
        series = series_for(lambda v, col, scene=scene: [
            (w * h, t) for (w, h), _ in SIZES if (t := ms(v, scene, (w, h), col)) is not None and t > 0])
        scaling_panel(svg, series, 80 + i * (pw + gap), top, pw, ph, "pixels (log)", f"{name}: time against pixels",
                      pixel_ticks)
    top += ph + 80
    tri_ticks = [(triangles[s], name.split()[0]) for s, name in MESHES if s in triangles]
    for i, ((w, h), label) in enumerate(SIZES):
        series = series_for(lambda v, col, size=(w, h): [
            (triangles[s], t) for s, _ in MESHES if s in triangles and (t := ms(v, s, size, col)) is not None and t > 0])
        scaling_panel(svg, series, 80 + i * (pw + gap), top, pw, ph, "triangles (log)",
                      f"{label}: time against triangles", tri_ticks)
    top += ph + 75
    top = stage_shares(svg, stages, ms, top)
    svg.height = top
    svg.save(os.path.join(out, "scaling.svg"))
    return os.path.join(out, "scaling.svg")


def stage_shares(svg, stages, ms, top):
    """One bar per mesh and size: each stage's share of the fast renderer's one-thread frame."""
    if not stages:
        return top
    svg.text(80, top, "Where the one-thread frame goes: each stage's share of the fast renderer's stages", 12,
             weight="bold")
    top += 8
    x = 80
    for i, s in enumerate(stages):
        name = s[6:-3]
        svg.rect(x, top + 2, 12, 10, STAGE_COLOURS[i % len(STAGE_COLOURS)])
        svg.text(x + 16, top + 11, name, 10.5)
        x += 30 + text_width(name, 10.5)
    top += 18
    x0, bar_w = 200, 640
    for scene, name in MESHES:
        for size, label in SIZES:
            parts = [ms("fast-1t", scene, size, s) for s in stages]
            if any(p is None for p in parts) or sum(parts) <= 0:
                continue
            total = sum(parts)
            svg.text(x0 - 8, top + 12, f"{name}, {label}", 10.5, "end")
            x = x0
            for i, p in enumerate(parts):
                wd = bar_w * p / total
                svg.rect(x, top + 2, wd, 14, STAGE_COLOURS[i % len(STAGE_COLOURS)])
                share = f"{100 * p / total:.0f}%"
                if wd > text_width(share, 9.5) + 4:
                    svg.text(x + wd / 2, top + 12.5, share, 9.5, "middle", "white")
                x += wd
            svg.text(x0 + bar_w + 8, top + 12, f"{total:.3g} ms", 10.5)
            top += 19
    return top + 20


def main():
    if len(sys.argv) != 2:
        raise SystemExit("usage: plot_bench.py DIR")
    out = sys.argv[1]
    table = read_table(out)
    pareto = plot_pareto(out, table)
    print(f"plot: wrote {pareto}" if pareto else
          f"plot: no runtime_vs_error.svg: {out}/results.csv has no configuration measured under every variant")
    print(f"plot: wrote {plot_scaling(out, table)}")


if __name__ == "__main__":
    main()
