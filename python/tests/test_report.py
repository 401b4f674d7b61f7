# SPDX-License-Identifier: GPL-3.0-or-later
"""rn.report: report.html of a results folder from Python (docs/report.md). The browser test
(tests/report/browser_test.py) renders the reports; these check the API and its errors."""
import pytest

import railnoise as rn


def test_a_written_run_has_a_report_and_report_rebuilds_it(flat_run, tmp_path):
    folder = tmp_path / "flat"
    flat_run.write(folder)
    first = (folder / "report.html").read_text()
    assert "railnoise report: wheel_flat_150kmh" in first
    r = rn.report(folder, lowpass_Hz=1000)
    assert r["kind"] == "run"
    assert r["bytes"] == (folder / "report.html").stat().st_size
    for plot in ["contact_force", "axle_box_acceleration", "wavelet_contact_force", "signal_spectra"]:
        assert plot in r["plots"]
    assert "low-pass 1000 Hz" in (folder / "report.html").read_text()


def test_bad_input_names_the_rule(tmp_path):
    with pytest.raises(ValueError, match=r"lowpass_Hz = -1: must be > 0 Hz"):
        rn.report(tmp_path, lowpass_Hz=-1)
    with pytest.raises(Exception, match="not a railnoise results folder"):
        rn.report(tmp_path)
