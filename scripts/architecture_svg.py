#!/usr/bin/env python3
"""Draws docs/architecture.svg, the generator's folders and their dependencies, from the
impactgen_add_stage(...) lines of generator/CMakeLists.txt (docs/architecture.md).

  scripts/architecture_svg.py            writes docs/architecture.svg
  scripts/architecture_svg.py --check    fails (exit 1) when docs/architecture.svg is stale

Deterministic: the same CMakeLists.txt gives the same bytes (the ctest test architecture_svg
compares them). A stage's column is the length of its longest dependency chain, so every arrow
points right, down the pipeline. Within a column, the stage with the longest chain after it comes
first (the main line support -> model -> symbolic -> codegen -> cli is the top row), ties in
their CMakeLists.txt order; an arrow that skips columns runs along its source's row, which is
empty in the columns between for this graph, and bends only in the last gap.
"""

import argparse
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
BOX_W, BOX_H, COL_GAP, ROW_GAP, MARGIN, TITLE_H = 150, 54, 60, 26, 20, 34


def parse_stages(cmake_text):
    """The stages in file order: name -> (stage dependencies, other public and private ones).
    Reads the calls, not the comments, so the picture follows what the build does."""
    text = re.sub(r"#[^\n]*", "", cmake_text)
    stages = {}
    for match in re.finditer(r"impactgen_add_stage\(([^)]*)\)", text):
        words = match.group(1).split()
        name, deps, others = words[0], [], []
        for word in words[1:]:
            if word in ("DEPENDS", "PRIVATE_DEPENDS"):
                continue
            target = word.split("::")[-1]
            (deps if word.startswith("impactgen::") else others).append(target)
        stages[name] = (deps, others)
    return stages


def columns(stages):
    """Each node's column: 0 without dependencies, else one more than its deepest dependency.
    Targets that are not stages (impactgen::runtime) are nodes of column 0."""
    col = {}

    def depth(name, seen=()):
        if name in seen:
            sys.exit(f"architecture_svg.py: dependency cycle through {name}")
        if name not in col:
            deps = stages.get(name, ([], []))[0]
            col[name] = 1 + max((depth(d, seen + (name,)) for d in deps), default=-1)
        return col[name]

    for name in stages:
        depth(name)
    return col


def escape(text):
    """Text safe inside SVG elements (target names are plain, but a comment is not)."""
    return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def render(stages):
    """The SVG text: one box per folder (its name, its library, its outside dependencies), an
    arrow from each dependency to its user."""
    col = columns(stages)
    nodes = list(stages) + sorted(n for n in col if n not in stages)
    users = {n: [m for m in stages if n in stages[m][0]] for n in nodes}
    after = {}

    def chain_after(name):
        if name not in after:
            after[name] = 1 + max((chain_after(u) for u in users[name]), default=-1)
        return after[name]

    order = sorted(nodes, key=lambda n: (col[n], -chain_after(n), nodes.index(n)))
    rows = {}
    place = {}
    for name in order:
        c = col[name]
        place[name] = (c, rows.get(c, 0))
        rows[c] = rows.get(c, 0) + 1
    n_cols = max(col.values()) + 1
    n_rows = max(rows.values())
    width = 2 * MARGIN + n_cols * BOX_W + (n_cols - 1) * COL_GAP
    height = 2 * MARGIN + TITLE_H + n_rows * BOX_H + (n_rows - 1) * ROW_GAP + 20

    def box_xy(name):
        c, r = place[name]
        return MARGIN + c * (BOX_W + COL_GAP), MARGIN + TITLE_H + r * (BOX_H + ROW_GAP)

    out = [
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
        f'viewBox="0 0 {width} {height}" font-family="sans-serif" font-size="12">',
        "<!-- written by scripts/architecture_svg.py from generator/CMakeLists.txt; "
        "do not edit -->",
        '<defs><marker id="arrow" viewBox="0 0 10 10" refX="10" refY="5" markerWidth="7" '
        'markerHeight="7" orient="auto"><path d="M0,0 L10,5 L0,10 z" fill="#555"/></marker>'
        "</defs>",
        f'<rect width="{width}" height="{height}" fill="white"/>',
        f'<text x="{MARGIN}" y="{MARGIN + 14}" font-size="14" font-weight="bold">'
        "generator/: one library per folder; an arrow A &#8594; B: B uses A</text>",
    ]
    for name in order:
        for dep in stages.get(name, ([], []))[0]:
            x0, y0 = box_xy(dep)
            x1, y1 = box_xy(name)
            y0, y1 = y0 + BOX_H / 2, y1 + BOX_H / 2
            bend = x1 - COL_GAP  # the right edge of the column before the user's
            mid = bend + COL_GAP / 2
            out.append(
                f'<path d="M{x0 + BOX_W},{y0:g} H{bend} C{mid:g},{y0:g} {mid:g},{y1:g} '
                f'{x1},{y1:g}" fill="none" stroke="#555" stroke-width="1.3" '
                'marker-end="url(#arrow)"/>'
            )
    for name in order:
        x, y = box_xy(name)
        stage = name in stages
        folder = f"generator/{name}/" if stage else f"{name}/"
        fill, dash = ("#e8f0fb", "") if stage else ("#f3f3f3", ' stroke-dasharray="4,3"')
        others = ", ".join(stages[name][1]) if stage else "Eigen (beside the generator)"
        out += [
            f'<rect x="{x}" y="{y}" width="{BOX_W}" height="{BOX_H}" rx="6" fill="{fill}" '
            f'stroke="#345"{dash}/>',
            f'<text x="{x + BOX_W / 2:g}" y="{y + 18}" text-anchor="middle" '
            f'font-weight="bold">{escape(folder)}</text>',
            f'<text x="{x + BOX_W / 2:g}" y="{y + 33}" text-anchor="middle">'
            f"impactgen::{escape(name)}</text>",
        ]
        if others:
            out.append(
                f'<text x="{x + BOX_W / 2:g}" y="{y + 47}" text-anchor="middle" '
                f'font-size="10" fill="#555">{escape(others)}</text>'
            )
    out.append(
        f'<text x="{MARGIN}" y="{height - MARGIN + 6}" font-size="10" fill="#555">'
        "grey: the outside libraries a folder links; dashed: the runtime, not a generator folder; "
        "generator/cli/main.cpp is the impactgen executable</text>"
    )
    out.append("</svg>")
    return "\n".join(out) + "\n"


def main():
    """Writes or checks the picture; --cmake and --svg point elsewhere (the test's build tree)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="fail when the SVG is stale")
    parser.add_argument("--cmake", type=Path, default=ROOT / "generator" / "CMakeLists.txt")
    parser.add_argument("--svg", type=Path, default=ROOT / "docs" / "architecture.svg")
    args = parser.parse_args()
    svg = render(parse_stages(args.cmake.read_text()))
    if args.check:
        if not args.svg.exists() or args.svg.read_text() != svg:
            print(f"{args.svg} is stale: run scripts/architecture_svg.py and commit it",
                  file=sys.stderr)
            return 1
        print(f"{args.svg} matches {args.cmake}")
        return 0
    args.svg.write_text(svg)
    return 0


if __name__ == "__main__":
    sys.exit(main())
