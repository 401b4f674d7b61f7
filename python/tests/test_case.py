# SPDX-License-Identifier: GPL-3.0-or-later
"""railnoise.load_case and railnoise.Case: paths, bundled names, overrides, SI values, copies."""
import math
from pathlib import Path

import pytest

import railnoise as rn


def test_load_case_from_a_path(repo_root):
    path = repo_root / "cases" / "insulated_joint_100kmh.toml"
    case = rn.load_case(path)
    assert case.name == "insulated_joint_100kmh"
    assert Path(case.file).resolve() == path
    assert case.overrides == []
    assert case["run.speed"] == pytest.approx(100 / 3.6, rel=1e-9)   # "100 km/h" in m/s
    assert case["track.joint.gap"] == pytest.approx(0.006, rel=1e-9)  # "6 mm"


def test_load_case_from_a_path_string_outside_the_cases_folder(repo_root):
    case = rn.load_case(str(repo_root / "bench" / "cases" / "reference_flat.toml"))
    assert case.name == "reference_flat"
    assert case["run.time_step"] == pytest.approx(10e-6, rel=1e-9)     # "10 us"
    assert case["track.support.pad_stiffness"] == pytest.approx(1.3e9, rel=1e-9)


def test_load_case_by_bundled_name(repo_root):
    case = rn.load_case("wheel_flat_150kmh")
    assert case.name == "wheel_flat_150kmh"
    assert Path(case.file).resolve() == repo_root / "cases" / "wheel_flat_150kmh.toml"
    assert "40 mm" in case.description
    assert case["run.speed"] == pytest.approx(150 / 3.6, rel=1e-9)
    assert case["vehicle.flats[0].length"] == pytest.approx(0.04, rel=1e-9)
    assert case["vehicle.wheel_radius"] == pytest.approx(0.42, rel=1e-9)


def test_bundled_cases_are_listed():
    listed = rn.cases()
    assert {"insulated_joint_100kmh", "wheel_flat_150kmh", "urban_rolling_noise"} <= set(listed)
    assert "wheel flat" in listed["wheel_flat_150kmh"]


def test_load_case_with_set_overrides():
    case = rn.load_case("wheel_flat_150kmh", set={"run.speed": "100 km/h", "vehicle.flats[0].length": "30 mm"})
    assert case["run.speed"] == pytest.approx(27.777777777777, rel=1e-9)
    assert case["vehicle.flats[0].length"] == pytest.approx(0.03, rel=1e-9)
    assert case.overrides == ["run.speed=100 km/h", "vehicle.flats[0].length=30 mm"]


def test_setting_keys_parses_units_like_set():
    case = rn.load_case("wheel_flat_150kmh")
    case["run.speed"] = "100 km/h"
    assert case["run.speed"] == pytest.approx(27.7777777778, rel=1e-9)
    case["vehicle.flats[0].length"] = "40 mm"
    assert case["vehicle.flats[0].length"] == pytest.approx(0.04, rel=1e-12)
    case["vehicle.flats[0].length"] = "25 mm"
    assert case["vehicle.flats[0].length"] == pytest.approx(0.025, rel=1e-12)
    case["track.support.pad_stiffness"] = "250 MN/m"
    assert case["track.support.pad_stiffness"] == pytest.approx(250e6, rel=1e-12)
    case["run.speed"] = 30                       # a bare number is SI (m/s)
    assert case["run.speed"] == pytest.approx(30.0)
    case.set(**{"run.speed": "72 km/h", "run.max_frequency": "4 kHz"})
    assert case["run.speed"] == pytest.approx(20.0, rel=1e-9)
    assert case["run.max_frequency"] == pytest.approx(4000.0, rel=1e-12)
    assert case.overrides[-2:] == ["run.speed=72 km/h", "run.max_frequency=4 kHz"]


def test_list_values_are_set_as_toml_lists():
    case = rn.load_case("urban_rolling_noise")
    assert [round(v * 3.6, 6) for v in case["run.speeds"]] == [120, 140, 160, 200]
    case["run.speeds"] = ["100 km/h", "180 km/h"]
    assert [round(v * 3.6, 6) for v in case["run.speeds"]] == [100, 180]
    case["run.speeds"] = []
    assert case["run.speeds"] == []


def test_unknown_key_on_get_is_a_key_error():
    case = rn.load_case("wheel_flat_150kmh")
    with pytest.raises(KeyError, match="run.no_such_key"):
        case["run.no_such_key"]
    with pytest.raises(KeyError):
        case["vehicle.flats[7].length"]


def test_repr_names_the_case_file_and_overrides():
    case = rn.load_case("wheel_flat_150kmh", set={"run.speed": "100 km/h"})
    text = repr(case)
    assert text.startswith("<railnoise.Case 'wheel_flat_150kmh'")
    assert "wheel_flat_150kmh.toml" in text
    assert "run.speed=100 km/h" in text


def test_copy_is_independent():
    case = rn.load_case("wheel_flat_150kmh")
    other = case.copy()
    other["run.speed"] = "100 km/h"
    other["vehicle.flats[0].length"] = "20 mm"
    assert case["run.speed"] == pytest.approx(150 / 3.6, rel=1e-9)
    assert case["vehicle.flats[0].length"] == pytest.approx(0.04, rel=1e-12)
    assert case.overrides == []
    assert other["run.speed"] == pytest.approx(100 / 3.6, rel=1e-9)
    assert other["vehicle.flats[0].length"] == pytest.approx(0.02, rel=1e-12)
    case["run.speed"] = "50 km/h"                # and the other way round
    assert other["run.speed"] == pytest.approx(100 / 3.6, rel=1e-9)


def test_to_toml_is_the_resolved_case_in_si():
    case = rn.load_case("wheel_flat_150kmh", set={"run.speed": "36 km/h"})
    text = case.to_toml()
    assert 'name = "wheel_flat_150kmh"' in text
    assert "speed = 10" in text
    assert math.isclose(case["run.speed"], 10.0)


def test_a_failed_set_of_several_keys_leaves_the_case_unchanged():
    case = rn.load_case("wheel_flat_150kmh")
    with pytest.raises(rn.InputError):
        case.set(**{"run.speed": "100 km/h", "run.max_frequency": "-3 kHz"})
    assert case.overrides == []
    assert case["run.speed"] == pytest.approx(150 / 3.6, rel=1e-9)


def test_case_values_are_the_values_the_run_uses():
    case = rn.load_case("wheel_flat_150kmh", set={"run.speed": "100 km/h"})
    assert case["run.speed"] == 100 / 3.6
