#!/usr/bin/python3
"""Snapshots of an RVO2 circle run: one panel per time of `orca_circle --positions F --at ...`.

Usage: plot_circle.py POSITIONS.csv OUT.png [TITLE]   (needs Debian's python3-matplotlib)
"""
import csv
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after choosing the backend)
from matplotlib.collections import EllipseCollection  # noqa: E402

AGENT_DIAMETER_M = 1.0  # drawn to scale: two discs touch at the 1 m separation


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__.strip())
    path, out = sys.argv[1], sys.argv[2]
    title = sys.argv[3] if len(sys.argv) == 4 else os.path.basename(path)
    snapshots = defaultdict(list)  # time over straight -> [(agent, x m, y m)]
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            snapshots[float(row["t_over_straight"])].append(
                (int(row["agent"]), float(row["x_m"]), float(row["y_m"])))
    times = sorted(snapshots)
    if not times:
        sys.exit(f"{path}: no positions")
    count = 1 + max(a for t in times for a, _, _ in snapshots[t])
    fig, axes = plt.subplots(1, len(times), figsize=(3.2 * len(times), 3.4), squeeze=False)
    for ax, t in zip(axes[0], times):
        agents = snapshots[t]
        # Each panel zooms on the agents still flying; colour by starting angle, so a vortex
        # shows as a twisted rainbow.
        reach = max(max(abs(x), abs(y)) for _, x, y in agents) + AGENT_DIAMETER_M
        discs = EllipseCollection(
            AGENT_DIAMETER_M, AGENT_DIAMETER_M, 0, units="xy",
            offsets=[(x, y) for _, x, y in agents], offset_transform=ax.transData,
            array=[a / count for a, _, _ in agents], cmap="hsv", clim=(0, 1))
        ax.add_collection(discs)
        # A dot as well, so that agents stay visible where the discs are too small to see.
        ax.scatter([x for _, x, _ in agents], [y for _, _, y in agents], s=1.5,
                   c=[a / count for a, _, _ in agents], cmap="hsv", vmin=0, vmax=1)
        ax.set_title(f"t = {t:g} x straight\n{len(agents)} of {count} flying", fontsize=9)
        ax.set_aspect("equal")
        ax.set_xlim(-reach, reach)
        ax.set_ylim(-reach, reach)
        ax.tick_params(labelsize=7)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(out + ".partial.png", dpi=110)
    os.replace(out + ".partial.png", out)


if __name__ == "__main__":
    main()
