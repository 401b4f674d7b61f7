# SPDX-License-Identifier: GPL-3.0-or-later
"""railnoise.sweep: the same study through Python and through the command line gives the same table."""
import subprocess

import pytest

import railnoise as rn


def write_study(path, repo_root):
    path.write_text(f'''case = "{repo_root / 'cases' / 'wheel_flat_150kmh.toml'}"
[set]
"run.travel_distance" = "0.6 m"
"run.start_position" = "-0.3 m"
"run.max_frequency" = "3 kHz"
"sound.compare_without_flats" = false
[[vary]]
key = "vehicle.flats[0].length"
values = ["20 mm", "40 mm"]
''')
    return path


def test_sweep_gives_the_cli_table(cli, repo_root, tmp_path):
    study = write_study(tmp_path / "study.toml", repo_root)
    s = rn.sweep(study, directory=tmp_path / "py", jobs=2)
    assert [p["status"] for p in s.points] == ["ran", "ran"]
    assert s.points[1]["inputs"] == "vehicle.flats[0].length = 40 mm"
    assert s.files[0] == "sweep.csv"
    assert (tmp_path / "py" / "sweep.csv").read_text() == s.csv
    done = subprocess.run([str(cli), "sweep", str(study), "--out", str(tmp_path / "cli"), "--quiet"],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "cli" / "sweep.csv").read_text() == s.csv
    again = rn.sweep(study, directory=tmp_path / "py")
    assert [p["status"] for p in again.points] == ["reused", "reused"]
    assert again.csv == s.csv


def test_sweep_errors_name_the_study_line(tmp_path, repo_root):
    study = tmp_path / "bad.toml"
    study.write_text(f'case = "{repo_root / "cases" / "wheel_flat_150kmh.toml"}"\n[[vary]]\nkey = "run.sped"\nvalues = [1]\n')
    with pytest.raises(rn.InputError) as info:
        rn.sweep(study, directory=tmp_path / "s")
    assert "did you mean run.speed?" in str(info.value)
