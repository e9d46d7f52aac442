#!/usr/bin/python3
"""Peer benchmark, outside the normal build: BlueSky's super-conflict circle with its MVP
conflict resolution, scaled to sidestep's rings (scenarios/crowds/ring-N.toml). Build-free;
needs a BlueSky checkout and Debian's python3-numpy, -scipy, -pandas, -zmq, -msgpack
(tests/bench/peers/README.md).

    /usr/bin/python3 tests/bench/peers/bluesky_circle.py --bluesky DIR --case 250:200

Scaling: one of our metres is one BlueSky protection-zone radius (RPZ, default 5 nm) and one
of our seconds is RPZ / V (V the aircraft's true airspeed), so a ring of N at radius R m
becomes N aircraft on a circle of R RPZ around (0 N, 0 E), each flying to the antipodal point
at the same flight level. MVP resolves by heading only (RMETHH HDG: constant speed, like our
aircraft) with BlueSky's state-based detection and its default 300 s look-ahead (5.6 RPZ at
250 kt CAS at FL200, 173 m/s true; our filter reaches 4.24 m). Prints one markdown row per
case, times in our seconds (RPZ / V). Separation, Def. 1 and arrival are measured every
--measure s of BlueSky's time (1 s: 1/54 of our second at the defaults).

Def. 1 of docs/model.md, as sidestep's summary counts it, on BlueSky's states: an aircraft
blocks when the CBF unsafe arc (E6 with alpha = V / RPZ, sidestep's alpha r / v = 1) of some
neighbour within 6.35 RPZ covers its desired heading (to its target) while their line of sight
turns slower than eps = 0.05 V / RPZ (E7).
"""
import argparse
import math
import os
import sys
import time

NM = 1852.0  # m
EARTH_RADIUS = 6371000.0  # m, BlueSky's mean radius for this purpose is close enough
SENSING = 6.35  # RPZ: sidestep's sensing radius over its separation radius
EPS = 0.05  # sidestep's blocking_rate_eps (rad/s at r = 1 m, v = 1 m/s): times V / RPZ here
TOLERANCE = 0.1  # RPZ: sidestep's goal tolerance over its radius
LOSS = 0.99  # RPZ: a loss of separation is a pair closer than this (sidestep: radius - 0.01)


def destination(lat_deg, lon_deg, bearing_rad, distance_m):
    """The point distance_m from (lat, lon) along the great circle of the given bearing."""
    la, lo, d = math.radians(lat_deg), math.radians(lon_deg), distance_m / EARTH_RADIUS
    lat2 = math.asin(math.sin(la) * math.cos(d) + math.cos(la) * math.sin(d) * math.cos(bearing_rad))
    lon2 = lo + math.atan2(math.sin(bearing_rad) * math.sin(d) * math.cos(la),
                           math.cos(d) - math.sin(la) * math.sin(lat2))
    return math.degrees(lat2), math.degrees(lon2)


def parse():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--bluesky", required=True, help="a BlueSky checkout (its top directory)")
    p.add_argument("--case", action="append", default=[], metavar="N:R",
                   help="a ring of N at R of our metres (RPZ); default 8:20, 32:50, 250:200")
    p.add_argument("--rpz", type=float, default=5.0, help="protection zone radius, nm")
    p.add_argument("--speed", type=float, default=250.0, help="calibrated airspeed, kt")
    p.add_argument("--level", type=int, default=200, help="flight level")
    p.add_argument("--dt", type=float, default=0.05, help="BlueSky's time step, s")
    p.add_argument("--measure", type=float, default=1.0,
                   help="measure Def. 1, separation and arrival every this many s (a multiple of dt)")
    p.add_argument("--max-time-factor", type=float, default=3.0,
                   help="stop at this many straight-line times")
    p.add_argument("--positions", metavar="FILE",
                   help="a CSV of every flying aircraft's position (RPZ, about the centre) at the "
                        "--at fractions of the straight-line time, for plot_circle.py (one --case)")
    p.add_argument("--at", default="", metavar="F1,F2,...", help="fractions of the straight-line time")
    a = p.parse_args()
    cases = []
    for c in a.case or ["8:20", "32:50", "250:200"]:
        n, _, r = c.partition(":")
        try:
            cases.append((int(n), float(r)))
        except ValueError:
            p.error(f"--case: expected N:R, got '{c}'")
        if cases[-1][0] < 2 or not cases[-1][1] > 0:
            p.error(f"--case: needs N >= 2 and R > 0, got '{c}'")
    a.cases = cases
    try:
        a.fractions = [float(f) for f in a.at.split(",") if f]
    except ValueError:
        p.error(f"--at: expected numbers, got '{a.at}'")
    if a.positions and (len(cases) != 1 or not a.fractions):
        p.error("--positions: needs exactly one --case and --at")
    return a


class Spells:
    """Each aircraft's current and longest Def. 1 spell, in our seconds."""

    def __init__(self):
        self.current, self.longest = {}, {}

    def add(self, acid, blocking, dt_ours):
        self.current[acid] = self.current.get(acid, 0.0) + dt_ours if blocking else 0.0
        self.longest[acid] = max(self.longest.get(acid, 0.0), self.current[acid])


def measure(bs, np, tlat_deg, tlon_deg, rpz_m, spells, dt_ours, losses):
    """Def. 1 for every flying aircraft and the closest pair (RPZ) of this state; tlat_deg
    and tlon_deg are the flying aircraft's targets, in BlueSky's order."""
    traf = bs.traf
    n = traf.ntraf
    if n == 0:
        return math.inf, False
    lat, lon = np.radians(traf.lat), np.radians(traf.lon)
    # Local east/north metres about each pair's mean latitude: exact enough within 6.35 RPZ.
    dlat = lat[None, :] - lat[:, None]
    dlon = (lon[None, :] - lon[:, None] + np.pi) % (2 * np.pi) - np.pi
    mlat = 0.5 * (lat[None, :] + lat[:, None])
    rx, ry = EARTH_RADIUS * dlon * np.cos(mlat), EARTH_RADIUS * dlat  # from i (row) to j
    ve, vn = np.asarray(traf.gseast), np.asarray(traf.gsnorth)
    vx, vy = ve[None, :] - ve[:, None], vn[None, :] - vn[:, None]
    d2 = rx * rx + ry * ry
    np.fill_diagonal(d2, np.inf)
    dist = np.sqrt(d2)
    v = np.asarray(traf.gs)
    alpha = v / rpz_m  # 1/s, per ownship
    eps = EPS * v / rpz_m  # rad/s, per ownship
    rate = np.where(np.isfinite(d2), (rx * vy - ry * vx) / np.where(np.isfinite(d2), d2, 1.0), 0.0)
    # Desired headings (to the targets) as unit east/north vectors.
    tlat, tlon = np.radians(tlat_deg), np.radians(tlon_deg)
    tdx = EARTH_RADIUS * ((tlon - lon + np.pi) % (2 * np.pi) - np.pi) * np.cos(0.5 * (tlat + lat))
    tdy = EARTH_RADIUS * (tlat - lat)
    tn = np.hypot(tdx, tdy)
    ux, uy = tdx / np.maximum(tn, 1e-9), tdy / np.maximum(tn, 1e-9)
    h = d2 - rpz_m * rpz_m  # E4
    covers = alpha[:, None] * h / 2.0 < 2.0 * v[:, None] * (rx * ux[:, None] + ry * uy[:, None])  # E5 < 0
    near = dist < SENSING * rpz_m
    still = np.abs(rate) < eps[:, None]
    blocking = np.any(covers & near & still, axis=1)
    for k, acid in enumerate(traf.id):
        spells.add(acid, bool(blocking[k]), dt_ours)
    close = np.argwhere(np.triu(dist < LOSS * rpz_m, 1))
    for i, j in close:
        losses.add(tuple(sorted((traf.id[i], traf.id[j]))))
    return float(dist.min()) / rpz_m, len(close) > 0


def write_positions(bs, np, out, fraction, rpz_m):
    """One snapshot: x east and y north of the centre, in RPZ (our metres)."""
    lat, lon = np.radians(bs.traf.lat), np.radians(bs.traf.lon)
    x, y = EARTH_RADIUS * lon * np.cos(lat) / rpz_m, EARTH_RADIUS * lat / rpz_m
    for k, acid in enumerate(bs.traf.id):
        out.write(f"{fraction:g},{int(acid[2:])},{x[k]:.4f},{y[k]:.4f}\n")


def fly(bs, np, count, radius_ours, a, positions=None):
    rpz_m = a.rpz * NM
    bs.sim.reset()
    stack = bs.stack.stack
    for cmd in [f"DT {a.dt}", "ASAS ON", "RESO MVP", "RMETHH HDG", "RMETHV OFF",
                f"ZONER {a.rpz}", "DTLOOK 300"]:
        stack(cmd)
    target = {}
    for i in range(count):
        angle = 2.0 * math.pi * i / count  # from north, clockwise
        lat, lon = destination(0.0, 0.0, angle, radius_ours * rpz_m)
        tlat, tlon = destination(0.0, 0.0, angle + math.pi, radius_ours * rpz_m)
        acid = f"AC{i:04d}"
        heading = (math.degrees(angle) + 180.0) % 360.0
        stack(f"CRE {acid} B744 {lat:.8f} {lon:.8f} {heading:.4f} FL{a.level} {a.speed}")
        stack(f"ADDWPT {acid} {tlat:.8f} {tlon:.8f}")
        stack(f"LNAV {acid} ON")
        target[acid] = (tlat, tlon)
    bs.sim.step()  # processes the stack
    tas = float(np.mean(bs.traf.tas))  # m/s, the same for all: one level, one speed
    unit_s = rpz_m / tas  # one of our seconds
    straight_s = 2.0 * radius_ours * unit_s
    spells, losses = Spells(), set()
    arrivals, loss_steps, closest = {}, 0, math.inf
    wall = time.monotonic()
    steps = 0
    every = max(1, round(a.measure / a.dt))
    snapshots = sorted(a.fractions) if positions else []
    while bs.traf.ntraf > 0 and bs.sim.simt < a.max_time_factor * straight_s:
        bs.sim.step()
        steps += 1
        if steps % every:
            continue
        tlat = np.array([target[acid][0] for acid in bs.traf.id])
        tlon = np.array([target[acid][1] for acid in bs.traf.id])
        c, lost = measure(bs, np, tlat, tlon, rpz_m, spells, every * a.dt / unit_s, losses)
        closest = min(closest, c)
        loss_steps += lost
        while snapshots and bs.sim.simt + 0.5 * every * a.dt >= snapshots[0] * straight_s:
            write_positions(bs, np, positions, snapshots.pop(0), rpz_m)
        _, d_nm = bs.tools.geo.kwikqdrdist(bs.traf.lat, bs.traf.lon, tlat, tlon)
        arrived = np.flatnonzero(np.asarray(d_nm) * NM <= TOLERANCE * rpz_m)
        for k in arrived:
            arrivals[bs.traf.id[k]] = bs.sim.simt
        for k in reversed(arrived.tolist()):
            bs.traf.delete(k)
    wall = time.monotonic() - wall
    times = list(arrivals.values())
    long_spells = sum(1 for s in spells.longest.values() if s >= 1.0 - 1e-9)
    return {
        "arrived": len(arrivals), "makespan": max(times) / straight_s if len(arrivals) == count else None,
        "mean": (sum(times) / len(times)) / straight_s if times else None, "closest": closest,
        "loss_steps": loss_steps, "loss_pairs": len(losses),
        "longest": max(spells.longest.values(), default=0.0), "long_spells": long_spells,
        "unit_s": unit_s, "steps": steps, "wall": wall,
    }


def main():
    a = parse()
    sys.path.insert(0, os.path.abspath(a.bluesky))
    import numpy as np
    import bluesky as bs
    bs.init(mode="sim", detached=True)
    import bluesky.tools.geo  # noqa: F401 (kwikqdrdist)
    print(f"BlueSky circle, MVP by heading only, RPZ {a.rpz} nm, look-ahead 300 s, "
          f"{a.speed} kt CAS at FL{a.level}, dt {a.dt} s; times over the straight-line "
          "time, spells in our seconds (RPZ / V)\n")
    print("| N | R (RPZ) | arrived | makespan / straight | mean flight / straight | closest (RPZ) "
          "| measures < 0.99 RPZ | pairs < 0.99 RPZ | longest blocking (our s) | aircraft blocking "
          ">= 1 s | our second (s) | steps | wall s |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    positions = None
    if a.positions:
        positions = open(a.positions + ".partial", "w")
        positions.write("t_over_straight,agent,x_m,y_m\n")
    for count, radius in a.cases:
        r = fly(bs, np, count, radius, a, positions)
        fmt = lambda v: "-" if v is None else f"{v:.3f}"  # noqa: E731
        print(f"| {count} | {radius:g} | {r['arrived']} | {fmt(r['makespan'])} | {fmt(r['mean'])} | "
              f"{r['closest']:.4f} | {r['loss_steps']} | {r['loss_pairs']} | {r['longest']:.2f} | "
              f"{r['long_spells']} | {r['unit_s']:.1f} | {r['steps']} | {r['wall']:.0f} |", flush=True)
    if positions:
        positions.close()
        os.replace(a.positions + ".partial", a.positions)


if __name__ == "__main__":
    main()
