# SPDX-License-Identifier: GPL-3.0-or-later
"""rn.run on the shortened wheel-flat case: zero-copy arrays, summary, spectra, sound, reprs."""
import gc
import math

import numpy as np
import pytest

import railnoise as rn
from conftest import ISO_RECEIVER, SHORT_FLAT


def test_contact_force_is_a_read_only_view(flat_run):
    w = flat_run.wheels[0]
    f = w.contact_force_N
    assert isinstance(f, np.ndarray)
    assert f.dtype == np.float64
    assert f.ndim == 1
    assert f.flags.owndata is False           # a view of the C++ vector, no copy
    assert f.base is not None
    assert f.flags.writeable is False
    with pytest.raises(ValueError):
        f[0] = 1.0
    assert len(f) == len(flat_run.time_s)
    assert np.all(np.isfinite(f))


def test_every_time_history_has_the_length_of_the_time_axis(flat_run):
    n = len(flat_run.time_s)
    t = flat_run.time_s
    assert n == flat_run.solution.steps + 1
    assert np.allclose(np.diff(t), flat_run.solution.dt_s, rtol=1e-9)
    w = flat_run.wheels[0]
    for name in ("x_wheel_m", "x_contact_m", "excitation_drop_m", "wheel_displacement_m", "wheel_velocity_m_per_s",
                 "wheel_acceleration_m_per_s2", "rail_displacement_m", "rail_velocity_m_per_s",
                 "rail_acceleration_m_per_s2"):
        a = getattr(w, name)
        assert a.shape == (n,), name
        assert not a.flags.owndata and not a.flags.writeable, name
    probe = flat_run.probes["rail_mid_span"]
    for a in (probe.displacement_m, probe.velocity_m_per_s, probe.acceleration_m_per_s2):
        assert a.shape == (n,) and not a.flags.writeable
    # the wheel moves over the 0.6 m from -0.3 m (the last step may end up to one step beyond)
    assert w.x_wheel_m[0] == pytest.approx(-0.3, abs=1e-9)
    step = w.x_wheel_m[1] - w.x_wheel_m[0]
    assert 0.3 - 1e-9 <= w.x_wheel_m[-1] < 0.3 + step


def test_arrays_stay_valid_after_the_result_is_gone(flat_case):
    result = rn.run(flat_case)
    force = result.wheels[0].contact_force_N
    time = result.time_s
    peak = result.wheels[0].peak_contact_force_N
    expected = force.copy()
    del result
    gc.collect()
    junk = [np.full(100_000, 7.0) for _ in range(20)]   # reuse freed memory if it had been freed
    assert len(junk) == 20
    assert np.array_equal(force, expected)
    assert force.max() == peak
    assert len(time) == len(force)
    assert time[-1] > time[0]


def test_peak_in_the_array_is_the_wheel_peak(flat_run):
    w = flat_run.wheels[0]
    f = w.contact_force_N
    i = int(np.argmax(f))
    assert f[i] == w.peak_contact_force_N
    assert f.min() == pytest.approx(w.min_contact_force_N, rel=1e-12)
    assert flat_run.time_s[i] == pytest.approx(w.t_at_peak_s, abs=1e-12)
    # a 40 mm flat at 150 km/h under 10 t: roughly twice the static load
    assert w.static_contact_force_N == pytest.approx(98.1e3, rel=1e-3)
    assert 1.5 * w.static_contact_force_N < w.peak_contact_force_N < 4 * w.static_contact_force_N


def test_summary_agrees_with_the_wheel_figures(flat_run):
    s = flat_run.summary
    assert isinstance(s, dict)
    assert s["case"] == "wheel_flat_150kmh"
    assert s["run"]["speed_m_per_s"] == pytest.approx(150 / 3.6, rel=1e-12)
    assert s["run"]["max_frequency_Hz"] == 3000.0
    assert s["run"]["steps"] == flat_run.solution.steps
    assert s["run"]["dt_s"] == flat_run.solution.dt_s
    (ws,) = s["wheels"]
    w = flat_run.wheels[0]
    assert ws["name"] == w.name == "wheel1"
    assert ws["peak_contact_force_N"] == pytest.approx(w.peak_contact_force_N, rel=1e-12)
    assert ws["min_contact_force_N"] == pytest.approx(w.min_contact_force_N, rel=1e-12)
    assert ws["static_contact_force_N"] == pytest.approx(w.static_contact_force_N, rel=1e-12)
    assert ws["x_at_peak_m"] == pytest.approx(w.x_at_peak_m, rel=1e-12)
    assert ws["t_at_peak_s"] == pytest.approx(w.t_at_peak_s, rel=1e-12)
    assert ws["contact_loss_duration_s"] == pytest.approx(w.contact_loss_duration_s, abs=1e-15)
    assert s["contact"]["hertz_constant_N_per_m1.5"] == pytest.approx(flat_run.model.hertz_constant, rel=1e-12)


def test_spectra_have_the_band_keys(flat_run):
    sp = flat_run.spectra
    for key in ("band_centre_Hz", "bands_Hz", "lower_Hz", "upper_Hz", "signals", "overall_dB", "kind"):
        assert key in sp, key
    n = len(sp["bands_Hz"])
    assert n > 5
    assert len(sp["band_centre_Hz"]) == len(sp["lower_Hz"]) == len(sp["upper_Hz"]) == n
    assert sp["kind"] == "third-octave"
    assert 1000.0 in sp["bands_Hz"]
    assert max(sp["upper_Hz"]) <= 3000.0 * 10 ** (1 / 6) * 1.001   # run.max_frequency = 3 kHz
    assert all(lo < c < hi for lo, c, hi in zip(sp["lower_Hz"], sp["band_centre_Hz"], sp["upper_Hz"]))
    force = sp["signals"]["contact_force_N[wheel1]"]
    assert len(force) == n and all(math.isfinite(v) for v in force)


def test_sound_at_the_iso_receiver(flat_run):
    sound = flat_run.sound
    assert isinstance(sound, rn.Sound)
    r = sound.receivers[ISO_RECEIVER]
    assert r.name == ISO_RECEIVER
    assert r.position_m == pytest.approx((0.0, 7.5, 1.2))
    assert math.isfinite(r.LAeq_dBA)
    assert 60 < r.LAeq_dBA < 140
    (entry,) = [e for e in flat_run.summary["sound"]["receivers"]
                if e["receiver"] == ISO_RECEIVER and e["model"] == r.model]
    assert entry["LAeq_dB"] == pytest.approx(r.LAeq_dBA, rel=1e-12)
    # every receiver/model pair is in the summary with its level
    by_model = sound.receivers_by_model
    assert set(by_model) >= {r.model}
    for model, receivers in by_model.items():
        for name, rec in receivers.items():
            (e,) = [e for e in flat_run.summary["sound"]["receivers"]
                    if e["receiver"] == name and e["model"] == model]
            assert e["LAeq_dB"] == pytest.approx(rec.LAeq_dBA, rel=1e-12)
    p2 = r.p2_Pa2
    assert {"rail", "wheel", "total"} <= set(p2)
    assert all(a.shape == (len(sound.band_centre_Hz),) for a in p2.values())
    assert np.allclose(p2["total"], sum(v for k, v in p2.items() if k != "total"), rtol=1e-9)


def test_the_flat_is_louder_than_the_wheel_without_it(flat_run):
    without = flat_run.sound_without_defects
    assert without is not None
    with_flat = flat_run.sound.receivers[ISO_RECEIVER].LAeq_dBA
    smooth = without.receivers[ISO_RECEIVER].LAeq_dBA
    assert with_flat > smooth + 10


def test_reprs_are_readable(flat_run):
    texts = {
        "RunResult": repr(flat_run),
        "Model": repr(flat_run.model),
        "Solution": repr(flat_run.solution),
        "VibrationField": repr(flat_run.field),
        "Sound": repr(flat_run.sound),
        "ReceiverSound": repr(flat_run.sound.receivers[ISO_RECEIVER]),
        "Wheel": repr(flat_run.wheels[0]),
        "Probe": repr(flat_run.probes["rail_mid_span"]),
    }
    for kind, text in texts.items():
        assert text.startswith(f"<railnoise.{kind}"), text
        assert " object at 0x" not in text, text
    assert "wheel_flat_150kmh" in texts["RunResult"] and ISO_RECEIVER in texts["RunResult"]
    assert "wheel_flat_150kmh" in texts["Model"]
    assert ISO_RECEIVER in texts["Sound"] and ISO_RECEIVER in texts["ReceiverSound"]
    assert "wheel1" in texts["Wheel"] and "rail_mid_span" in texts["Probe"]
    assert "time domain" in texts["Solution"]
    assert f"{len(flat_run.sound.band_centre_Hz)} bands" in texts["VibrationField"]
    # the levels shown are the levels
    assert f"{flat_run.sound.receivers[ISO_RECEIVER].LAeq_dBA:.1f}" in texts["ReceiverSound"]
    assert f"{flat_run.wheels[0].peak_contact_force_N / 1e3:.1f} kN" in texts["Wheel"]


def test_run_accepts_a_bundled_name_and_a_path(repo_root):
    # the frequency-domain urban case is quick; here only the entry points are checked
    by_case = rn.run(rn.load_case(repo_root / "cases" / "urban_rolling_noise.toml",
                                  set={"run.domain": "frequency", "run.speeds": []}))
    assert by_case.model.domain == "frequency"
    assert by_case.resolved.name == "urban_rolling_noise"
    with pytest.raises(rn.InputError):
        rn.run("urban_rolling_noise")            # a speed study: see test_frequency.py


def test_write_default_folder_is_results_case_name(flat_run, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    files = flat_run.write()
    folder = tmp_path / "results" / "wheel_flat_150kmh"
    assert folder.is_dir()
    assert sorted(files) == sorted(str(p.relative_to(folder)) for p in folder.rglob("*") if p.is_file())


def test_short_overrides_are_accepted():
    case = rn.load_case("wheel_flat_150kmh", set=SHORT_FLAT)
    assert case["run.travel_distance"] == pytest.approx(0.6)
    assert case["run.start_position"] == pytest.approx(-0.3)
    assert case["run.max_frequency"] == pytest.approx(3000.0)
    problems, warnings = rn.check(case)
    assert problems == []
    # the case's ISO 3095 roughness is synthesised (a note, not a problem)
    assert all(w.startswith("synthesised rail roughness") for w in warnings), warnings


def test_resolved_case_repr(flat_run):
    text = repr(flat_run.resolved)
    assert text.startswith("<railnoise.CaseData 'wheel_flat_150kmh'"), text
    assert "time domain" in text
    assert flat_run.resolved.name == "wheel_flat_150kmh"


def test_sound_and_field_arrays_outlive_their_result(flat_case):
    result = rn.run(flat_case)
    receiver = result.sound.receivers[ISO_RECEIVER]
    arrays = {"p2 rail": receiver.p2_Pa2["rail"], "sigma_rail": result.sound.sigma_rail,
              "power_rail_W": result.sound.power_rail_W, "rail_x_m": result.field.rail_x_m,
              "history_LA_dBA": receiver.history_LA_dBA}
    copies = {k: a.copy() for k, a in arrays.items()}
    for k, a in arrays.items():
        assert not a.flags.owndata and not a.flags.writeable, k
    del result, receiver
    gc.collect()
    junk = [np.full(100_000, -1.0) for _ in range(20)]
    assert len(junk) == 20
    for k, a in arrays.items():
        assert np.array_equal(a, copies[k]), k
    assert np.all(copies["p2 rail"] >= 0) and copies["p2 rail"].max() > 0
