"""Bad input raises ValueError with the command line's message, naming the key."""
import pytest

import sidestep
from conftest import cli_error, scenario_path

BLOCKING = scenario_path("blocking")

# (the --set text, the same override as a Python value, a part of the message)
OVERRIDES = [
    ("model.radius=-1", {"model.radius": -1}, "model.radius: must be > 0"),
    ("model.radiusx=1", {"model.radiusx": 1}, "model.radiusx: unknown key"),
    ("sim.dt=0", {"sim.dt": 0}, "sim.dt"),
    ("sim.seed=-3", {"sim.seed": -3}, "sim.seed: expected a non-negative integer"),
    ("opinion.enabled=1", {"opinion.enabled": 1}, "opinion.enabled: expected true or false"),
    ("aircraft.5.bias=1", {"aircraft.5.bias": 1}, "aircraft.5: no such aircraft"),
    ("model.radius=100", {"model.radius": 100}, "aircraft.1.start: starts closer than model.radius"),
]


@pytest.mark.parametrize("text,value,part", OVERRIDES, ids=[o[0] for o in OVERRIDES])
def test_load_with_set_gives_the_cli_message(text, value, part):
    expected = cli_error("run", BLOCKING, "--set", text)
    with pytest.raises(ValueError) as e:
        sidestep.load(BLOCKING, set=value)
    assert str(e.value) == expected
    assert part in str(e.value)


@pytest.mark.parametrize("text,value,part", OVERRIDES[:5], ids=[o[0] for o in OVERRIDES[:5]])
def test_setting_a_key_is_checked_like_set(text, value, part):
    s = sidestep.load(BLOCKING)
    before = s.to_toml()
    [(key, v)] = value.items()
    with pytest.raises(ValueError, match=part.replace(".", r"\.")):
        s[key] = v
    assert s.to_toml() == before  # a refused value changes nothing


def test_a_python_string_is_a_toml_string():
    with pytest.raises(ValueError, match=r'opinion\.damping: expected a number'):
        sidestep.load(BLOCKING, set={"opinion.damping": "abc"})
    with pytest.raises(ValueError, match=r"sim\.seed: expected a non-negative integer"):
        sidestep.load(BLOCKING, set={"sim.seed": 2.0})  # a float, as --set sim.seed=2.0


def test_missing_file_and_syntax_error_name_the_file(tmp):
    with pytest.raises(ValueError) as e:
        sidestep.load(tmp / "nosuch.toml")
    assert str(e.value) == cli_error("run", tmp / "nosuch.toml")
    bad = tmp / "bad.toml"
    bad.write_text("[sim]\ndt = 0.01\n[model\n")
    with pytest.raises(ValueError) as e:
        sidestep.load(bad)
    assert str(e.value) == cli_error("run", bad) and f"{bad}:3" in str(e.value)


def test_scenarios_built_in_code_are_checked_like_files():
    ok = [{"start": (0, 0), "target": (10, 0)}, {"start": (5, -5), "target": (5, 5)}]
    cases = [
        ([ok[0]], "at least two aircraft"),
        ([ok[0], {"start": (0, 0), "target": (3, 3)}], "aircraft.1.start: starts closer than model.radius"),
        ([ok[0], {"start": (5, 5), "target": (5, 5)}], "aircraft.1.target"),
        ([ok[0], {"start": (5, 5)}], "aircraft.1.target: missing required key"),
        ([ok[0], {"start": (5, 5), "target": (1, 1), "colour": "red"}], "aircraft.1.colour: unknown key"),
        ([ok[0], {"start": (5, 5, 5), "target": (1, 1)}], "aircraft.1.start: expected two numbers"),
        ([ok[0], {"start": (5, 5), "target": (1, 1), "bias": "x"}], "aircraft.1.bias: expected a number"),
    ]
    for aircraft, part in cases:
        with pytest.raises(ValueError, match=part.replace(".", r"\.")):
            sidestep.Scenario(aircraft)
    with pytest.raises(ValueError, match=r"opinion\.damping"):
        sidestep.Scenario(ok, set={"opinion.damping": float("nan")})
    with pytest.raises(ValueError, match=r"sim\.seed"):
        sidestep.run(sidestep.Scenario(ok), seed=-1)


def test_unknown_keys_are_key_errors_naming_the_key():
    s = sidestep.load(BLOCKING)
    with pytest.raises(KeyError, match=r"opinion\.dampingx"):
        s["opinion.dampingx"]
    with pytest.raises(KeyError, match=r"aircraft\.7\.speed"):
        s["aircraft.7.speed"]
