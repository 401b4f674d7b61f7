# SPDX-License-Identifier: GPL-3.0-or-later
"""rn.analyze on WAV and CSV records of known level."""
import math
import wave

import numpy as np
import pytest

import railnoise as rn

FS = 48_000
P_REF = 20e-6


def write_wav(path, channels, fs=FS):
    """16-bit PCM WAV of the given channels (each a float array in full-scale units, |x| < 1)."""
    data = np.stack([np.round(np.asarray(c) * 32768).astype("<i2") for c in channels], axis=1)
    with wave.open(str(path), "wb") as w:
        w.setnchannels(len(channels))
        w.setsampwidth(2)
        w.setframerate(fs)
        w.writeframes(data.tobytes())


def sine(f_Hz, amplitude, fs=FS, duration_s=1.0):
    t = np.arange(int(round(fs * duration_s))) / fs
    return amplitude * np.sin(2 * np.pi * f_Hz * t)


def level(amplitude, reference):
    """Leq of a sine of this amplitude."""
    return 20 * math.log10(amplitude / math.sqrt(2) / reference)


@pytest.fixture(scope="module")
def tone_wav(tmp_path_factory):
    """1 s of a 1 kHz sine at half full scale (16384 counts); with calibration 2 Pa per full
    scale, an amplitude of 1 Pa."""
    path = tmp_path_factory.mktemp("wav") / "tone_1kHz.wav"
    write_wav(path, [sine(1000.0, 0.5)])
    return path


def test_the_wav_file_is_what_it_should_be(tone_wav):
    with wave.open(str(tone_wav), "rb") as w:
        assert (w.getnchannels(), w.getsampwidth(), w.getframerate(), w.getnframes()) == (1, 2, FS, FS)
        samples = np.frombuffer(w.readframes(FS), dtype="<i2")
    assert samples.max() == 16384 and samples.min() == -16384


@pytest.mark.parametrize("weighting", ["Z", "A"])
def test_leq_of_a_1kHz_sine(tone_wav, weighting):
    a = rn.analyze(tone_wav, weighting=weighting, calibration=2.0)
    s = a.summary
    assert s["input"]["format"].startswith("WAV, 16-bit")
    assert s["input"]["samples"] == FS
    assert s["input"]["sampling_rate_Hz"] == FS
    assert s["input"]["duration_s"] == pytest.approx(1.0)
    (name,) = s["levels"]
    ch = s["levels"][name]
    assert ch["quantity"] == "pressure" and ch["unit"] == "Pa" and ch["reference"] == P_REF
    expected = level(1.0, P_REF)                       # 90.97 dB
    assert ch["rms"] == pytest.approx(1 / math.sqrt(2), rel=1e-3)
    assert ch["Leq_dB"] == pytest.approx(expected, abs=0.1)
    # A-weighting is 0 dB at 1 kHz
    assert ch["L_Aeq_dB"] == pytest.approx(expected, abs=0.1)
    assert ch["LFmax_dB"] == pytest.approx(expected, abs=0.1)   # steady tone: Fast max = Leq
    if weighting == "A":
        assert ch["Leq_dB"] == pytest.approx(ch["L_Aeq_dB"], abs=1e-9)


def test_calibration_scales_the_level(tone_wav):
    one = rn.analyze(tone_wav).summary["levels"]
    two = rn.analyze(tone_wav, calibration=2.0).summary["levels"]
    (name,) = one
    assert two[name]["Leq_dB"] - one[name]["Leq_dB"] == pytest.approx(20 * math.log10(2), abs=1e-6)
    assert one[name]["Leq_dB"] == pytest.approx(level(0.5, P_REF), abs=0.1)


def test_a_weighting_at_100_Hz_is_minus_19_dB(tmp_path):
    path = tmp_path / "tone_100Hz.wav"
    write_wav(path, [sine(100.0, 0.25)])
    ch = rn.analyze(path, weighting="A").summary["levels"]["ch1"]
    assert ch["Leq_dB"] == pytest.approx(level(0.25, P_REF) - 19.1, abs=0.3)
    assert ch["L_Aeq_dB"] == pytest.approx(ch["Leq_dB"], abs=1e-9)
    z = rn.analyze(path, weighting="Z").summary["levels"]["ch1"]
    assert z["Leq_dB"] == pytest.approx(level(0.25, P_REF), abs=0.1)


def test_the_1kHz_band_holds_the_tone(tone_wav):
    bands = rn.analyze(tone_wav, calibration=2.0).bands
    i = bands["bands_Hz"].index(1000.0)
    (name,) = bands["signals"]
    levels = bands["signals"][name]
    assert len(levels) == len(bands["bands_Hz"])
    assert levels[i] == pytest.approx(level(1.0, P_REF), abs=0.2)
    others = [v for j, v in enumerate(levels) if j != i and v is not None and math.isfinite(v)]
    assert max(others) < levels[i] - 20


def test_two_channels_and_a_column_choice(tmp_path):
    path = tmp_path / "stereo.wav"
    write_wav(path, [sine(1000.0, 0.5), sine(1000.0, 0.05)])
    levels = rn.analyze(path).summary["levels"]
    assert set(levels) == {"ch1", "ch2"}
    assert levels["ch1"]["Leq_dB"] - levels["ch2"]["Leq_dB"] == pytest.approx(20.0, abs=0.05)
    only = rn.analyze(path, columns=["ch2"]).summary["levels"]
    assert set(only) == {"ch2"}
    assert only["ch2"]["Leq_dB"] == pytest.approx(levels["ch2"]["Leq_dB"], abs=1e-9)


@pytest.fixture(scope="module")
def record_csv(tmp_path_factory):
    """A CSV record: 1 s at 10 kHz of a 0.2 Pa, 1 kHz pressure and a 1 mm/s, 500 Hz velocity."""
    path = tmp_path_factory.mktemp("csv") / "record.csv"
    fs = 10_000
    t = np.arange(fs) / fs
    p = 0.2 * np.sin(2 * np.pi * 1000 * t)
    v = 1e-3 * np.sin(2 * np.pi * 500 * t)
    with open(path, "w", encoding="utf-8") as f:
        f.write("t_s,pressure_Pa,velocity_m_per_s,comment_col\n")
        for row in zip(t, p, v):
            f.write(f"{row[0]:.6f},{row[1]:.9e},{row[2]:.9e},1\n")
    return path


def test_csv_levels(record_csv):
    a = rn.analyze(record_csv)
    s = a.summary
    assert s["input"]["format"] == "CSV"
    assert s["input"]["time_column"] == "t_s"
    assert s["input"]["sampling_rate_Hz"] == pytest.approx(10_000, rel=1e-6)
    levels = s["levels"]
    assert set(levels) == {"pressure_Pa", "velocity_m_per_s"}        # the quantity of comment_col is unknown
    assert any("comment_col" in n for n in a.notes)
    p, v = levels["pressure_Pa"], levels["velocity_m_per_s"]
    assert p["quantity"] == "pressure" and v["quantity"] == "velocity"
    assert p["Leq_dB"] == pytest.approx(level(0.2, P_REF), abs=0.05)
    assert p["L_Aeq_dB"] == pytest.approx(level(0.2, P_REF), abs=0.1)
    assert v["reference"] == 1e-9
    assert v["Leq_dB"] == pytest.approx(level(1e-3, 1e-9), abs=0.05)
    assert v["rms"] == pytest.approx(1e-3 / math.sqrt(2), rel=1e-4)


def test_analysis_write_and_repr(record_csv, tmp_path):
    a = rn.analyze(record_csv, weighting="A", lowpass="2 kHz")
    files = a.write(str(tmp_path / "an"))
    assert {"bands.csv", "levels.csv", "summary.json", "lowpass.csv"} <= set(files)
    assert sorted(files) == sorted(p.name for p in (tmp_path / "an").iterdir())
    text = repr(a)
    assert text.startswith("<railnoise.Analysis") and "record.csv" in text and "pressure_Pa" in text


def test_bad_weighting_is_an_input_error(tone_wav):
    with pytest.raises(rn.InputError) as info:
        rn.analyze(tone_wav, weighting="B")
    (d,) = info.value.diagnostics
    assert d.key == "weighting"
    assert d.value == "B"
    assert "A, C or Z" in d.rule


@pytest.mark.parametrize("option,value,key", [("bands", "fifth-octave", "bands"), ("method", "wavelet", "method"),
                                              ("lowpass", "2 kg", "lowpass"), ("quantity", "heat", "quantity")])
def test_bad_options_name_the_option(tone_wav, option, value, key):
    with pytest.raises(rn.InputError) as info:
        rn.analyze(tone_wav, **{option: value})
    assert [d.key for d in info.value.diagnostics] == [key]


def test_missing_file_is_an_input_error(tmp_path):
    with pytest.raises(rn.InputError, match="no such file"):
        rn.analyze(tmp_path / "missing.wav")


def test_calibration_and_column_errors_name_the_python_keyword(tone_wav):
    with pytest.raises(rn.InputError) as info:
        rn.analyze(tone_wav, calibration=-1.0)
    assert [d.key for d in info.value.diagnostics] == ["calibration"]
    with pytest.raises(rn.InputError) as info:
        rn.analyze(tone_wav, columns=["ch9"])
    assert [d.key for d in info.value.diagnostics] == ["columns"]


def test_a_single_column_name_as_a_string(tone_wav):
    levels = rn.analyze(tone_wav, columns="ch1").summary["levels"]
    assert set(levels) == {"ch1"}
