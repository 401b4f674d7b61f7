# SPDX-License-Identifier: GPL-3.0-or-later
"""The train pass-by of the bundled wagon case through the Python package (issue 13)."""
import numpy as np
import pytest

import railnoise as rn

from conftest import ISO_RECEIVER


def test_passby_rows_agree_with_the_summary(repo_root):
    case = rn.load_case(repo_root / "cases" / "wheel_flat_passby_150kmh.toml",
                        set={"run.max_frequency": "3 kHz", "run.travel_distance": "2.9 m"})
    result = rn.run(case)
    p = result.passby
    assert p is not None
    assert p.states == ["with_flats", "without_flats"]
    assert p.Tp_s == pytest.approx(19.74 / (150 / 3.6), rel=1e-12)
    rows = {(r["name"], r["model"]): r for r in p.receivers}
    flat, smooth = rows[(ISO_RECEIVER, "efficiency")], rows[(ISO_RECEIVER, "efficiency_without_flats")]
    assert flat["LpAeq_Tp_dBA"] > smooth["LpAeq_Tp_dBA"]
    assert flat["LAE_dBA"] - flat["TEL_dBA"] == pytest.approx(10 * np.log10(p.Tp_s), abs=1e-9)
    assert len(flat["history_t_s"]) == len(flat["history_LpAF_dBA"]) > 100
    assert np.max(flat["history_LpAF_dBA"]) == pytest.approx(flat["LpAFmax_dBA"], abs=1e-9)
    (entry,) = [e for e in result.summary["passby"]["receivers"]
                if e["receiver"] == ISO_RECEIVER and e["model"] == "efficiency"]
    assert entry["LpAeq_Tp_dBA"] == pytest.approx(flat["LpAeq_Tp_dBA"], rel=1e-12)
    assert any("roughness" in n for n in p.notes)


def test_no_passby_without_a_train(flat_run):
    assert flat_run.passby is None
