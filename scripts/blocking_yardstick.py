#!/usr/bin/python3
"""Def. 1's blocking on a sidestep flight, judged with the unsafe arcs of a CBF of another
gain than the one the aircraft flew (docs/crowd-rules.md, "The CBF gain alpha in crowds").

    PYTHONPATH=build/python /usr/bin/python3 scripts/blocking_yardstick.py \\
        scenarios/crowds/dense-high.toml --alpha 1 --set model.cbf_alpha=2.5 \\
        --set model.sensing_radius=3.12 --seed 2

Flies the scenario with opinions (sidestep.run, every step recorded), then at every step
marks each flying aircraft that some neighbour blocks by Def. 1 with the yardstick's arcs:
the neighbour within the yardstick's reach, E5 of gain --alpha (1/s) negative on the
aircraft's desired heading, and the line of sight turning slower than
model.blocking_rate_eps (E7, from the velocities flown). Prints, per yardstick, the longest
unbroken spell and how many aircraft had one of 1 s or more; with --alpha equal to the
flight's own model.cbf_alpha these are the summary's. --merge-gap S also prints them with
breaks of at most S seconds bridged: a rule that makes a stuck aircraft flicker out of
Def. 1's blocking for a step or two shortens the unbroken spells, not the bridged ones
(docs/crowd-rules.md, "Slowing down while blocked"). Needs sidestep's Python module
(docs/python.md) and Debian's python3-numpy and python3-scipy. Exit 2 on bad input.
"""
import argparse
import math
import sys


def fail(message):
    print(f"blocking_yardstick: {message}", file=sys.stderr)
    sys.exit(2)


def parse_value(text):
    """A --set value as the command line reads it (core/scenario_reader.cpp,
    apply_override): a TOML value, or else the text as a plain string."""
    import tomllib
    try:
        return tomllib.loads("v = " + text)["v"]
    except tomllib.TOMLDecodeError:
        return text


def longest_spells(blocked, dt, gap_steps=0):
    """Per aircraft, the longest spell of True rows, in s. A spell survives up to gap_steps
    False rows in a row; it then runs from its first True row to its last, gaps included
    (gap_steps = 0: consecutive True rows, Def. 1 as the summary counts it)."""
    import numpy as np
    run = np.zeros(blocked.shape[1])   # s, the spell so far, to its last True row
    gap = np.zeros(blocked.shape[1], int)  # False rows since that row
    best = np.zeros(blocked.shape[1])
    for row in blocked:
        gap = np.where(row, gap, gap + 1)
        ended = ~row & (gap > gap_steps)
        run = np.where(row, np.where(run > 0, run + dt * gap, 0.0) + dt, np.where(ended, 0.0, run))
        gap = np.where(row | ended, 0, gap)
        best = np.maximum(best, run)
    return best


def yardstick_blocking(r, s, alpha):
    """(rows, aircraft) booleans: Def. 1 with the arcs of a CBF of gain alpha (1/s)."""
    import numpy as np
    from scipy.spatial import cKDTree
    import sidestep
    radius, eps = s["model.radius"], s["model.blocking_rate_eps"]
    speed = np.array([a.speed if a.speed is not None else s["model.speed"] for a in s.aircraft])
    reach = 2 * speed.max() / alpha + math.sqrt(4 * speed.max() ** 2 / alpha ** 2 + radius ** 2)
    arrived = list(sidestep.MODES).index("arrived")
    blocked = np.zeros(r.x.shape, bool)
    for k in range(r.x.shape[0]):
        fly = np.nonzero(r.mode[k] != arrived)[0]
        if len(fly) < 2:
            continue
        pairs = cKDTree(np.stack([r.x[k, fly], r.y[k, fly]], 1)).query_pairs(reach, output_type="ndarray")
        if len(pairs) == 0:
            continue
        a, b = fly[pairs[:, 0]], fly[pairs[:, 1]]
        rx, ry = r.x[k, b] - r.x[k, a], r.y[k, b] - r.y[k, a]
        # The velocity flown into this state: the speed along the heading (E1).
        rvx = speed[b] * np.cos(r.heading[k, b]) - speed[a] * np.cos(r.heading[k, a])
        rvy = speed[b] * np.sin(r.heading[k, b]) - speed[a] * np.sin(r.heading[k, a])
        d2 = rx * rx + ry * ry
        still = np.abs(np.where(d2 > 0, (rx * rvy - ry * rvx) / np.where(d2 > 0, d2, 1.0), 0.0)) < eps
        h = d2 - radius * radius  # E4; E5 < 0 on the desired heading: the arc covers it
        ua_x, ua_y = np.cos(r.desired[k, a]), np.sin(r.desired[k, a])
        ub_x, ub_y = np.cos(r.desired[k, b]), np.sin(r.desired[k, b])
        covers_a = alpha * h / 2 < 2 * speed[a] * (rx * ua_x + ry * ua_y)
        covers_b = alpha * h / 2 < 2 * speed[b] * (-rx * ub_x - ry * ub_y)
        blocked[k, a[still & covers_a]] = True
        blocked[k, b[still & covers_b]] = True
    return blocked


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("scenario")
    p.add_argument("--alpha", action="append", type=float, required=True,
                   help="a yardstick's CBF gain, 1/s (repeatable)")
    p.add_argument("--set", action="append", default=[], metavar="SECTION.KEY=VALUE")
    p.add_argument("--seed", type=int)
    p.add_argument("--merge-gap", action="append", type=float, default=[], metavar="S",
                   help="also bridge breaks of at most S seconds (repeatable)")
    args = p.parse_args()
    if any(not (a > 0) for a in args.alpha):
        fail("--alpha: must be > 0 /s")
    if any(not (g >= 0 and math.isfinite(g)) for g in args.merge_gap):
        fail("--merge-gap: must be a finite number of seconds >= 0")
    overrides = {}
    for item in args.set:
        key, sep, value = item.partition("=")
        if not sep:
            fail(f"--set: expected SECTION.KEY=VALUE, got '{item}'")
        overrides[key] = parse_value(value)
    try:
        import numpy  # noqa: F401
        import scipy  # noqa: F401
        import sidestep
    except ImportError as e:
        fail(f"{e}: needs sidestep's module (PYTHONPATH=build/python) and python3-numpy, python3-scipy")
    try:
        s = sidestep.load(args.scenario, set=overrides)
        r = sidestep.run(s, opinion=True, seed=args.seed, record_every=1)
    except Exception as e:  # the reader names the file, line and key
        fail(str(e))
    print(f"{args.scenario}: flown at model.cbf_alpha {s['model.cbf_alpha']:g} /s, "
          f"summary's longest spell {r.summary['longest_blocking']:.2f} s")
    dt = s["sim.dt"]
    for alpha in args.alpha:
        blocked = yardstick_blocking(r, s, alpha)
        for gap in [0.0] + args.merge_gap:
            steps = round(gap / dt + 1e-9)  # whole steps: a break shorter than dt bridges nothing
            best = longest_spells(blocked, dt, steps)
            bridged = f", breaks of at most {gap:g} s ({steps} steps) bridged" if gap > 0 else ""
            print(f"  judged at alpha {alpha:g} /s{bridged}: longest spell {best.max():.2f} s, "
                  f"{int((best >= 1.0 - 1e-9).sum())} aircraft at 1 s or more")


if __name__ == "__main__":
    main()
