# SPDX-License-Identifier: GPL-3.0-or-later
"""Progress callbacks (fractions up to 1, exceptions propagate) and the GIL released during a run."""
import threading
import time

import pytest

import railnoise as rn
from conftest import SHORT_FLAT

# The solver reports progress every 2000 steps: 0.6 m at 20 km/h is 6480 steps of 16.7 us,
# so four calls, in about half a second.
SLOW = dict(SHORT_FLAT, **{"run.speed": "20 km/h"})


def test_progress_fractions_increase_to_one():
    calls = []
    result = rn.run(rn.load_case("wheel_flat_150kmh", set=SLOW), progress=lambda *a: calls.append(a))
    assert len(calls) >= 3
    fractions = [c[0] for c in calls]
    assert all(0 < f <= 1 for f in fractions)
    assert all(a < b for a, b in zip(fractions, fractions[1:]))
    assert fractions[-1] == 1.0
    simulated = [c[1] for c in calls]
    assert all(a < b for a, b in zip(simulated, simulated[1:]))
    assert simulated[-1] == pytest.approx(result.solution.steps * result.solution.dt_s, rel=1e-9)
    walls = [c[2] for c in calls]
    assert all(a <= b for a, b in zip(walls, walls[1:])) and walls[0] >= 0


def test_solve_takes_a_progress_callback_too():
    model = rn.build(rn.load_case("wheel_flat_150kmh", set=SLOW))
    fractions = []
    rn.solve(model, progress=lambda f, s, w: fractions.append(f))
    assert fractions == sorted(fractions) and fractions[-1] == 1.0 and len(fractions) >= 3


class Cancel(Exception):
    pass


def test_an_exception_in_the_callback_propagates_from_run():
    calls = []

    def callback(fraction, simulated_s, wall_s):
        calls.append(fraction)
        raise Cancel(f"stopped at {fraction:.2f}")

    with pytest.raises(Cancel, match="stopped at"):
        rn.run(rn.load_case("wheel_flat_150kmh", set=SLOW), progress=callback)
    assert len(calls) == 1 and calls[0] < 1.0       # the solver stopped at the first report


def test_an_exception_in_the_callback_propagates_from_solve():
    model = rn.build(rn.load_case("wheel_flat_150kmh", set=SLOW))

    def callback(fraction, simulated_s, wall_s):
        if fraction > 0.5:
            raise KeyError("from the callback")

    with pytest.raises(KeyError, match="from the callback"):
        rn.solve(model, progress=callback)
    # the model is still usable afterwards
    assert rn.solve(model).wheels[0].peak_contact_force_N > 0


def test_a_run_in_a_thread_lets_python_run_meanwhile():
    case = rn.load_case("wheel_flat_150kmh", set=dict(SHORT_FLAT, **{"run.travel_distance": "1.2 m"}))
    out = {}

    def work():
        try:
            out["result"] = rn.run(case)
        except BaseException as e:   # noqa: BLE001 - reported below
            out["error"] = e

    worker = threading.Thread(target=work)
    count = 0
    start = time.perf_counter()
    worker.start()
    while worker.is_alive():
        count += 1
    elapsed = time.perf_counter() - start
    worker.join()
    assert "error" not in out, out.get("error")
    assert out["result"].wheels[0].peak_contact_force_N > 0
    # With the GIL held through the C++ run this loop would only run until the worker enters it
    # (one switch interval, 5 ms: some 10^4 iterations); released, it runs all along (~10^6 / s,
    # the run takes ~0.4 s here).
    assert count > 100_000, f"{count} iterations in {elapsed:.2f} s"


def test_two_runs_in_threads_give_the_same_result_as_one():
    case = rn.load_case("wheel_flat_150kmh", set=SHORT_FLAT)
    results = [None, None]

    def work(i):
        results[i] = rn.run(case.copy())

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    a, b = (r.wheels[0].peak_contact_force_N for r in results)
    assert a == b
    assert results[0].sound.receivers["iso3095_7.5m_1.2m"].LAeq_dBA == results[1].sound.receivers[
        "iso3095_7.5m_1.2m"].LAeq_dBA
