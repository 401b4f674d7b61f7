# SPDX-License-Identifier: GPL-3.0-or-later
"""The frequency-domain run and the speed study (urban rolling-noise case)."""
import json
import math
import subprocess

import numpy as np
import pytest

import railnoise as rn
from conftest import ISO_RECEIVER, compare


def test_frequency_domain_run_gives_sound_and_band_spectra(urban_frequency_run):
    r = urban_frequency_run
    assert r.model.domain == "frequency"
    assert r.solution.domain == "frequency"
    assert isinstance(r.sound, rn.Sound)
    level = r.sound.receivers[ISO_RECEIVER].LAeq_dBA
    assert math.isfinite(level) and 70 < level < 130
    f = r.solution.frequency
    assert isinstance(f, dict)
    n = len(f["band_centre_Hz"])
    assert n > 10
    for key in ("contact_force_ms_N2", "rail_velocity_at_contact_ms_m2_per_s2", "roughness_ms_m2",
                "decay_rate_dB_per_m"):
        assert len(f[key]) == n, key
        assert all(math.isfinite(v) and v >= 0 for v in f[key]), key
    assert r.sound.band_centre_Hz == pytest.approx(f["band_centre_Hz"], rel=1e-12)
    assert r.summary["case"] == "urban_rolling_noise"
    assert "frequency" in r.summary and "wheels" not in r.summary
    assert "frequency domain" in repr(r) and "frequency domain" in repr(r.solution)


def test_a_time_domain_run_has_no_frequency_dict(flat_run):
    assert flat_run.solution.frequency is None


def test_frequency_solution_has_no_time_histories(urban_frequency_run):
    s = urban_frequency_run.solution
    for getter in (lambda: s.wheels, lambda: s.time_s, lambda: s.probes, lambda: urban_frequency_run.wheels,
                   lambda: urban_frequency_run.spectra):
        with pytest.raises(rn.InputError) as info:
            getter()
        (d,) = info.value.diagnostics
        assert d.key == "run.domain"
        assert "frequency" in d.value
        assert "no time histories" in d.rule


def test_frequency_domain_result_writes(urban_frequency_run, tmp_path):
    files = urban_frequency_run.write(tmp_path / "f")
    assert "summary.json" in files and "sound.csv" in files
    assert "time_history.csv" not in files
    assert sorted(files) == sorted(p.name for p in (tmp_path / "f").iterdir())


def test_speed_study_in_the_frequency_domain(tmp_path):
    case = rn.load_case("urban_rolling_noise", set={"run.domain": "frequency"})
    study = rn.speed_study(case, directory=tmp_path / "study")
    assert isinstance(study, rn.SpeedStudy)
    assert study.speeds_km_per_h == pytest.approx([120, 140, 160, 200], rel=1e-9)
    assert len(study.peak_contact_force_N) == 4
    assert study.series
    for s in study.series:
        assert s["speeds_km_per_h"] == pytest.approx(study.speeds_km_per_h)
        levels = s["LAeq_dB"]
        assert len(levels) == 4 and all(math.isfinite(v) for v in levels)
        assert levels == sorted(levels)                   # louder with speed
        lin, log = s["fit_linear"], s["fit_log10"]
        for v in (lin["a_dB"], lin["b_dB_per_km_per_h"], lin["rms_residual_dB"], log["a_dB"],
                  log["k_dB_per_decade"], log["rms_residual_dB"]):
            assert math.isfinite(v)
        # the fit is the least-squares line through the levels
        b, a = np.polyfit(study.speeds_km_per_h, levels, 1)
        assert lin["a_dB"] == pytest.approx(a, abs=1e-6)
        assert lin["b_dB_per_km_per_h"] == pytest.approx(b, abs=1e-8)
        assert 0.02 < lin["b_dB_per_km_per_h"] < 0.2
        assert 20 < log["k_dB_per_decade"] < 40        # rolling noise: ~30 lg V
    # the study at 160 km/h is the single run at 160 km/h
    one = rn.run(rn.load_case("urban_rolling_noise", set={"run.domain": "frequency", "run.speeds": []}))
    eff = [s for s in study.series if s["receiver"] == ISO_RECEIVER and s["model"] == one.sound.receivers[
        ISO_RECEIVER].model][0]
    assert eff["LAeq_dB"][2] == pytest.approx(one.sound.receivers[ISO_RECEIVER].LAeq_dBA, abs=1e-9)
    assert "L_AEQ" in study.csv.upper() or "LAEQ" in study.csv.upper()
    assert ISO_RECEIVER in repr(study) and "km/h" in repr(study)
    assert any((tmp_path / "study").iterdir())          # the directory was written


def test_run_refuses_a_speed_study_case():
    with pytest.raises(rn.InputError) as info:
        rn.run("urban_rolling_noise")
    (d,) = info.value.diagnostics
    assert d.key == "run.speeds"
    assert "speed study" in d.rule
    assert "run.speeds" in str(info.value)


def test_speed_study_writes_what_the_cli_writes(cli, tmp_path):
    py_dir, cli_dir = tmp_path / "py", tmp_path / "cli"
    study = rn.speed_study(rn.load_case("urban_rolling_noise", set={"run.domain": "frequency"}), directory=py_dir)
    done = subprocess.run([str(cli), "run", "urban_rolling_noise", "--set", "run.domain=frequency", "--out",
                           str(cli_dir), "--quiet"], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr

    def tree(root):
        return sorted(str(p.relative_to(root)) for p in root.rglob("*"))

    assert tree(py_dir) == tree(cli_dir)
    assert {"speed_study.csv", "speed_study_fits.csv", "speed_study.json", "speed_120kmh", "speed_200kmh"} <= set(tree(py_dir))
    py = json.loads((py_dir / "speed_study.json").read_text())
    cl = json.loads((cli_dir / "speed_study.json").read_text())
    compare(py, cl)
    # the returned series are the file's
    assert (py_dir / "speed_study.csv").read_text() == study.csv
    assert (py_dir / "speed_study.csv").read_text() == (cli_dir / "speed_study.csv").read_text()
    assert (py_dir / "speed_study_fits.csv").read_text() == study.fits_csv
    assert (py_dir / "speed_study_fits.csv").read_text() == (cli_dir / "speed_study_fits.csv").read_text()


def test_speed_study_progress_and_cancel():
    case = rn.load_case("urban_rolling_noise", set={"run.travel_distance": "0.6 m", "run.max_frequency": "2 kHz",
                                                    "run.speeds": ["120 km/h", "200 km/h"]})
    calls = []
    study = rn.speed_study(case, progress=lambda f, s, w: calls.append(f))
    assert study.speeds_km_per_h == pytest.approx([120, 200])
    assert calls.count(1.0) == 2                      # each speed's time-domain solve reports its end
    assert all(0 < f <= 1 for f in calls)
    assert all(p > 0 for p in study.peak_contact_force_N)

    def cancel(f, s, w):
        raise InterruptedError("cancelled")

    with pytest.raises(InterruptedError, match="cancelled"):
        rn.speed_study(case, progress=cancel)
