#!/usr/bin/env python3
"""Prints docs/model.md's table of the estimate filter opinion.estimate_tau: the
symmetric crossing (scenarios/symmetric.toml) flown with opinions over 200 noise
seeds per cell, at two noise levels. Run from the repository root after a build:
    scripts/estimate_tau_table.py [--runs N]
Each cell is one `sidestep sweep` without drawn geometry (only the noise seed varies)."""
import argparse
import csv
import os
import subprocess
import sys
import tempfile

CELLS = [(0.01, tau) for tau in (0, 0.03, 0.05, 0.07, 0.1, 0.2, 0.5, 1)] + [
    (0.001, tau) for tau in (0, 0.03, 0.05, 0.07, 0.1, 0.2, 1)]
BLOCKED_AFTER = 1.0  # s of blocking mode that make a run "blocked"


def cell(sidestep, spec, runs, noise, tau, folder):
    out = os.path.join(folder, f"{noise}-{tau}.csv")
    subprocess.run([sidestep, "sweep", spec, "--runs", str(runs), "--quiet", "--csv", out,
                    "--set", f"model.noise_std={noise}", "--set", f"opinion.estimate_tau={tau}"],
                   check=True, stderr=subprocess.DEVNULL)
    with open(out) as fh:
        rows = list(csv.DictReader(line for line in fh if not line.startswith("#")))  # header lines
    arrived = blocked = 0
    blocking, flights, separation = [], [], []
    for r in rows:
        times = [r[f"a{i}_flight_opinion"] for i in (0, 1)]
        arrived += all(times)
        flights += [float(t) for t in times if t]
        spells = [float(r[f"a{i}_blocking_opinion"]) for i in (0, 1)]
        blocking += spells
        blocked += max(spells) >= BLOCKED_AFTER
        separation.append(float(r["min_sep_opinion"]))
    mean_flight = f"{sum(flights) / len(flights):.2f}" if flights else "-"
    return (f"| {noise} | {tau} | {arrived}/{len(rows)} | {blocked} | "
            f"{sum(blocking) / len(blocking):.2f} | {mean_flight} | {min(separation):.3f} |")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=200)
    ap.add_argument("--sidestep", default="build/bin/sidestep")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        spec = os.path.join(folder, "symmetric-seeds.toml")
        with open("scenarios/symmetric.toml") as src, open(spec, "w") as dst:
            dst.write(src.read() + "\n[sweep]\nseed = 1\nruns = 1\n")
        print("| noise | tau (s) | all arrived | blocked | mean blocking (s) | mean flight (s) | min separation |")
        print("| --- | --- | --- | --- | --- | --- | --- |")
        for noise, tau in CELLS:
            print(cell(args.sidestep, spec, args.runs, noise, tau, folder))
            sys.stdout.flush()


if __name__ == "__main__":
    main()
