"""The numpy trace of sidestep.run() holds exactly the rows of `sidestep run --csv`."""
import numpy as np
import pytest

import sidestep
from conftest import cli, scenario_path

COLUMNS = ["x", "y", "heading", "desired", "nominal", "safe", "opinion", "attention"]


def read_csv(path):
    rows = np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding="utf-8")
    return rows


@pytest.mark.parametrize("name,opinion", [("blocking", True), ("eight", True), ("blocking", False)])
def test_trace_equals_the_csv_bit_for_bit(name, opinion, tmp):
    csv = tmp / "trace.csv"
    cli("run", scenario_path(name), "--csv", csv, "--quiet", *([] if opinion else ["--no-opinion"]))
    rows = read_csv(csv)
    r = sidestep.run(sidestep.load(scenario_path(name)), opinion=opinion)
    n = r.x.shape[1]
    assert r.x.shape == (len(rows) // n, n) and len(rows) == r.x.size
    assert np.array_equal(rows["id"].reshape(-1, n), np.tile(np.arange(n), (r.x.shape[0], 1)))
    assert np.array_equal(rows["t"].reshape(-1, n)[:, 0], r.t)
    for column in COLUMNS:
        assert np.array_equal(rows[column].reshape(-1, n), getattr(r, column)), column
    modes = np.array(sidestep.MODES)[r.mode]
    assert np.array_equal(rows["mode"].reshape(-1, n), modes)
    assert set(np.unique(modes)) >= {"cruising", "avoiding"}


def test_record_every_keeps_every_kth_row():
    s = sidestep.load(scenario_path("blocking"))
    every, sparse = sidestep.run(s), sidestep.run(s, record_every=7)
    for column in ["t", *COLUMNS, "mode"]:
        assert np.array_equal(getattr(every, column)[::7], getattr(sparse, column)), column
    assert sparse.summary == every.summary
    assert sidestep.run(s, record_every=0).t.shape == (0,)


def test_arrays_are_views_of_the_run_buffers_not_copies():
    r = sidestep.run(sidestep.load(scenario_path("symmetric")))
    for column in ["t", *COLUMNS, "mode"]:
        a = getattr(r, column)
        assert not a.flags.owndata and a.base is not None, column  # owned by the capsule
        assert a.flags.c_contiguous
    x = r.x
    del r
    assert np.isfinite(x).all()  # the view keeps its buffer alive
