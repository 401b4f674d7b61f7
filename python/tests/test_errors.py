# SPDX-License-Identifier: GPL-3.0-or-later
"""Input errors: rn.InputError with diagnostics (file, line, key, value, rule), and the error types."""
import pytest

import railnoise as rn


def test_error_types():
    assert issubclass(rn.InputError, ValueError)
    assert issubclass(rn.NumericalError, ArithmeticError)
    assert not issubclass(rn.NumericalError, rn.InputError)
    assert rn.InputError.__name__ == "InputError" and rn.NumericalError.__name__ == "NumericalError"


def test_a_bad_speed_is_an_input_error_and_leaves_the_case_unchanged():
    case = rn.load_case("wheel_flat_150kmh", set={"run.speed": "100 km/h"})
    before = (case["run.speed"], case.overrides, case.to_toml())
    with pytest.raises(rn.InputError) as info:
        case["run.speed"] = "-5 km/h"
    diagnostics = info.value.diagnostics
    assert len(diagnostics) == 1
    d = diagnostics[0]
    assert d.key == "run.speed"
    assert d.value == '"-5 km/h"'
    assert d.rule == "must be in (0, 150]"
    assert "run.speed" in str(info.value) and "must be in (0, 150]" in str(info.value)
    assert "run.speed" in str(d) and "must be in (0, 150]" in repr(d)
    assert (case["run.speed"], case.overrides, case.to_toml()) == before


def test_a_force_given_for_a_stiffness_names_the_unit_expected():
    case = rn.load_case("wheel_flat_150kmh")
    with pytest.raises(rn.InputError) as info:
        case["track.support.pad_stiffness"] = "1300 MN"
    (d,) = info.value.diagnostics
    assert d.key == "track.support.pad_stiffness"
    assert d.value == '"1300 MN"'
    assert "expected a stiffness in N/m" in d.rule
    assert "force" in d.rule
    assert case["track.support.pad_stiffness"] == pytest.approx(300e6, rel=1e-12)
    assert case.overrides == []


def test_a_bad_value_in_load_case_set_raises():
    with pytest.raises(rn.InputError) as info:
        rn.load_case("wheel_flat_150kmh", set={"run.speed": "-5 km/h"})
    assert [d.key for d in info.value.diagnostics] == ["run.speed"]


def test_unknown_key_gives_a_did_you_mean_hint():
    case = rn.load_case("wheel_flat_150kmh")
    with pytest.raises(rn.InputError) as info:
        case["run.sped"] = "100 km/h"
    (d,) = info.value.diagnostics
    assert d.key == "run.sped"
    assert "unknown key" in d.rule
    assert 'did you mean "run.speed"' in d.rule
    assert case.overrides == []


def test_an_error_in_a_case_file_reports_file_and_line(tmp_path):
    bad = tmp_path / "bad_speed.toml"
    bad.write_text('name = "bad_speed"\n'
                   'description = "a negative speed on line 5"\n'
                   "\n"
                   "[run]\n"
                   'speed = "-5 km/h"\n'
                   'travel_distance = "1 m"\n', encoding="utf-8")
    with pytest.raises(rn.InputError) as info:
        rn.load_case(bad)
    (d,) = info.value.diagnostics
    assert d.file == str(bad)
    assert d.line == 5
    assert d.column > 0
    assert d.key == "run.speed"
    assert d.rule == "must be in (0, 150]"
    assert f"{bad}:5:" in str(info.value)


def test_invalid_toml_reports_file_and_line(tmp_path):
    bad = tmp_path / "not_toml.toml"
    bad.write_text('name = "x"\n[run]\nspeed = "100 km/h\n', encoding="utf-8")   # unterminated string
    with pytest.raises(rn.InputError) as info:
        rn.load_case(bad)
    (d,) = info.value.diagnostics
    assert d.file == str(bad)
    assert d.line == 3
    assert "not valid TOML" in d.rule


def test_missing_case_is_an_input_error(tmp_path):
    with pytest.raises(rn.InputError, match="no such case file"):
        rn.load_case(tmp_path / "does_not_exist.toml")
    with pytest.raises(rn.InputError, match="no bundled case"):
        rn.load_case("no_such_bundled_case")


def test_unsupported_value_type_is_a_type_error():
    case = rn.load_case("wheel_flat_150kmh")
    with pytest.raises(TypeError):
        case["run.speeds"] = [{"speed": 1}]
    assert case.overrides == []


def test_a_directory_or_an_empty_file_is_not_a_case(tmp_path):
    with pytest.raises(rn.InputError) as info:
        rn.load_case(tmp_path)
    assert "is not a case file" in info.value.diagnostics[0].rule
    empty = tmp_path / "empty.toml"
    empty.write_text("\n", encoding="utf-8")
    with pytest.raises(rn.InputError) as info:
        rn.load_case(empty)
    assert "empty" in info.value.diagnostics[0].rule


def test_an_unwritable_results_folder_is_an_io_error(flat_run, tmp_path):
    blocker = tmp_path / "a_file"
    blocker.write_text("x", encoding="utf-8")
    with pytest.raises(rn.IoError) as info:
        flat_run.write(blocker / "sub")
    assert issubclass(rn.IoError, OSError)
    assert "cannot create the results folder" in str(info.value)


def test_a_run_above_its_memory_budget_is_a_resource_error_naming_the_keys():
    assert issubclass(rn.ResourceError, rn.InputError)
    case = rn.load_case("wheel_flat_150kmh", set={"run.travel_distance": "1000 m"})
    with pytest.raises(rn.ResourceError) as info:
        rn.build(case)
    d = info.value.diagnostics[0]
    assert d.key == "run.max_memory"
    assert "the time-domain run needs" in d.rule and "run.travel_distance" in d.rule
    assert "output.sample_every" in d.rule and "raise run.max_memory" in d.rule
    case = rn.load_case("insulated_joint_100kmh", set={"run.max_memory": "1 MB"})
    with pytest.raises(rn.ResourceError):
        rn.run(case)
    case["run.max_memory"] = "1 GiB"
    assert rn.build(case) is not None
