# SPDX-License-Identifier: GPL-3.0-or-later
"""The pipeline stage by stage: build -> solve -> vibration_field -> sound -> RunResult.from_stages."""
import json
import subprocess
import sys

import numpy as np
import pytest

import railnoise as rn
from conftest import ISO_RECEIVER


@pytest.fixture(scope="module")
def stages():
    case = rn.load_case("wheel_flat_150kmh", set={"run.travel_distance": "0.6 m", "run.start_position": "-0.3 m",
                                                  "run.max_frequency": "3 kHz"})
    model = rn.build(case)
    solution = rn.solve(model)
    field = rn.vibration_field(model, solution)
    sound = rn.sound(model, solution, field)
    return model, solution, field, sound


def test_stages_give_the_levels_of_run(stages, flat_run, tmp_path):
    model, solution, field, sound = stages
    assert isinstance(model, rn.Model) and isinstance(solution, rn.Solution)
    assert isinstance(field, rn.VibrationField) and isinstance(sound, rn.Sound)
    assert model.domain == "time" and solution.domain == "time"
    assert model.wheels == ["wheel1"]
    assert model.dofs > 0 and model.steps == solution.steps
    result = rn.RunResult.from_stages(model, solution, field, sound)
    files = result.write(tmp_path / "stages")
    assert "summary.json" in files and "sound.csv" in files
    written = json.loads((tmp_path / "stages" / "summary.json").read_text())
    expected = flat_run.sound.receivers[ISO_RECEIVER].LAeq_dBA
    assert sound.receivers[ISO_RECEIVER].LAeq_dBA == pytest.approx(expected, rel=1e-12)
    assert result.sound.receivers[ISO_RECEIVER].LAeq_dBA == pytest.approx(expected, rel=1e-12)
    levels = {(e["receiver"], e["model"]): e["LAeq_dB"] for e in written["sound"]["receivers"]}
    for model_name, receivers in flat_run.sound.receivers_by_model.items():
        for name, r in receivers.items():
            assert levels[(name, model_name)] == pytest.approx(r.LAeq_dBA, rel=1e-12)
    assert written["wheels"][0]["peak_contact_force_N"] == pytest.approx(
        flat_run.wheels[0].peak_contact_force_N, rel=1e-12)
    assert np.array_equal(result.wheels[0].contact_force_N, flat_run.wheels[0].contact_force_N)


def test_from_stages_without_sound_writes_the_histories(stages, tmp_path):
    model, solution, _, _ = stages
    result = rn.RunResult.from_stages(model, solution)
    assert result.sound is None
    files = result.write(tmp_path / "nosound")
    assert {"summary.json", "time_history.csv", "spectra.csv", "case.resolved.toml"} <= set(files)
    assert "sound.csv" not in files
    assert "sound" not in result.summary


def test_changing_the_hertz_constant_changes_the_peak_force(flat_case):
    model = rn.build(flat_case)
    stiff = model.hertz_constant
    assert stiff > 1e10                     # N/m^1.5, steel wheel on steel rail
    peak = rn.solve(model).wheels[0].peak_contact_force_N
    model.hertz_constant = stiff / 4
    assert model.hertz_constant == stiff / 4
    softer = rn.solve(model)
    assert softer.wheels[0].peak_contact_force_N < 0.95 * peak
    summary = rn.RunResult.from_stages(model, softer).summary
    assert summary["contact"]["hertz_constant_N_per_m1.5"] == pytest.approx(stiff / 4, rel=1e-12)


@pytest.mark.parametrize("bad", [0.0, -1.0, float("nan"), float("inf")])
def test_an_invalid_hertz_constant_is_an_input_error(flat_case, bad):
    model = rn.build(flat_case)
    before = model.hertz_constant
    with pytest.raises(rn.InputError) as info:
        model.hertz_constant = bad
    (d,) = info.value.diagnostics
    assert d.key == "hertz_constant"
    assert d.rule == "must be finite and > 0"
    assert model.hertz_constant == before


def test_scaling_the_rail_field_by_10_adds_10_dB_to_the_rail(stages):
    model, solution, _, sound = stages
    field = rn.vibration_field(model, solution)     # a fresh field: the shared one stays as it is
    rail = field.rail_ms
    assert rail.ndim == 2 and rail.shape[1] == len(field.band_centre_Hz)
    field.rail_ms = rail * 10
    assert np.allclose(field.rail_ms, rail * 10, rtol=1e-15)
    louder = rn.sound(model, solution, field)
    before = sound.receivers[ISO_RECEIVER].p2_Pa2
    after = louder.receivers[ISO_RECEIVER].p2_Pa2
    mask = before["rail"] > 0
    assert mask.any()
    assert np.allclose(10 * np.log10(after["rail"][mask] / before["rail"][mask]), 10.0, atol=1e-9)
    for component in before:
        if component not in ("rail", "total"):
            assert np.allclose(after[component], before[component], rtol=1e-12), component
    gain = 10 * np.log10(after["total"].sum() / before["total"].sum())
    assert 0 < gain <= 10 + 1e-9
    assert louder.receivers[ISO_RECEIVER].LAeq_dBA > sound.receivers[ISO_RECEIVER].LAeq_dBA


def test_a_field_of_the_wrong_shape_is_an_input_error(stages):
    model, solution, _, _ = stages
    field = rn.vibration_field(model, solution)
    rows, cols = field.rail_ms.shape
    before = field.rail_ms
    for shape in [(rows, cols + 1), (rows - 1, cols), (rows * cols,)]:
        with pytest.raises(rn.InputError) as info:
            field.rail_ms = np.ones(shape)
        (d,) = info.value.diagnostics
        assert d.key == "rail_ms"
        assert f"({rows}, {cols})" in d.rule
    with pytest.raises(rn.InputError):
        field.wheel_ms = np.ones((field.wheel_ms.shape[0] + 1, cols))
    assert np.array_equal(field.rail_ms, before)


MISMATCH = r"""
import railnoise as rn
flat = rn.load_case("wheel_flat_150kmh", set={"run.travel_distance": "0.6 m", "run.start_position": "-0.3 m",
                                              "run.max_frequency": "3 kHz"})
joint = rn.load_case("insulated_joint_100kmh", set={"run.travel_distance": "0.3 m", "run.start_position": "-0.15 m",
                                                    "run.max_frequency": "3 kHz"})
flat_model = rn.build(flat)
flat_solution = rn.solve(flat_model)
flat_field = rn.vibration_field(flat_model, flat_solution)      # 13 bands, 116 rail points
joint_model = rn.build(joint)
joint_solution = rn.solve(joint_model)                          # its field: 12 bands, 112 rail points
try:
    rn.sound(joint_model, joint_solution, flat_field)           # a field of another model
except rn.InputError as e:
    print("InputError", e)
"""


def test_a_field_of_another_model_is_an_input_error_not_a_crash(tmp_path):
    script = tmp_path / "mismatch.py"
    script.write_text(MISMATCH, encoding="utf-8")
    done = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, f"exit status {done.returncode}: {done.stderr[-500:]}"
    assert done.stdout.startswith("InputError")


def test_the_hertz_constant_diagnostic_shows_the_value_given(flat_case):
    model = rn.build(flat_case)
    with pytest.raises(rn.InputError) as info:
        model.hertz_constant = -1e-9
    (d,) = info.value.diagnostics
    assert float(d.value) == -1e-9


def test_stages_of_different_runs_are_not_mixed(flat_case):
    a, b = rn.build(flat_case), rn.build(flat_case)
    solution = rn.solve(a)
    with pytest.raises(rn.InputError) as info:
        rn.vibration_field(b, solution)
    assert info.value.diagnostics[0].key == "solution"
    assert "another model" in info.value.diagnostics[0].rule
    with pytest.raises(rn.InputError):
        rn.RunResult.from_stages(b, solution)
