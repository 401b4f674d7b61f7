# SPDX-License-Identifier: GPL-3.0-or-later
"""Shared fixtures of the railnoise Python tests.

Run from the repository root with the built package on the path:

    PYTHONPATH=build/python MPLBACKEND=Agg /usr/bin/python3 -m pytest -q -p no:cacheprovider python/tests

The wheel-flat case is shortened (0.6 m of travel around the flat, valid to 3 kHz) so that one run
takes about a second; the session-scoped `flat_run` is shared by the tests that only read a result.
"""
import math
import os
import shutil
from pathlib import Path

import pytest

import railnoise as rn

# The wheel-flat case around its first impact only: the flat strikes at x = 0 (flat_reference_x),
# so 0.6 m from -0.3 m holds the impact, the rebound and the ring-down.
SHORT_FLAT = {"run.travel_distance": "0.6 m", "run.start_position": "-0.3 m", "run.max_frequency": "3 kHz"}

# The ISO 3095 pass-by receiver (7.5 m from the track centre, 1.2 m above the rail head).
ISO_RECEIVER = "iso3095_7.5m_1.2m"


@pytest.fixture(scope="session")
def repo_root():
    """The repository root, from this file's path (python/tests/conftest.py)."""
    root = Path(__file__).resolve().parents[2]
    assert (root / "cases" / "wheel_flat_150kmh.toml").is_file(), root
    return root


@pytest.fixture(scope="session")
def cli(repo_root):
    """The `railnoise` command line program of the build the package comes from."""
    candidates = []
    if os.environ.get("RAILNOISE_CLI"):
        candidates.append(Path(os.environ["RAILNOISE_CLI"]))
    # build/python/railnoise/__init__.py -> build/railnoise
    candidates.append(Path(rn.__file__).resolve().parents[2] / "railnoise")
    candidates.append(repo_root / "build" / "railnoise")
    for c in candidates:
        if c.is_file() and os.access(c, os.X_OK):
            return c
    found = shutil.which("railnoise")
    if found:
        return Path(found)
    pytest.skip(f"no railnoise program found (tried {', '.join(map(str, candidates))}; set RAILNOISE_CLI)")


@pytest.fixture(scope="session")
def short_flat():
    """The overrides that shorten the wheel-flat case (a fresh dict per use)."""
    return dict(SHORT_FLAT)


@pytest.fixture
def flat_case():
    """A fresh, shortened wheel-flat Case (tests may change it)."""
    return rn.load_case("wheel_flat_150kmh", set=SHORT_FLAT)


@pytest.fixture(scope="session")
def flat_run():
    """One shortened wheel-flat run, shared: tests must only read it."""
    return rn.run(rn.load_case("wheel_flat_150kmh", set=SHORT_FLAT))


URBAN_FREQUENCY = {"run.domain": "frequency", "run.speeds": []}


@pytest.fixture
def urban_frequency_case():
    """The urban rolling-noise case as one frequency-domain run at its run.speed (160 km/h)."""
    return rn.load_case("urban_rolling_noise", set=URBAN_FREQUENCY)


@pytest.fixture(scope="session")
def urban_frequency_run():
    """One frequency-domain run of the urban case, shared: tests must only read it."""
    return rn.run(rn.load_case("urban_rolling_noise", set=URBAN_FREQUENCY))


# summary.json numbers that are not results (they depend on the machine's load)
NOT_COMPARED = {"wall_time_s"}


def compare(a, b, path="summary", rel=1e-9):
    """Asserts a == b recursively: the same keys, list lengths and strings; numbers within rel."""
    if isinstance(a, dict):
        assert isinstance(b, dict), path
        assert sorted(a) == sorted(b), f"{path}: keys {sorted(set(a) ^ set(b))} differ"
        for k in a:
            if k not in NOT_COMPARED:
                compare(a[k], b[k], f"{path}.{k}", rel)
    elif isinstance(a, list):
        assert isinstance(b, list) and len(a) == len(b), f"{path}: lengths differ"
        for i, (x, y) in enumerate(zip(a, b)):
            compare(x, y, f"{path}[{i}]", rel)
    elif isinstance(a, bool) or a is None or isinstance(a, str):
        assert a == b, f"{path}: {a!r} != {b!r}"
    elif isinstance(a, (int, float)):
        assert isinstance(b, (int, float)) and not isinstance(b, bool), f"{path}: {a!r} vs {b!r}"
        assert math.isclose(a, b, rel_tol=rel, abs_tol=0.0) or a == b, f"{path}: {a!r} != {b!r}"
    else:
        raise AssertionError(f"{path}: unexpected JSON type {type(a).__name__}")
