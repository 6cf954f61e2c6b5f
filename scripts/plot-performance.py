#!/usr/bin/env python3
"""Plots and tables from the benchmark results of scripts/run-benchmarks.sh.

usage: plot-performance.py RESULTS_DIR DOCS_DIR

Writes DOCS_DIR/performance-load.svg (PLY load time against file size, per format, next to
just reading the bytes) and DOCS_DIR/performance-frames.svg (frame time per mode on 1M
triangles at 1024x768, next to the minimal loop), and prints a Markdown summary (also written
to RESULTS_DIR/summary.md). The SVG is written by hand, with the standard library only, so the
plots need nothing installed and come out the same wherever they are made.
"""

import json
import pathlib
import sys
from xml.sax.saxutils import escape

FORMATS = ["ascii", "binary_little_endian", "binary_big_endian"]
COLOURS = ["#d62728", "#1f77b4", "#2ca02c", "#7f7f7f", "#9467bd"]
FONT = 'font-family="sans-serif" font-size="12"'


def load_runs(path):
    """Benchmark runs of a Google Benchmark JSON file, by name."""
    data = json.loads(pathlib.Path(path).read_text())
    return {run["name"]: run for run in data["benchmarks"] if run.get("run_type") != "aggregate"}


def milliseconds(run):
    scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[run["time_unit"]]
    return run["real_time"] * scale


def nice_ceiling(value):
    """A round number at or above value, for an axis end."""
    step = 10 ** (len(str(int(max(value, 1)))) - 1)
    for factor in (1, 2, 2.5, 5, 10):
        if factor * step >= value:
            return factor * step
    return 10 * step


class Svg:
    def __init__(self, width, height):
        self.width, self.height = width, height
        self.items = []

    def line(self, x1, y1, x2, y2, colour="#000", width=1, dash=None):
        dashes = f' stroke-dasharray="{dash}"' if dash else ""
        self.items.append(
            f'<line x1="{x1:.1f}" y1="{y1:.1f}" x2="{x2:.1f}" y2="{y2:.1f}" '
            f'stroke="{colour}" stroke-width="{width}"{dashes}/>'
        )

    def polyline(self, points, colour, dash=None):
        path = " ".join(f"{x:.1f},{y:.1f}" for x, y in points)
        dashes = f' stroke-dasharray="{dash}"' if dash else ""
        self.items.append(
            f'<polyline points="{path}" fill="none" stroke="{colour}" stroke-width="2"{dashes}/>'
        )
        for x, y in points:
            self.items.append(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="3" fill="{colour}"/>')

    def rect(self, x, y, w, h, colour):
        self.items.append(
            f'<rect x="{x:.1f}" y="{y:.1f}" width="{w:.1f}" height="{h:.1f}" fill="{colour}"/>'
        )

    def text(self, x, y, content, anchor="start", bold=False):
        weight = ' font-weight="bold"' if bold else ""
        self.items.append(
            f'<text x="{x:.1f}" y="{y:.1f}" text-anchor="{anchor}" {FONT}{weight}>'
            f"{escape(content)}</text>"
        )

    def save(self, path):
        body = "\n".join(self.items)
        pathlib.Path(path).write_text(
            f'<svg xmlns="http://www.w3.org/2000/svg" width="{self.width}" '
            f'height="{self.height}" viewBox="0 0 {self.width} {self.height}">\n'
            f'<rect width="100%" height="100%" fill="white"/>\n{body}\n</svg>\n'
        )


def plot_load(ply_runs, path, subtitle):
    """Load time against file size, one line per format, dashed: reading the bytes only."""
    series = []
    for kind, label_suffix, dash in (("loadPly", "", None), ("readFileBytes", " (read only)", "5,4")):
        for index, name in enumerate(FORMATS):
            points = sorted(
                (run["file_bytes"] / 1e6, milliseconds(run))
                for key, run in ply_runs.items()
                if key.startswith(kind + f"/{index}/")
            )
            if points:
                series.append((name.replace("_", " ") + label_suffix, points, COLOURS[index], dash))
    svg = Svg(720, 440)
    left, top, right, bottom = 70, 50, 500, 380
    max_x = nice_ceiling(max(x for _, pts, _, _ in series for x, _ in pts))
    max_y = nice_ceiling(max(y for _, pts, _, _ in series for _, y in pts))
    svg.text(left, 22, "PLY load time against file size (250K, 1M, 4M triangles)", bold=True)
    svg.text(left, 38, subtitle)
    for i in range(6):
        x = left + (right - left) * i / 5
        y = bottom - (bottom - top) * i / 5
        svg.line(x, bottom, x, top, "#ddd")
        svg.line(left, y, right, y, "#ddd")
        svg.text(x, bottom + 16, f"{max_x * i / 5:g}", "middle")
        svg.text(left - 6, y + 4, f"{max_y * i / 5:g}", "end")
    svg.line(left, bottom, right, bottom)
    svg.line(left, bottom, left, top)
    svg.text((left + right) / 2, bottom + 36, "file size (MB)", "middle")
    svg.text(16, (top + bottom) / 2, "ms", "middle")
    for n, (label, points, colour, dash) in enumerate(series):
        svg.polyline(
            [
                (left + (right - left) * x / max_x, bottom - (bottom - top) * y / max_y)
                for x, y in points
            ],
            colour,
            dash,
        )
        svg.line(right + 20, top + 10 + n * 20, right + 50, top + 10 + n * 20, colour, 2, dash)
        svg.text(right + 56, top + 14 + n * 20, label)
    svg.save(path)


def frame_rows(render_runs):
    """(mesh, mode, igstudio ms, floor ms, floor without culling ms) per mode, in run order."""
    rows = []
    for key, run in render_runs.items():
        if key.startswith("frameAgainstFloor/"):
            mesh, mode = run["label"].split(", ", 1)
            rows.append((mesh, mode, run["igstudio_ms"], run["floor_ms"], run["floor_unculled_ms"]))
    return rows


def style_rows(render_runs):
    """(mesh, mode, style ms, solid ms, fastest-frame ratio, median ratio, CPU ratio) per run."""
    return [
        (*run["label"].split(", ", 1), run["style_ms"], run["solid_ms"], run["ratio"],
         run["median_ratio"], run["cpu_ratio"])
        for key, run in render_runs.items()
        if key.startswith("styleAgainstSolid/")
    ]


def pick_rows(render_runs):
    """(mesh, pick ms, fill ms) per mesh."""
    return [
        (run["label"].split(", ")[0], run["pick_ms"], run["fill_ms"])
        for key, run in render_runs.items()
        if key.startswith("pickAgainstFill/")
    ]


def plot_frames(render_runs, path, subtitle):
    """Horizontal bars per mesh and mode: igstudio's frame, the floor loop's with the same
    culling, the floor loop's without culling; then the pick."""
    rows = [(f"{mesh}: {mode}", (ours, floor, unculled)) for mesh, mode, ours, floor, unculled in frame_rows(render_runs)]
    rows += [(f"{mesh}: pick (one pixel)", (pick, None, None)) for mesh, pick, _ in pick_rows(render_runs)]
    bar, gap = 9, 8
    top, left, right = 60, 250, 640
    height = top + len(rows) * (3 * bar + gap) + 50
    svg = Svg(760, height)
    svg.text(20, 22, "Frame time per mode, 1M triangles at 1024x768 (ms, lower is better)", bold=True)
    svg.text(20, 38, subtitle)
    max_ms = nice_ceiling(max(v for _, values in rows for v in values if v is not None))
    bottom = top + len(rows) * (3 * bar + gap)
    for i in range(6):
        x = left + (right - left) * i / 5
        svg.line(x, top - 4, x, bottom, "#ddd")
        svg.text(x, bottom + 16, f"{max_ms * i / 5:g}", "middle")
    colours = (COLOURS[1], COLOURS[3], "#c7c7c7")
    y = top
    for name, values in rows:
        svg.text(left - 8, y + 1.5 * bar + 4, name, "end")
        for n, value in enumerate(values):
            if value is not None:
                width = (right - left) * value / max_ms
                svg.rect(left, y + n * bar, width, bar - 1, colours[n])
                svg.text(left + width + 4, y + n * bar + bar - 1, f"{value:.0f}")
        y += 3 * bar + gap
    for n, name in enumerate(("igstudio", "minimal loop", "minimal loop, no culling")):
        svg.rect(left + n * 150, height - 26, 12, 10, colours[n])
        svg.text(left + n * 150 + 16, height - 17, name)
    svg.save(path)


def ratio(a, b):
    return f"{a / b:.2f}" if a is not None and b else "-"


def summary(results, render_runs, ply_runs, geometry_runs):
    lines = ["### Environment", "", "```"]
    lines += (results / "environment.txt").read_text().strip().splitlines()
    lines += ["```", "", "### Frames, 1M triangles at 1024x768 (ms)", ""]
    lines += [
        "| mesh | mode | igstudio | minimal loop | ratio | minimal loop, no culling | vs igstudio's solid fill |",
        "|---|---|---|---|---|---|---|",
    ]
    fills = {}
    for mesh, mode, ours, floor, unculled in frame_rows(render_runs):
        fills.setdefault(mesh, ours)
        lines.append(
            f"| {mesh} | {mode} | {ours:.1f} | {floor:.1f} | {ratio(ours, floor)} | {unculled:.1f} | "
            f"{ratio(ours, fills[mesh])} |"
        )
    styles = style_rows(render_runs)
    if styles:
        lines += ["", "### Fill styles against igstudio's solid fill, frame for frame in turn", ""]
        lines += [
            "| mesh | mode | style ms | solid ms | ratio | median ratio | CPU ratio |",
            "|---|---|---|---|---|---|---|",
        ]
        for mesh, mode, style_ms, solid_ms, fastest, median, cpu in styles:
            lines.append(
                f"| {mesh} | {mode} | {style_ms:.1f} | {solid_ms:.1f} | {fastest:.2f} | {median:.2f} | {cpu:.2f} |"
            )
    lines += ["", "| mesh | pick (ms) | solid fill frame (ms) | ratio |", "|---|---|---|---|"]
    for mesh, pick, fill in pick_rows(render_runs):
        lines.append(f"| {mesh} | {pick:.1f} | {fill:.1f} | {ratio(pick, fill)} |")
    first = [run for key, run in render_runs.items() if key.startswith("firstFrame/")]
    if first:
        lines += ["", "### First frame of a fresh renderer (upload + data built on first use, ms)", ""]
        lines += ["| mesh, mode | ms |", "|---|---|"]
        lines += [f"| {run['label']} | {milliseconds(run):.0f} |" for run in first]
    lines += ["", "### PLY load", "", "| format | triangles | MB | load ms | MB/s | read-only ms | load / read |", "|---|---|---|---|---|---|---|"]
    for key, run in ply_runs.items():
        if not key.startswith(("loadPly/", "loadPlyQuads/")):
            continue
        read = ply_runs.get(key.replace("loadPly", "readFileBytes"))
        load_ms = milliseconds(run)
        read_ms = milliseconds(read) if read else None
        size = run["file_bytes"] / 1e6
        read_text = f"{read_ms:.0f}" if read_ms is not None else "-"
        lines.append(
            f"| {run['label']} | {run['triangles']:.0f} | {size:.1f} | {load_ms:.0f} | {size / load_ms * 1e3:.0f} | "
            f"{read_text} | {ratio(load_ms, read_ms)} |"
        )
    lines += ["", "### Geometry, 1M triangles", "", "| benchmark | ms | rate |", "|---|---|---|"]
    for key, run in geometry_runs.items():
        rate = run.get("triangles/s") or run.get("vertices/s")
        unit = "triangles/s" if "triangles/s" in run else "vertices/s"
        lines.append(f"| {key.split('/')[0]} | {milliseconds(run):.1f} | {rate / 1e6:.1f}M {unit} |")
    for name in ("peak_memory.txt", "startup.txt", "first_frames.txt", "window_startup.txt"):
        if (results / name).exists():
            lines += ["", f"### {name[:-4].replace('_', ' ')}", "", "```"]
            lines += (results / name).read_text().strip().splitlines()
            lines += ["```"]
    return "\n".join(lines) + "\n"


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: plot-performance.py RESULTS_DIR DOCS_DIR")
    results, docs = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    environment = dict(
        line.split(": ", 1) for line in (results / "environment.txt").read_text().splitlines() if ": " in line
    )
    subtitle = (
        f"{environment.get('cpu', '?')}, {environment.get('nproc', '?')} cores, Mesa "
        f"{environment.get('mesa', '?')} llvmpipe; load average {environment.get('load average at start', '?')}"
    )
    ply_runs = load_runs(results / "ply_bench.json")
    render_runs = load_runs(results / "render_bench.json")
    geometry_runs = load_runs(results / "geometry_bench.json")
    plot_load(ply_runs, docs / "performance-load.svg", subtitle)
    plot_frames(render_runs, docs / "performance-frames.svg", subtitle)
    text = summary(results, render_runs, ply_runs, geometry_runs)
    (results / "summary.md").write_text(text)
    print(text)


if __name__ == "__main__":
    main()
