# SPDX-License-Identifier: GPL-3.0-or-later
"""The examples in examples/python run, save their PNG and print their table."""
import os
import re
import subprocess
import sys

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def run_example(repo_root, name, *args, timeout=120):
    env = dict(os.environ, MPLBACKEND="Agg")
    done = subprocess.run([sys.executable, str(repo_root / "examples" / "python" / name), *map(str, args)],
                          cwd=repo_root, env=env, capture_output=True, text=True, timeout=timeout)
    assert done.returncode == 0, f"{name} failed:\n{done.stdout}\n{done.stderr}"
    return done.stdout


def assert_png(path):
    assert path.is_file(), path
    data = path.read_bytes()
    assert data.startswith(PNG_MAGIC), path
    assert len(data) > 20_000, f"{path}: {len(data)} bytes, too small for a plot"
    width, height = int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")
    assert width > 400 and height > 300, (width, height)


def table_rows(stdout, first_column):
    """The table's data rows: lines that start with a number, split on whitespace."""
    rows = [line.split() for line in stdout.splitlines() if re.match(r"^\s*\d", line)]
    header = [line.split() for line in stdout.splitlines() if line.split()[:1] == [first_column]]
    assert len(header) == 1, stdout
    return header[0], rows


def test_flat_length_study(repo_root, tmp_path):
    out = tmp_path / "flat"
    stdout = run_example(repo_root, "flat_length_study.py", out)
    assert_png(out / "flat_length_study.png")
    header, rows = table_rows(stdout, "flat_mm")
    assert header[:3] == ["flat_mm", "peak_kN", "min_kN"]
    assert [r[0] for r in rows] == ["20", "30", "40", "50"]
    assert all(len(r) == len(header) for r in rows)
    peaks = [float(r[1]) for r in rows]
    assert peaks == sorted(peaks) and peaks[0] > 98.1          # longer flat, harder impact
    la = [float(r[header.index("LAeq_efficiency")]) for r in rows]
    assert la == sorted(la)
    assert f"saved {out / 'flat_length_study.png'}" in stdout


def test_speed_study(repo_root, tmp_path):
    out = tmp_path / "speed"
    stdout = run_example(repo_root, "speed_study.py", out)
    assert_png(out / "speed_study.png")
    header, rows = table_rows(stdout, "speed_km_h")
    assert header[0] == "speed_km_h" and "LAeq_efficiency" in header
    assert [r[0] for r in rows] == ["120", "140", "160", "200"]
    levels = [float(r[header.index("LAeq_efficiency")]) for r in rows]
    assert levels == sorted(levels) and all(60 < v < 130 for v in levels)
    fits = re.findall(r"fit \((\w+)\): L = ([\d.]+) \+ ([\d.]+) V", stdout)
    assert {m for m, _, _ in fits} >= {"efficiency"}
    for _, a, b in fits:
        assert 50 < float(a) < 110 and 0.01 < float(b) < 0.3


def test_examples_have_a_docstring_and_a_main_guard(repo_root):
    for name in ("flat_length_study.py", "speed_study.py", "plot_sweep.py"):
        text = (repo_root / "examples" / "python" / name).read_text(encoding="utf-8")
        assert 'if __name__ == "__main__":' in text, name
        assert re.search(r'^(#.*\n)*"""', text), f"{name}: no module docstring"
        assert "PYTHONPATH=build/python" in text, f"{name}: the docstring says how to run it"


def test_speed_study_time_domain(repo_root, tmp_path):
    # the slowest test of the suite (four time-domain runs of a car on 4 wheelsets, ~12 s)
    out = tmp_path / "speed_time"
    stdout = run_example(repo_root, "speed_study.py", out, "--time", timeout=300)
    assert_png(out / "speed_study.png")
    header, rows = table_rows(stdout, "speed_km_h")
    assert header[-1] == "peak_kN_wheel1"
    assert [r[0] for r in rows] == ["120", "140", "160", "200"]
    assert all(float(r[-1]) > 56.7 for r in rows)              # above the static wheel load (56.7 kN)


def test_plot_sweep(repo_root, tmp_path):
    # A two-point sweep of the shortened flat case through rn.sweep, then the plot of its table.
    study = tmp_path / "study.toml"
    study.write_text(f'''case = "{repo_root / 'cases' / 'wheel_flat_150kmh.toml'}"
[set]
"run.travel_distance" = "0.6 m"
"run.start_position" = "-0.3 m"
"run.max_frequency" = "3 kHz"
[[vary]]
key = "vehicle.flats[0].length"
values = ["20 mm", "40 mm", "60 mm"]
[[fit]]
parameter = "vehicle.flats[0].length"
unit = "mm"
''')
    import railnoise as rn
    s = rn.sweep(study, directory=tmp_path / "s", jobs=2)
    assert not s.failed
    stdout = run_example(repo_root, "plot_sweep.py", tmp_path / "s")
    assert_png(tmp_path / "s" / "sweep_plot.png")
    header, rows = table_rows(stdout, "point")
    assert header[1] == "vehicle.flats[0].length[m]"
    assert [r[1] for r in rows] == ["0.02", "0.04", "0.06"]
    assert "y1 = LAeq_dBA[iso3095_7.5m_1.2m/efficiency]" in stdout
    levels = [float(r[2]) for r in rows]
    assert levels == sorted(levels)  # longer flat, louder
