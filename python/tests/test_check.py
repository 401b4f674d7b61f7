# SPDX-License-Identifier: GPL-3.0-or-later
"""rn.check: every problem of a case without solving it."""
import pytest

import railnoise as rn


@pytest.mark.parametrize("name", ["wheel_flat_150kmh", "insulated_joint_100kmh", "urban_rolling_noise"])
def test_bundled_cases_check_clean(name):
    problems, warnings = rn.check(name)
    assert problems == []
    assert isinstance(warnings, list) and all(isinstance(w, str) for w in warnings)


def test_check_of_a_case_object_and_a_path(repo_root):
    problems, _ = rn.check(rn.load_case("wheel_flat_150kmh", set={"run.speed": "100 km/h"}))
    assert problems == []
    problems, _ = rn.check(repo_root / "bench" / "cases" / "reference_flat.toml")
    assert problems == []


def test_a_flat_on_a_wheel_the_vehicle_does_not_have():
    case = rn.load_case("wheel_flat_150kmh")
    case["vehicle.flats[0].wheel"] = 5             # accepted alone: the problem is across fields
    problems, _ = rn.check(case)
    assert len(problems) == 1
    (d,) = problems
    assert isinstance(d, rn.Diagnostic)
    assert d.key == "vehicle.flats[0].wheel"
    assert d.value == "5"
    assert "1 wheel" in d.rule
    with pytest.raises(rn.InputError) as info:     # and the run refuses it
        rn.build(case)
    assert [x.key for x in info.value.diagnostics] == ["vehicle.flats[0].wheel"]


def test_a_fishplate_probe_without_a_joint():
    case = rn.load_case("insulated_joint_100kmh")
    case["track.joint.enabled"] = False
    problems, _ = rn.check(case)
    assert len(problems) == 1, problems
    (d,) = problems
    assert d.key == "output.probes[2].type"        # the third probe, "fishplate_centre"
    assert d.value == '"fishplate"'
    assert "fishplate probe needs track.joint" in d.rule
    assert d.file.endswith("insulated_joint_100kmh.toml") and d.line > 0   # where the probe is


def test_check_reports_a_case_that_does_not_read(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('name = "bad"\n[run]\nspeed = "-5 km/h"\n', encoding="utf-8")
    problems, warnings = rn.check(bad)
    assert [d.key for d in problems] == ["run.speed"]
    assert problems[0].line == 3
    assert warnings == []
