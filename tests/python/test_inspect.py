"""sidestep.inspect(...) gives the rows `sidestep inspect --json` writes."""
import pytest

import sidestep
from conftest import cli_json, scenario_path


def test_the_longest_spell_equals_the_cli_rows():
    path = scenario_path("blocking")
    expected = cli_json("inspect", path, "--longest", "--no-opinion")
    rows = sidestep.inspect(sidestep.load(path), longest=True, opinion=False)
    assert rows == expected["rows"]
    assert len(rows) > 100 and rows[1]["mode"] == "blocking"
    assert rows[1]["neighbours"][0]["blocking"] is True


def test_a_window_by_time_and_every_kth_step():
    path = scenario_path("blocking")
    expected = cli_json("inspect", path, "--aircraft", 1, "--time", 5, "--duration", 0.1, "--every", 5)
    rows = sidestep.inspect(sidestep.load(path), 1, time=5.0, duration=0.1, every=5)
    assert rows == expected["rows"]
    assert [round(r["t"], 6) for r in rows] == [5.0, 5.05, 5.1]


def test_bad_arguments_are_value_errors_that_name_them():
    s = sidestep.load(scenario_path("blocking"))
    with pytest.raises(ValueError, match="aircraft"):
        sidestep.inspect(s, 7)
    with pytest.raises(ValueError, match="longest"):
        sidestep.inspect(s)
    with pytest.raises(ValueError, match="every"):
        sidestep.inspect(s, 0, every=0)
