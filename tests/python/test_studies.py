"""sidestep.sweep() and sidestep.bifurcation() equal what the commands write."""
import numpy as np
import pytest

import sidestep
from conftest import SCENARIOS, cli, cli_error, cli_json

SPEC = SCENARIOS / "sweep-paper.toml"


def test_sweep_summary_equals_the_cli_json():
    expected = cli_json("sweep", SPEC, "--runs", 30, "--threads", 2)
    got = sidestep.sweep(SPEC, runs=30, threads=2)
    assert got.summary == expected
    assert sidestep.sweep(SPEC, runs=30, threads=1).summary == expected  # any thread count


def test_a_shard_equals_the_cli_shard():
    expected = cli_json("sweep", SPEC, "--runs", 30, "--seed", 5, "--shard", "2/3", "--set", "opinion.damping=2")
    got = sidestep.sweep(SPEC, runs=30, seed=5, shard=(2, 3), set={"opinion.damping": 2.0})
    assert got.summary == expected and got.summary["shard"] == "2/3"
    assert list(got.records["run"]) == list(range(10, 20))


def test_sweep_records_equal_the_cli_csv(tmp):
    csv = tmp / "runs.csv"
    cli("sweep", SPEC, "--runs", 20, "--threads", 2, "--csv", csv, "--quiet")
    # The table follows the shard header's '#' lines (docs/sweep-format.md, "Shards").
    table = [line for line in csv.read_text().splitlines() if not line.startswith("#")]
    assert table[0].startswith("run,sweep_seed,seed,")
    rows = np.genfromtxt(table, delimiter=",", names=True)
    r = sidestep.sweep(SPEC, runs=20).records
    seeds = np.loadtxt(table, delimiter=",", skiprows=1, usecols=2, dtype=np.uint64)  # 64-bit exact
    assert np.array_equal(rows["run"], r["run"]) and np.array_equal(seeds, r["seed"])
    for column in ["start_x", "target_y", "flight_filter", "flight_opinion", "blocking_filter", "saving"]:
        for i in range(2):
            assert np.array_equal(rows[f"a{i}_{column}"], r[column][:, i], equal_nan=True), (column, i)
    for column in ["min_sep_filter", "min_sep_opinion", "violations_opinion"]:
        assert np.array_equal(rows[column], r[column]), column
    assert np.array_equal(rows["blocked_filter"].astype(bool), r["blocked_filter"])
    assert r["blocked_filter"].dtype == bool and r["blocked_filter"].any()


def test_sweep_errors_are_the_cli_messages():
    with pytest.raises(ValueError) as e:
        sidestep.sweep(SPEC, set={"model.radius": 0})
    assert str(e.value) == cli_error("sweep", SPEC, "--set", "model.radius=0")
    for kwargs, part in [(dict(runs=0), "runs"), (dict(shard=(3, 2)), "shard"), (dict(threads=0), "threads")]:
        with pytest.raises(ValueError, match=part):
            sidestep.sweep(SPEC, **kwargs)


def test_sweeps_past_the_limits_are_refused_with_the_cli_message():
    # Too many records for one process, and too many aircraft-steps (docs/reliability.md).
    for runs, shard in [(10**9, "1/1"), (2**63 - 1, "2/2"), (4 * 10**6, "1/2")]:
        expected = cli_error("sweep", SPEC, "--runs", runs, "--shard", shard)
        with pytest.raises(ValueError) as e:
            sidestep.sweep(SPEC, runs=runs, shard=tuple(map(int, shard.split("/"))))
        assert str(e.value) == expected.replace("--runs ", "runs="), expected
    with pytest.raises(ValueError, match="threads: must be from 1 to 256"):
        sidestep.sweep(SPEC, runs=2, threads=100000)
    with pytest.raises(ValueError, match="shard: expected"):
        sidestep.sweep(SPEC, runs=2, shard=(1, 10**7))


@pytest.mark.parametrize("sets", [{}, {"opinion.damping": 1.0, "opinion.other_weight": 1.0}])
def test_bifurcation_equals_the_cli_json(sets):
    args = [a for k, v in sets.items() for a in ("--set", f"{k}={v}")]
    expected = cli_json("bifurcation", "--steps", 60, *args)
    got = sidestep.bifurcation(set=sets, steps=60)
    assert got == expected
    assert got["critical_attention"] == pytest.approx(got["critical_attention_closed_form"], rel=1e-9)


def test_bifurcation_errors_are_the_cli_messages():
    with pytest.raises(ValueError) as e:
        sidestep.bifurcation(set={"model.radius": 2.0})
    assert str(e.value) == cli_error("bifurcation", "--json", "-", "--set", "model.radius=2.0")
    with pytest.raises(ValueError, match="steps"):
        sidestep.bifurcation(steps=1)
