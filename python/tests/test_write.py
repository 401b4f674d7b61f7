# SPDX-License-Identifier: GPL-3.0-or-later
"""RunResult.write writes what `railnoise run` writes, with the same summary.json."""
import json
import math
import subprocess

import pytest

from conftest import SHORT_FLAT, URBAN_FREQUENCY, compare


def test_compare_can_fail():
    compare({"a": [1.0, "x"], "wall_time_s": 1}, {"a": [1.0 + 1e-12, "x"], "wall_time_s": 2})
    with pytest.raises(AssertionError):
        compare({"a": 1.0}, {"a": 1.0 + 1e-6})
    with pytest.raises(AssertionError):
        compare({"a": 1.0}, {"b": 1.0})
    with pytest.raises(AssertionError):
        compare({"a": [1, 2]}, {"a": [1]})


def run_cli(cli, case, out, overrides):
    """railnoise run CASE --out OUT --quiet with each override as --set (lists as JSON, like TOML arrays)."""
    command = [str(cli), "run", case, "--out", str(out), "--quiet"]
    for key, value in overrides.items():
        command += ["--set", f"{key}={value if isinstance(value, str) else json.dumps(value)}"]
    done = subprocess.run(command, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr


@pytest.fixture(scope="module")
def both(cli, tmp_path_factory, flat_run):
    """The shared shortened wheel-flat run (rn.run) written by Python and by the CLI with the same --set overrides."""
    root = tmp_path_factory.mktemp("write")
    py_dir, cli_dir = root / "py", root / "cli"
    files = flat_run.write(py_dir)
    run_cli(cli, "wheel_flat_150kmh", cli_dir, SHORT_FLAT)
    return files, py_dir, cli_dir


def test_write_gives_the_cli_files(both):
    files, py_dir, cli_dir = both
    written = sorted(p.name for p in py_dir.iterdir())
    assert sorted({f.split("/")[0] for f in files}) == written     # vibration_frames/ holds the frames
    assert written == sorted(p.name for p in cli_dir.iterdir())
    assert {"summary.json", "time_history.csv", "spectra.csv", "case.resolved.toml", "sound.csv"} <= set(written)
    assert "sound_comparison.csv" in written        # compare_without_flats = true
    for name in written:
        assert (py_dir / name).stat().st_size > 0, name


def test_summary_json_agrees_with_the_cli(both, flat_run):
    _, py_dir, cli_dir = both
    py = json.loads((py_dir / "summary.json").read_text())
    cl = json.loads((cli_dir / "summary.json").read_text())
    compare(py, cl)
    compare(py, flat_run.summary)                   # the file is RunResult.summary
    assert py["run"]["steps"] == flat_run.solution.steps


def test_resolved_case_agrees_with_the_cli(both):
    _, py_dir, cli_dir = both
    assert (py_dir / "case.resolved.toml").read_text() == (cli_dir / "case.resolved.toml").read_text()


def test_frequency_domain_write_agrees_with_the_cli(cli, tmp_path, urban_frequency_run):
    py_dir, cli_dir = tmp_path / "py", tmp_path / "cli"
    files = urban_frequency_run.write(py_dir)
    run_cli(cli, "urban_rolling_noise", cli_dir, URBAN_FREQUENCY)
    assert sorted(files) == sorted(p.name for p in cli_dir.iterdir())
    compare(json.loads((py_dir / "summary.json").read_text()), json.loads((cli_dir / "summary.json").read_text()))
    for name in files:
        if name != "summary.json":
            same_file(py_dir / name, cli_dir / name, name)


def same_file(a_path, b_path, name):
    """The same content: binary files (WAV, VTK) byte for byte, report.html left out (it is made
    from the other files, compared here, and names its folder and the wall time), text as same_text."""
    if name == "report.html":
        return
    if a_path.suffix in (".wav", ".vtu", ".pvd") or a_path.is_dir():
        if a_path.is_dir():
            for f in sorted(a_path.iterdir()):
                same_file(f, b_path / f.name, f"{name}/{f.name}")
            return
        assert a_path.read_bytes() == b_path.read_bytes(), f"{name}: the Python and CLI files differ"
        return
    same_text(a_path.read_text(), b_path.read_text(), name)


def same_text(a, b, name, rel=1e-6):
    """Two CSV/TOML texts with the same lines and cells; numeric cells within rel (the last printed digit)."""
    la, lb = a.splitlines(), b.splitlines()
    assert len(la) == len(lb), f"{name}: {len(la)} vs {len(lb)} lines"
    for i, (x, y) in enumerate(zip(la, lb)):
        if x == y:
            continue
        cx, cy = x.split(","), y.split(",")
        assert len(cx) == len(cy), f"{name}:{i + 1}: {x!r} vs {y!r}"
        for u, v in zip(cx, cy):
            if u != v:
                assert math.isclose(float(u), float(v), rel_tol=rel), f"{name}:{i + 1}: {u} vs {v}"


def test_every_other_file_is_the_cli_file(both):
    files, py_dir, cli_dir = both
    for name in files:
        if name != "summary.json":
            same_file(py_dir / name, cli_dir / name, name)
