# SPDX-License-Identifier: GPL-3.0-or-later
"""rn.frf: the virtual hammer test of a case's track."""
import csv
import json

import numpy as np
import pytest

import railnoise as rn


@pytest.fixture(scope="module")
def frf():
    return rn.frf("insulated_joint_100kmh")


def test_frequencies_and_receptances(frf):
    f = frf.f_Hz
    assert isinstance(f, np.ndarray) and f.dtype == np.float64 and f.ndim == 1
    assert len(f) > 50
    assert np.all(np.diff(f) > 0)
    assert not f.flags.writeable
    curves = frf.receptance_m_per_N
    assert {"above_sleeper", "mid_span"} <= set(curves)
    for name, r in curves.items():
        assert r.dtype == np.complex128, name
        assert r.shape == f.shape, name
        assert np.all(np.isfinite(r)), name
    # a point receptance at low frequency: static-like, real part ~ 1e-8 m/N, and it is passive
    point = curves["above_sleeper"]
    assert 1e-9 < point[0].real < 1e-7
    assert np.all(point.imag <= 1e-15)
    # reciprocity: the two transfer receptances are the same
    if {"above_sleeper->mid_span", "mid_span->above_sleeper"} <= set(curves):
        assert np.allclose(curves["above_sleeper->mid_span"], curves["mid_span->above_sleeper"], rtol=1e-9)


def test_resonances_have_names_and_frequencies(frf):
    res = frf.resonances
    assert len(res) >= 2
    names = [r["name"] for r in res]
    assert all(isinstance(n, str) and n for n in names)
    assert "pinned-pinned" in names
    for r in res:
        assert r["curve"] in frf.receptance_m_per_N
        assert frf.f_Hz[0] <= r["found_Hz"] <= frf.f_Hz[-1]
        assert r["found_Hz"] == pytest.approx(r["estimate_Hz"], rel=0.25)
    pp = [r for r in res if r["name"] == "pinned-pinned"][0]
    assert 700 < pp["found_Hz"] < 1400                # 0.6 m sleeper spacing, UIC54
    assert frf.dofs > 0
    assert frf.peaks_above_sleeper_Hz and frf.peaks_mid_span_Hz


def test_frf_write(frf, tmp_path):
    files = frf.write(str(tmp_path / "frf"))
    assert {"frf.csv", "frf_summary.json", "case.resolved.toml"} <= set(files)
    assert sorted(files) == sorted(p.name for p in (tmp_path / "frf").iterdir())
    summary = json.loads((tmp_path / "frf" / "frf_summary.json").read_text())
    assert summary
    assert summary["case"] == "insulated_joint_100kmh"
    assert [r["name"] for r in summary["resonances"]] == [r["name"] for r in frf.resonances]
    # frf.csv: one row per frequency and curve, |receptance| as the arrays give it
    with open(tmp_path / "frf" / "frf.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    curves = frf.receptance_m_per_N
    assert len(rows) == len(frf.f_Hz) * len(curves)
    for name, r in curves.items():
        mine = [row for row in rows if row["point"] == name]
        assert len(mine) == len(frf.f_Hz), name
        assert np.allclose([float(row["f_Hz"]) for row in mine], frf.f_Hz, rtol=1e-6)
        assert np.allclose([float(row["receptance_abs_m_per_N"]) for row in mine], np.abs(r), rtol=1e-6)


def test_frf_repr(frf):
    text = repr(frf)
    assert text.startswith("<railnoise.FrfResult 'insulated_joint_100kmh'")
    assert f"{len(frf.receptance_m_per_N)} curves" in text


def test_frf_of_a_case_object_with_overrides(frf):
    case = rn.load_case("insulated_joint_100kmh", set={"track.support.pad_stiffness": "300 MN/m"})
    soft = rn.frf(case)
    assert "insulated_joint_100kmh" in repr(soft)
    stiff = frf
    rp = {r["name"]: r["found_Hz"] for r in soft.resonances}
    rs = {r["name"]: r["found_Hz"] for r in stiff.resonances}
    assert rp["rail on pads"] < rs["rail on pads"]   # softer pads: lower rail-on-pads resonance
