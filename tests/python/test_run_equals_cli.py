"""sidestep.run(...).summary equals `sidestep run --json` on the shipped scenarios."""
import pytest

import sidestep
from conftest import SHIPPED, cli_json, scenario_path


@pytest.mark.parametrize("name", SHIPPED)
@pytest.mark.parametrize("opinion", [True, False])
def test_summary_equals_the_cli_json(name, opinion):
    path = scenario_path(name)
    expected = cli_json("run", path, *([] if opinion else ["--no-opinion"]))
    got = sidestep.run(sidestep.load(path), opinion=opinion, record_every=0).summary
    assert got == expected
    assert got["opinion"] is opinion


def test_seed_set_and_threads_give_what_the_cli_gives():
    path = scenario_path("blocking")
    expected = cli_json("run", path, "--seed", 7, "--set", "opinion.damping=2.5", "--threads", 2)
    s = sidestep.load(path, set={"opinion.damping": 2.5})
    assert sidestep.run(s, seed=7, threads=2).summary == expected
    assert sidestep.run(s, seed=7).summary == expected  # any thread count, same result
    assert expected["seed"] == 7


def test_a_scenario_built_in_code_runs_like_its_file(tmp):
    s = sidestep.Scenario(
        [sidestep.Aircraft((-10, -10), (10, 10)), {"start": (10, -10), "target": (-10, 10), "bias": 0.5}],
        name="built in code", set={"model.noise_std": 0.0, "sim.seed": 3})
    assert s["aircraft.1.name"] == "A2" and s["aircraft.1.bias"] == 0.5
    path = tmp / "built.toml"
    path.write_text(s.to_toml())
    assert sidestep.run(s).summary == cli_json("run", path)
    assert sidestep.load(path).to_toml() == s.to_toml()


def test_every_key_reads_back_what_was_set():
    s = sidestep.load(scenario_path("symmetric"))
    assert "opinion.damping" in s.keys() and "aircraft.1.target" in s.keys()
    for key in s.keys():
        value = s[key]
        s[key] = value  # every key takes its own value back
        assert s[key] == value, key
    s["opinion.other_weight"] = 2.0
    s["aircraft.0.start"] = (-12.0, -10.0)
    s["aircraft.0.speed"] = 1.5
    assert (s["opinion.other_weight"], s["aircraft.0.start"], s["aircraft.0.speed"]) == (2.0, (-12.0, -10.0), 1.5)
    copy = s.copy(set={"opinion.damping": 1.0})
    assert copy["opinion.damping"] == 1.0 and s["opinion.damping"] == 3.0
    assert s["aircraft.1.speed"] is None  # unset: model.speed
