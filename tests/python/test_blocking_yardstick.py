"""scripts/blocking_yardstick.py: Def. 1 judged with another CBF gain's arcs. With the
flight's own gain it must give the summary's longest spell (docs/crowd-rules.md, "The CBF gain
alpha in crowds")."""
import importlib.util
from pathlib import Path

import pytest
import sidestep

from conftest import SCENARIOS

SCRIPT = Path(__file__).resolve().parents[2] / "scripts" / "blocking_yardstick.py"


def load_script():
    spec = importlib.util.spec_from_file_location("blocking_yardstick", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize("alpha", [1.0, 2.5])
def test_the_flights_own_gain_gives_the_summarys_spell(alpha):
    y = load_script()
    s = sidestep.load(SCENARIOS / "crowds" / "ring-8.toml", set={"model.cbf_alpha": alpha})
    r = sidestep.run(s, opinion=True, record_every=1)
    best = y.longest_spells(y.yardstick_blocking(r, s, alpha), s["sim.dt"])
    assert r.summary["longest_blocking"] > 0.0
    assert best.max() == pytest.approx(r.summary["longest_blocking"], abs=1e-9)
    for i, a in enumerate(r.summary["aircraft"]):  # and every aircraft's own
        assert best[i] == pytest.approx(a["longest_blocking"], abs=1e-9), a["name"]


def test_a_smaller_gain_counts_more_headings_as_blocked():
    y = load_script()
    s = sidestep.load(SCENARIOS / "crowds" / "ring-8.toml", set={"model.cbf_alpha": 2.5})
    r = sidestep.run(s, opinion=True, record_every=1)
    strict = y.yardstick_blocking(r, s, 1.0)
    own = y.yardstick_blocking(r, s, 2.5)
    # With h > 0 (ring-8 keeps 1.7 m), E5 of 2.5 /s negative means E5 of 1 /s is too.
    assert (own & ~strict).sum() == 0
    assert strict.sum() > own.sum()


def test_bridged_breaks_join_spells_from_first_to_last_blocked_step():
    import numpy as np
    y = load_script()
    rows = np.array([[1, 1, 0, 1, 0, 0, 1, 1, 1]], bool).T  # one aircraft, dt = 1
    assert y.longest_spells(rows, 1.0)[0] == 3.0              # unbroken: the last three
    assert y.longest_spells(rows, 1.0, gap_steps=1)[0] == 4.0  # 1 1 0 1; the break of 2 ends it
    assert y.longest_spells(rows, 1.0, gap_steps=2)[0] == 9.0  # all of it
    assert y.longest_spells(~rows[:2], 1.0, gap_steps=5)[0] == 0.0  # leading breaks count nothing


def test_bridging_joins_the_filter_alones_flickering_spells():
    y = load_script()
    s = sidestep.load(SCENARIOS / "crowds" / "ring-8.toml")
    r = sidestep.run(s, opinion=False, record_every=1)  # the filter alone blocks 3.36 s
    blocked = y.yardstick_blocking(r, s, s["model.cbf_alpha"])
    unbroken = y.longest_spells(blocked, s["sim.dt"])
    bridged = y.longest_spells(blocked, s["sim.dt"], gap_steps=5)
    assert unbroken.max() == pytest.approx(r.summary["longest_blocking"], abs=1e-9)
    assert (bridged >= unbroken - 1e-12).all()
    # Its spells are broken by flickers of one to five steps: bridged, the longest is 3.59 s.
    assert bridged.max() > unbroken.max() + 0.1


@pytest.mark.parametrize("gap", [0.05, 0.2])
def test_crowds_merge_gap_counts_what_the_yardstick_counts(gap):
    """`sidestep crowds --merge-gap` (core/bridged_spells.h) bridges in the summary what the
    script bridges in a trace: the same longest spell and count, both models of ring-8."""
    from conftest import cli_json
    y = load_script()
    rows = cli_json("crowds", "--only", "ring-8", "--merge-gap", gap, "--quiet")["rows"]
    s = sidestep.load(SCENARIOS / "crowds" / "ring-8.toml")
    steps = round(gap / s["sim.dt"])
    for row in rows:
        r = sidestep.run(s, opinion=row["opinion"], record_every=1)
        bridged = y.longest_spells(y.yardstick_blocking(r, s, s["model.cbf_alpha"]), s["sim.dt"],
                                   gap_steps=steps)
        assert row["merge_gap"] == pytest.approx(steps * s["sim.dt"], abs=1e-12)
        assert row["longest_blocking_bridged"] == pytest.approx(bridged.max(), abs=1e-9)
        assert row["aircraft_blocking_1s_bridged"] == int((bridged >= 1.0 - 1e-9).sum())
        assert row["longest_blocking_bridged"] >= row["longest_blocking"]
