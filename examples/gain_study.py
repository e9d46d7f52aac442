#!/usr/bin/env python3
"""Flight time saved by opinions against the opinion gains gamma (opinion.other_weight)
and d (opinion.damping), over the paper's random encounters (scenarios/sweep-paper.toml:
each run flown filter-only and with opinions on the same seed; every point of the
figure flies the same encounters).

    PYTHONPATH=build/python python3 examples/gain_study.py [--runs N] [--out FILE.png]

docs/gain_study.png was made by this script with its defaults (docs/python.md).
"""
import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt
import numpy as np

import sidestep

ROOT = Path(__file__).resolve().parent.parent
SPEC = ROOT / "scenarios" / "sweep-paper.toml"
parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
parser.add_argument("--runs", type=int, default=100, help="random encounters per point")
parser.add_argument("--out", default="gain_study.png", help="the figure (PNG)")
args = parser.parse_args()


def study(gamma, d):
    """What `sidestep sweep SPEC --set opinion.other_weight=gamma --set opinion.damping=d --json` writes."""
    return sidestep.sweep(SPEC, runs=args.runs, set={"opinion.other_weight": gamma, "opinion.damping": d}).summary


def draw(ax, xs, curves, label, xlabel):
    """One line per fixed gain; a cross where some run still blocked for >= 1 s with opinions."""
    for colour, (fixed, summaries) in zip(plt.cm.viridis(np.linspace(0, 0.9, len(curves))), curves.items()):
        saved = [100 * s["mean_saving"] if s["mean_saving"] is not None else np.nan for s in summaries]
        ax.plot(xs, saved, "o-", color=colour, markersize=4, label=label.format(fixed))
        blocked = [x for x, s in zip(xs, summaries) if s["blocked_runs_with_opinion"] > 0]
        ax.plot(blocked, [y for x, y in zip(xs, saved) if x in blocked], "x", color="crimson", markersize=9)
    ax.plot([], [], "x", color="crimson", label="some runs still block (>= 1 s)")
    ax.set(xlabel=xlabel, ylabel="mean flight time saved by opinions (%)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="lower right")


paper = sidestep.load(ROOT / "scenarios" / "blocking.toml")  # the model's defaults: the paper's gains
gammas = [0, 0.05, 0.1, 0.25, 0.5, 1, 2, 4, 8, 16]
dampings = list(np.arange(0.5, 6.01, 0.5))
by_gamma = {d: [study(g, d) for g in gammas] for d in (0.5, 1, 2, 3, 6)}
by_damping = {g: [study(g, d) for d in dampings] for g in (0.1, 0.5, 1, 4, 16)}

fig, (left, right) = plt.subplots(1, 2, figsize=(12, 4.8), constrained_layout=True)
draw(left, gammas, by_gamma, "d = {:g} 1/s", "gamma (opinion.other_weight)")
left.set_xscale("symlog", linthresh=0.05)
left.set_xticks(gammas, [f"{g:g}" for g in gammas])
draw(right, dampings, by_damping, "gamma = {:g}", "d (opinion.damping, 1/s)")
for ax, x in ((left, paper["opinion.other_weight"]), (right, paper["opinion.damping"])):
    ax.axvline(x, color="grey", linestyle="--", linewidth=1)
    ax.text(x, ax.get_ylim()[1], " the paper's value", color="grey", va="top", fontsize=8)
some = by_gamma[3][gammas.index(4)]
fig.suptitle(f"{some['runs']} random encounters of {SPEC.name} per point (sweep seed {some['seed']}, "
             f"self_weight a = {paper['opinion.self_weight']:g}); the paper's gains save "
             f"{100 * some['mean_saving']:.1f} %", fontsize=11)
fig.savefig(args.out, dpi=110)
print(f"wrote {args.out}")
