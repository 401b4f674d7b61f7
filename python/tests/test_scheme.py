# SPDX-License-Identifier: GPL-3.0-or-later
"""run.scheme = "auto": the model says which scheme it chose and why."""
import os

import railnoise as rn

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def test_auto_picks_central_difference_on_a_fine_mesh_and_says_why():
    case = rn.load_case("wheel_flat_150kmh", set={"run.travel_distance": "0.05 m", "sound.enabled": "false"})
    model = rn.build(case)
    assert model.scheme == "central_difference"
    assert model.scheme_choice.startswith("central_difference: 12.")
    assert "elements per bending wavelength at max_frequency 10000 Hz" in model.scheme_choice


def test_auto_keeps_newmark_on_the_coarse_benchmark_mesh():
    case = rn.load_case(os.path.join(ROOT, "bench", "cases", "reference_flat.toml"),
                        set={"run.travel_distance": "0.05 m"})
    model = rn.build(case)
    assert model.scheme == "newmark"
    assert "2.5 elements per bending wavelength" in model.scheme_choice


def test_an_explicit_scheme_is_taken_as_given():
    model = rn.build(rn.load_case("wheel_flat_150kmh", set={"run.travel_distance": "0.05 m", "run.scheme": "newmark"}))
    assert model.scheme == "newmark" and model.scheme_choice == ""
