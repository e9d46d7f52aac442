#!/usr/bin/env python3
"""Prints the rows of `sidestep crowds --json FILE` as the markdown table of docs/crowds.md.

    build/bin/sidestep crowds --json crowds.json && python3 scripts/crowds_table.py crowds.json
"""
import json
import sys


def cell(v, fmt):
    return "-" if v is None else fmt.format(v)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: crowds_table.py ROWS.json")
    with open(sys.argv[1]) as f:
        rows = json.load(f)["rows"]
    seeds = len({r.get("seed") for r in rows}) > 1  # a seed column for `crowds --seeds`
    bridged = any(r.get("merge_gap") is not None for r in rows)  # `crowds --merge-gap`
    header = ["case", "model"] + (["seed"] if seeds else []) + [
        "arrived", "makespan / straight", "mean flight / straight", "loss steps", "loss pairs",
        "closest (m)", "longest blocking (s)", "aircraft blocking >= 1 s"] + (
        ["longest bridged (s)", "aircraft bridged >= 1 s"] if bridged else []) + [
        "infeasible aircraft-steps", "ns per aircraft-step", "wall (s)"]
    print("| " + " | ".join(header) + " |")
    print("|" + " --- |" * len(header))
    for r in rows:
        cells = [r["name"], "opinions" if r["opinion"] else "filter only"]
        cells += [r["seed"]] if seeds else []
        cells += [f"{r['arrived']}/{r['aircraft']}", cell(r["makespan_ratio"], "{:.3f}"),
                  cell(r["mean_flight_ratio"], "{:.3f}"), r["separation_losses"],
                  r["separation_loss_pairs"], cell(r["min_separation"], "{:.3f}"),
                  cell(r["longest_blocking"], "{:.2f}"), r["aircraft_blocking_1s"]]
        if bridged:
            cells += [cell(r.get("longest_blocking_bridged"), "{:.2f}"),
                      cell(r.get("aircraft_blocking_1s_bridged"), "{}")]
        cells += [r["infeasible_steps"], cell(r["ns_per_aircraft_step"], "{:.0f}"),
                  cell(r["wall_seconds"], "{:.1f}")]
        print("| " + " | ".join(map(str, cells)) + " |")

if __name__ == "__main__":
    main()
