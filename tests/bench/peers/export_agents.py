#!/usr/bin/python3
"""Write a scenario's starts and targets (generated crowds expanded) as the CSV that
orca_circle's --agents reads: header start_x,start_y,target_x,target_y, one aircraft a row (m).
Needs sidestep's Python module (build/python, docs/python.md). Outside the normal build.

    PYTHONPATH=build/python /usr/bin/python3 tests/bench/peers/export_agents.py \\
        scenarios/crowds/dense-high.toml dense-high.csv

The ORCA driver flies every agent at 1 m/s with a 6.35 m neighbour distance, so a scenario
whose speeds or sensing radius differ is refused (exit 2). The file is written to a temporary
name and renamed, so a failed run leaves no partial file.
"""
import os
import sys
import tempfile


def fail(message):
    print(f"export_agents: {message}", file=sys.stderr)
    sys.exit(2)


def main():
    if len(sys.argv) != 3:
        fail("usage: export_agents.py SCENARIO OUT.csv")
    path, out = sys.argv[1], sys.argv[2]
    try:
        import sidestep
    except ImportError as e:
        fail(f"cannot import sidestep ({e}); set PYTHONPATH=build/python")
    try:
        s = sidestep.load(path)
    except Exception as e:  # the reader names the file, line and key
        fail(str(e))
    if s["model.speed"] != 1.0 or s["model.sensing_radius"] != 6.35:
        fail(f"{path}: model.speed must be 1 m/s and model.sensing_radius 6.35 m (ORCA's match)")
    rows = []
    for i, a in enumerate(s.aircraft):
        if a.speed is not None and a.speed != 1.0:
            fail(f"{path}: aircraft {i} flies at {a.speed} m/s; the driver flies 1 m/s")
        rows.append(f"{a.start[0]!r},{a.start[1]!r},{a.target[0]!r},{a.target[1]!r}\n")
    directory = os.path.dirname(os.path.abspath(out))
    with tempfile.NamedTemporaryFile("w", dir=directory, delete=False, suffix=".partial") as f:
        f.write("start_x,start_y,target_x,target_y\n")
        f.writelines(rows)
    os.replace(f.name, out)
    print(f"export_agents: wrote {out} ({len(rows)} agents)", file=sys.stderr)


if __name__ == "__main__":
    main()
