"""scripts/blocking_yardstick.py: Def. 1 judged with another CBF gain's arcs. With the
flight's own gain it must give the summary's longest spell (docs/model.md, "The CBF gain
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
