# SPDX-License-Identifier: GPL-3.0-or-later
"""output.time_history_format: the time_history/ folder of NumPy .npy columns, read back with numpy
and checked against time_history.csv (which has 10 significant digits)."""
import json
import subprocess

import numpy as np
import pytest

import railnoise as rn
from conftest import SHORT_FLAT


def run_cli(cli, out, fmt, *sets):
    """The shortened wheel-flat case through `railnoise run` with output.time_history_format = fmt
    and the further --set overrides `sets`."""
    command = [str(cli), "run", "wheel_flat_150kmh", "--out", str(out), "--quiet",
               "--set", f"output.time_history_format={fmt}"]
    for key, value in SHORT_FLAT.items():
        command += ["--set", f"{key}={value}"]
    for s in sets:
        command += ["--set", s]
    return subprocess.run(command, capture_output=True, text=True, timeout=120)


@pytest.fixture(scope="module")
def both(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("npy") / "both"
    done = run_cli(cli, out, "both")
    assert done.returncode == 0, done.stderr
    return out, done.stdout


def read_csv(path):
    """The header's column names and the values (rows x columns) of time_history.csv."""
    with open(path) as f:
        note = f.readline()
        names = f.readline().rstrip("\n").split(",")
    assert note.startswith("# railnoise time history")
    return note[2:].rstrip("\n"), names, np.loadtxt(path, delimiter=",", skiprows=2, ndmin=2)


def test_every_column_is_the_csv_column(both):
    out, _ = both
    note, names, table = read_csv(out / "time_history.csv")
    index = json.loads((out / "time_history" / "columns.json").read_text())
    assert [c["name"] for c in index["columns"]] == names
    assert index["note"] == note
    assert index["rows"] == table.shape[0]
    for k, c in enumerate(index["columns"]):
        values = np.load(out / "time_history" / c["file"])
        assert values.dtype == np.dtype("<f8") and values.shape == (table.shape[0],), c["name"]
        assert values.flags.c_contiguous
        np.testing.assert_allclose(values, table[:, k], rtol=1e-9, atol=0, err_msg=c["name"])


def test_the_files_are_named_and_listed(both):
    out, stdout = both
    index = json.loads((out / "time_history" / "columns.json").read_text())
    files = {c["name"]: c["file"] for c in index["columns"]}
    assert files["t_s"] == "t_s.npy"
    assert files["contact_force_N[wheel1]"] == "contact_force_N-wheel1.npy"
    assert {c["unit"] for c in index["columns"]} <= {"s", "m", "N", "m/s", "m/s^2"}
    assert sorted(p.name for p in (out / "time_history").iterdir()) == sorted([*files.values(), "columns.json"])
    # The command line lists every file it wrote.
    for name in ["time_history.csv", "time_history/columns.json", *(f"time_history/{f}" for f in files.values())]:
        assert name in stdout, name


def test_pandas_builds_a_data_frame_from_the_columns(both):
    pd = pytest.importorskip("pandas")
    out, _ = both
    columns = json.loads((out / "time_history" / "columns.json").read_text())["columns"]
    frame = pd.DataFrame({c["name"]: np.load(out / "time_history" / c["file"]) for c in columns})
    csv = pd.read_csv(out / "time_history.csv", comment="#")
    assert list(frame.columns) == list(csv.columns)
    np.testing.assert_allclose(frame.to_numpy(), csv.to_numpy(), rtol=1e-9, atol=0)


def test_npy_alone_writes_no_csv_and_python_writes_the_same_folder(cli, tmp_path):
    done = run_cli(cli, tmp_path / "cli", "npy")
    assert done.returncode == 0, done.stderr
    assert not (tmp_path / "cli" / "time_history.csv").exists()
    case = rn.load_case("wheel_flat_150kmh", set={**SHORT_FLAT, "output.time_history_format": "npy"})
    files = rn.run(case).write(tmp_path / "py")
    assert "time_history.csv" not in files and "time_history/columns.json" in files
    for name in files:
        if name.startswith("time_history/") and name.endswith(".npy"):
            np.testing.assert_array_equal(np.load(tmp_path / "py" / name), np.load(tmp_path / "cli" / name))


def test_a_bad_format_is_an_input_error(cli, tmp_path):
    done = run_cli(cli, tmp_path / "bad", "hdf5")
    assert done.returncode == 2
    assert 'output.time_history_format = "hdf5": must be one of: csv, npy, both' in done.stderr
    assert not (tmp_path / "bad").exists()


def test_an_error_writing_the_time_history_is_the_runs_error(cli, tmp_path):
    """The time history is written on a second thread: its IoError, naming the file, is the run's."""
    # A results folder so deep that summary.json and the other files fit in PATH_MAX (4096 bytes) but
    # the .npy files of a probe with a 180-character name do not.
    probe = "p" * 180
    deep = tmp_path
    while len(str(deep)) < 3900:
        deep = deep / ("d" * min(200, 3950 - len(str(deep))))
    deep.mkdir(parents=True)
    out = deep / "r"
    done = run_cli(cli, out, "npy", f'output.probes=[{{name = "{probe}", type = "rail", x = "0.3 m"}}]')
    assert done.returncode == 4, done.stderr
    assert f"displacement_m-{probe}.npy: cannot write this file" in done.stderr
    assert not out.exists()
    assert [p.name for p in deep.iterdir()] == []  # no staging folder left behind
