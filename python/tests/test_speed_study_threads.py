# SPDX-License-Identifier: GPL-3.0-or-later
"""A speed study on two threads (run.threads): the serial study's results, the progress callable
called from the worker threads one call at a time (holding the GIL), and its exceptions propagating."""
import threading
import time

import pytest

import railnoise as rn

SHORT = {"run.travel_distance": "0.6 m", "run.max_frequency": "2 kHz",
         "run.speeds": ["120 km/h", "160 km/h", "200 km/h"]}


def short_study(threads):
    return rn.load_case("urban_rolling_noise", set=dict(SHORT, **{"run.threads": threads}))


def test_two_threads_give_the_serial_study():
    one, two = rn.speed_study(short_study(1)), rn.speed_study(short_study(2))
    assert one.csv == two.csv
    assert one.peak_contact_force_N == two.peak_contact_force_N
    assert one.speeds_km_per_h == two.speeds_km_per_h


def test_the_progress_comes_from_the_workers_one_call_at_a_time():
    calls, overlaps = [], []
    busy = threading.Lock()

    def progress(fraction, simulated_s, wall_s):
        if not busy.acquire(blocking=False):
            overlaps.append(fraction)
            return
        try:
            calls.append((fraction, simulated_s))
            time.sleep(0.001)
        finally:
            busy.release()

    study = rn.speed_study(short_study(2), progress=progress)
    assert not overlaps
    assert [f for f, _ in calls].count(1.0) == 3
    ends = [s for f, s in calls if f == 1.0]            # in speed order: 0.6 m / V
    assert ends == pytest.approx([0.6 / (v / 3.6) for v in study.speeds_km_per_h], abs=3e-5)


def test_an_exception_in_the_callback_propagates_from_two_threads():
    def cancel(fraction, simulated_s, wall_s):
        raise InterruptedError("cancelled from a worker")

    with pytest.raises(InterruptedError, match="cancelled from a worker"):
        rn.speed_study(short_study(2), progress=cancel)


def test_run_threads_is_checked():
    with pytest.raises(rn.InputError) as info:
        short_study(0)
    assert info.value.diagnostics[0].key == "run.threads"
    with pytest.raises(rn.InputError) as info:
        rn.speed_study(short_study(1.5))
    assert info.value.diagnostics[0].key == "run.threads"
