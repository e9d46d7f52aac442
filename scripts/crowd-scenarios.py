#!/usr/bin/env python3
"""Writes the explicit-aircraft cases of scenarios/crowds/ (streams and the merge).

The rings and the dense airspace use [[generate]] tables and are written by hand; these
list every aircraft so that a reader sees the geometry. Run from the repository root:
    python3 scripts/crowd-scenarios.py
"""
import math
import os

HEADER = """# {comment}
# Written by scripts/crowd-scenarios.py; docs/crowds.md has the results.
name = "{name}"

[sim]
dt = 0.01         # s
duration = {duration:.1f}  # s
seed = 1

[model]
sensing_radius = 6.35  # m, 1.5 times the filter's reach (4.24 m at v = 1 m/s, alpha = 1/s)
"""


def aircraft(name, start, target):
    return (f'\n[[aircraft]]\nname = "{name}"\n'
            f"start = [{start[0]:.4f}, {start[1]:.4f}]\n"
            f"target = [{target[0]:.4f}, {target[1]:.4f}]\n")


def stream(prefix, count, lead, heading, spacing, length):
    """count aircraft in line astern behind lead (m), spacing m apart, each flying length m."""
    ux, uy = math.cos(heading), math.sin(heading)
    out = []
    for k in range(count):
        s = (lead[0] - k * spacing * ux, lead[1] - k * spacing * uy)
        out.append((f"{prefix}{k + 1}", s, (s[0] + length * ux, s[1] + length * uy)))
    return out


def write(path, comment, name, duration, planes):
    text = HEADER.format(comment=comment, name=name, duration=duration)
    text += "".join(aircraft(*p) for p in planes)
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def main():
    out = "scenarios/crowds"
    length, spacing = 400.0, 6.0  # m
    east = stream("E", 40, (-30.0, 0.0), 0.0, spacing, length)
    north = stream("N", 40, (0.0, -30.0), math.pi / 2, spacing, length)
    west = stream("W", 40, (30.0, 0.0), math.pi, spacing, length)
    south = stream("S", 40, (0.0, 30.0), -math.pi / 2, spacing, length)
    write(f"{out}/streams-2.toml",
          "Two streams of 40 crossing at right angles at the origin, 6 m in trail, 400 m each.",
          "two crossing streams", 600, east + north)
    write(f"{out}/streams-4.toml",
          "Four streams of 40 from the four sides, crossing at the origin (two head-on pairs).",
          "four crossing streams", 600, east + north + west + south)
    merge = []
    for k in range(20):  # A along the x axis, B from 30 degrees below; targets interleave
        d = 60.0 + 10.0 * k
        merge.append((f"A{k + 1}", (-d, 0.0), (300.0 - 10.0 * k, 0.0)))
        a = math.radians(210.0)
        merge.append((f"B{k + 1}", (d * math.cos(a), d * math.sin(a)), (295.0 - 10.0 * k, 0.0)))
    write(f"{out}/merge.toml",
          "Two streams of 20 merging onto one line (the x axis), 10 m in trail, 30 degrees apart.",
          "merge of two streams", 900, merge)


if __name__ == "__main__":
    main()
