#!/usr/bin/env python3
"""Prints the reference tables of docs/model.md: a scenario flown over noise seeds,
filter only and with opinions, summarised from `sidestep run --json`. Run from the
repository root after a build:
    scripts/seed_stats.py scenarios/symmetric.toml --seeds 100
    scripts/seed_stats.py scenarios/eight.toml --seeds 50"""
import argparse
import json
import statistics
import subprocess

BLOCKED_AFTER = 1.0  # s


def run(sidestep, scenario, seed, opinion):
    cmd = [sidestep, "run", scenario, "--seed", str(seed), "--json", "-"]
    if not opinion:
        cmd.append("--no-opinion")
    return json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)


def summarise(runs):
    aircraft = [a for r in runs for a in r["aircraft"]]
    arrived = [r for r in runs if all(a["arrived"] for a in r["aircraft"])]
    # flight time / straight-line time = path / straight distance at constant speed
    flights = [a["path_length"] / a["straight_distance"] for a in aircraft if a["arrived"]]
    longest = max(((a["time_blocking"], r["seed"], a["name"]) for r in runs for a in r["aircraft"]))
    recovering = [a for r in arrived for a in r["aircraft"]]
    mean = lambda xs: sum(xs) / len(xs) if xs else float("nan")
    median = lambda xs: statistics.median(xs) if xs else float("nan")
    return {
        "all arrived": f"{len(arrived)} / {len(runs)}",
        "runs with separation lost": sum(r["safety_violations"] > 0 for r in runs),
        "min separation (m)": f"{min(r['min_separation'] for r in runs):.3f}",
        "infeasible aircraft-steps": sum(r["infeasible_steps"] for r in runs),
        "mean blocking per aircraft (s)": f"{mean([a['time_blocking'] for a in aircraft]):.2f}"
        f" ({mean([a['time_blocking'] for a in recovering]):.2f} in runs where all arrived)",
        "median blocking per aircraft (s)": f"{median([a['time_blocking'] for a in aircraft]):.2f}",
        "longest blocking of an aircraft": f"{longest[0]:.2f} s (seed {longest[1]}, {longest[2]})",
        "aircraft with >= 1 s blocking": f"{sum(a['time_blocking'] >= BLOCKED_AFTER for a in aircraft)}"
        f" of {len(aircraft)}",
        "mean flight time, arrived (s)": f"{mean([a['flight_time'] for a in aircraft if a['arrived']]):.2f}"
        f" ({mean([a['flight_time'] for a in recovering]):.2f} in runs where all arrived)",
        "mean flight / straight time (worst)": f"{mean(flights):.3f} ({max(flights):.3f})",
    }


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("scenario")
    ap.add_argument("--seeds", type=int, default=100)
    ap.add_argument("--sidestep", default="build/bin/sidestep")
    args = ap.parse_args()
    seeds = range(1, args.seeds + 1)
    filt = summarise([run(args.sidestep, args.scenario, s, False) for s in seeds])
    opin = summarise([run(args.sidestep, args.scenario, s, True) for s in seeds])
    print(f"{args.scenario}, seeds 1-{args.seeds}\n")
    print("| | filter only | with opinions |\n| --- | --- | --- |")
    for key in filt:
        print(f"| {key} | {filt[key]} | {opin[key]} |")


if __name__ == "__main__":
    main()
