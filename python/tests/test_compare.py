# SPDX-License-Identifier: GPL-3.0-or-later
"""rn.compare: a run's wheel acceleration written as a measured record, delayed and scaled by
numpy, comes back with the delay and the gain; bad keywords name the keyword."""
import math

import numpy as np
import pytest

import railnoise as rn


@pytest.fixture(scope="module")
def written_run(flat_run, tmp_path_factory):
    folder = tmp_path_factory.mktemp("compare") / "run"
    flat_run.write(folder)
    return folder


def test_delayed_and_scaled_wheel_acceleration(written_run, tmp_path):
    t = np.asarray(flat_run_time(written_run))
    a = column(written_run, "wheel_acceleration_m_per_s2[wheel1]")
    fs = 1.0 / np.mean(np.diff(t))
    delay_samples, gain = 25, 0.8
    x = np.concatenate([np.zeros(delay_samples), gain * a, np.zeros(40)])
    tt = t[0] + np.arange(x.size) / fs
    path = tmp_path / "aba.csv"
    np.savetxt(path, np.column_stack([tt, x]), delimiter=",", header="time_s,axlebox_acceleration_m_per_s2",
               comments="", fmt="%.17g")
    c = rn.compare(path, written_run)
    (pair,) = c.summary["pairs"]
    assert c.summary["kind"] == "axlebox"
    assert pair["computed"] == "wheel_acceleration_m_per_s2[wheel1]"
    assert pair["time"]["lag_samples"] == delay_samples
    assert pair["time"]["lag_s"] == pytest.approx(delay_samples / fs, rel=1e-6)
    assert pair["time"]["correlation"] == pytest.approx(1.0, abs=1e-9)
    assert np.allclose(pair["bands"]["difference_dB"], 20 * math.log10(gain), atol=1e-6)
    files = c.write(str(tmp_path / "out"))
    assert "compare_summary.csv" in files and (tmp_path / "out" / "compare.json").exists()


def test_bad_keywords_name_the_keyword(written_run):
    th = written_run / "time_history.csv"
    with pytest.raises(rn.InputError, match="kind = hammer: must be frf, axlebox, rail or passby"):
        rn.compare(th, written_run, kind="hammer")
    with pytest.raises(rn.InputError, match=r"columns = nope: unknown column"):
        rn.compare(th, written_run, columns="nope")
    with pytest.raises(rn.InputError, match=r"run_columns = nope: no such column"):
        rn.compare(th, written_run, columns="wheel_acceleration_m_per_s2[wheel1]", run_columns="nope")
    with pytest.raises(rn.InputError, match=r"lowpass = 2 m: expected a frequency"):
        rn.compare(th, written_run, columns="wheel_acceleration_m_per_s2[wheel1]", lowpass="2 m")


def flat_run_time(folder):
    return column(folder, "t_s")


def column(folder, name):
    """A column of the run's time_history.csv (its first line is a comment)."""
    with open(folder / "time_history.csv", encoding="utf-8") as f:
        f.readline()
        header = f.readline().strip().split(",")
    data = np.loadtxt(folder / "time_history.csv", delimiter=",", skiprows=2, usecols=[header.index(name)])
    return data
