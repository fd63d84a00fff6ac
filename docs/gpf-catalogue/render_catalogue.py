#!/usr/bin/env python3
"""Draws one SVG per entry of the GPF frame catalogue (plugins/objects/robot_gpf/
gpf_catalogue.cpp): frame k-1 in grey, frame k (or the tool frame) in colour,
x red, y green, z blue, in an isometric view. Run from this folder:
    python3 render_catalogue.py
"""
import math

# (alpha deg, theta offset deg) per frame 1..6, choices 1..4; frame 7: tool rotations.
CATALOGUE = {
    1: [(90, 0), (-90, 0), (90, 180), (-90, 180)],
    2: [(180, 0), (0, 0), (180, -90), (0, -90)],
    3: [(-90, 0), (-90, 180), (90, 180), (90, 0)],
    4: [(90, 0), (-90, 0), (90, 180), (-90, 180)],
    5: [(90, 0), (-90, 0), (90, 180), (-90, 180)],
    6: [(180, 0), (0, 0), (180, 180), (0, 180)],
}
TOOL = [("x", 180), ("x", 0), ("y", 90), ("y", -90)]


def rot(axis, deg):
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    return {"x": [[1, 0, 0], [0, c, -s], [0, s, c]],
            "y": [[c, 0, s], [0, 1, 0], [-s, 0, c]],
            "z": [[c, -s, 0], [s, c, 0], [0, 0, 1]]}[axis]


def mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def project(v):
    # isometric: x to the lower left, y to the lower right, z up
    x, y, z = v
    return (-0.87 * x + 0.87 * y, 0.5 * x + 0.5 * y - z)


def arrow(svg, origin, v, colour, label, width):
    ox, oy = origin
    px, py = project(v)
    ex, ey = ox + 60 * px, oy + 60 * py
    svg.append(f'<line x1="{ox:.1f}" y1="{oy:.1f}" x2="{ex:.1f}" y2="{ey:.1f}" stroke="{colour}" '
               f'stroke-width="{width}" marker-end="url(#head-{colour[1:]})"/>')
    svg.append(f'<text x="{ox + 72 * px:.1f}" y="{oy + 72 * py + 4:.1f}" font-size="12" fill="{colour}" '
               f'text-anchor="middle" font-family="sans-serif">{label}</text>')


def picture(title, rotation, previous_label, label):
    svg = ['<svg xmlns="http://www.w3.org/2000/svg" width="260" height="190" viewBox="0 0 260 190">',
           '<rect width="260" height="190" fill="white"/>', '<defs>']
    for c in ("d62728", "2ca02c", "1f77b4", "999999"):
        svg.append(f'<marker id="head-{c}" markerWidth="8" markerHeight="8" refX="6" refY="3" orient="auto">'
                   f'<path d="M0,0 L6,3 L0,6 z" fill="#{c}"/></marker>')
    svg.append('</defs>')
    svg.append(f'<text x="130" y="16" font-size="12" text-anchor="middle" font-family="sans-serif">{title}</text>')
    base, here = (70, 110), (185, 110)
    for i, name in enumerate("xyz"):
        e = [0, 0, 0]
        e[i] = 1
        arrow(svg, base, e, "#999999", f"{name}{previous_label}", 1.5)
    colours = ("#d62728", "#2ca02c", "#1f77b4")
    for i, name in enumerate("xyz"):
        v = [rotation[r][i] for r in range(3)]
        arrow(svg, here, v, colours[i], f"{name}{label}", 2.5)
    svg.append('</svg>')
    return "\n".join(svg) + "\n"


def main():
    for k, choices in CATALOGUE.items():
        for c, (alpha, theta) in enumerate(choices, start=1):
            r = mul(rot("z", theta), rot("x", alpha))
            title = f"frame {k}, choice {c} ('{k}{c}'): alpha {alpha}, theta offset {theta}"
            with open(f"frame{k}_choice{c}.svg", "w") as f:
                f.write(picture(title, r, str(k - 1), str(k)))
    for c, (axis, deg) in enumerate(TOOL, start=1):
        title = f"frame 7 (tool), choice {c} ('7{c}'): R{axis}({deg})"
        with open(f"frame7_choice{c}.svg", "w") as f:
            f.write(picture(title, rot(axis, deg), "6", "t"))


if __name__ == "__main__":
    main()
