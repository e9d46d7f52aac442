"""Python threads: runs in threads equal the same runs one after another, and a run
in C++ lets other Python threads go on (the GIL is released)."""
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import sidestep
from conftest import SCENARIOS, scenario_path


def test_runs_in_threads_equal_sequential_runs():
    s = sidestep.load(scenario_path("blocking"))
    seeds = range(1, 9)
    sequential = [sidestep.run(s, seed=k) for k in seeds]
    with ThreadPoolExecutor(max_workers=4) as pool:
        parallel = list(pool.map(lambda k: sidestep.run(s, seed=k), seeds))
    for a, b in zip(sequential, parallel):
        assert a.summary == b.summary
        for column in ["t", "x", "y", "heading", "opinion", "attention", "mode"]:
            assert np.array_equal(getattr(a, column), getattr(b, column)), column
    assert len({r.summary["aircraft"][0]["flight_time"] for r in sequential}) > 1  # seeds differ


def test_sweeps_in_threads_equal_sequential_sweeps():
    spec = SCENARIOS / "sweep-paper.toml"
    jobs = [dict(runs=12, seed=k, threads=1) for k in (1, 2, 3)]
    sequential = [sidestep.sweep(spec, **j).summary for j in jobs]
    with ThreadPoolExecutor(max_workers=3) as pool:
        parallel = list(pool.map(lambda j: sidestep.sweep(spec, **j).summary, jobs))
    assert sequential == parallel


def long_flight():
    """Two aircraft that never meet, flying 8 km at 1 m/s: 800,000 steps of 0.01 s."""
    return sidestep.Scenario([{"start": (0, 0), "target": (8000, 0)},
                              {"start": (0, 100), "target": (8000, 100)}],
                             set={"sim.duration": 8100.0})


def test_python_threads_run_while_a_run_is_in_cpp():
    s = long_flight()
    ticks, window = [], {}
    stop = threading.Event()

    def ticker():
        while not stop.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.001)

    def worker():
        window["start"] = time.monotonic()
        window["summary"] = sidestep.run(s, record_every=0).summary
        window["end"] = time.monotonic()

    tick_thread = threading.Thread(target=ticker)
    tick_thread.start()
    run_thread = threading.Thread(target=worker)
    run_thread.start()
    run_thread.join()
    stop.set()
    tick_thread.join()
    assert window["summary"]["steps"] > 700_000
    inside = [t for t in ticks if window["start"] < t < window["end"]]
    # Holding the GIL, the run would let at most a tick or two in at its edges.
    assert len(inside) >= 20, (len(inside), window["end"] - window["start"])
