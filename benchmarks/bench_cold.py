"""The first run of a multibody variant on an empty cache, against the same command warm.

    .venv/bin/python benchmarks/run.py -k bench_cold        # ~3-6 min on 2 cores

Each command is a fresh process (``python -m brakelab.cli simulate ...``), as a user
types it: *cold* with an empty cache folder (``BRAKELAB_CACHE`` a new folder: sympy
derives the variant, code is generated, numba compiles its kernel), *warm* in the folder
the cold run filled. The target (issue 23): cold within 3x warm (``run.py``'s
``MAX_RATIO_TARGETS``). Both runs must print the same numbers (a cold path that answered
differently would not be the same command).
"""

import os
import subprocess
import sys

import pytest

#: the variants a student tries first: another contact count, the drum without its
#: bushings, the disc brake's multibody model without its lever-cam
COMMANDS = {
    "drum_n_c_4": ["drum-brake-mbs", "--set", "n_c=4"],
    "drum_bushings_off": ["drum-brake-mbs", "--set", "bushings=off"],
    "disc_levercam_off": ["disc-brake-mbs", "--set", "levercam=off"],
}


def _run(cache, args):
    env = {**os.environ, "BRAKELAB_CACHE": str(cache), "MPLBACKEND": "Agg"}
    env.pop("BRAKELAB_RESULTS", None)
    p = subprocess.run(
        [sys.executable, "-m", "brakelab.cli", "simulate", *args],
        env=env,
        capture_output=True,
        text=True,
    )
    assert p.returncode == 0, p.stderr[-2000:]
    return p.stdout


@pytest.fixture(scope="module")
def filled(tmp_path_factory):
    """``filled(command)``: (its cache folder, what its cold run printed), the cold run made
    once per command and only for the commands selected (``-k drum_n_c_4`` fills one)."""
    out = {}

    def fill(name):
        if name not in out:
            d = tmp_path_factory.mktemp(f"cache_{name}")
            out[name] = (d, _run(d, COMMANDS[name]))
        return out[name]

    return fill


@pytest.mark.parametrize("name", list(COMMANDS))
def test_variant_cold(benchmark, name, tmp_path):
    n = iter(range(100))
    benchmark.group = "first run of a multibody variant"

    def cold():
        _run(tmp_path / f"cache{next(n)}", COMMANDS[name])

    benchmark.pedantic(cold, rounds=1, iterations=1)


@pytest.mark.parametrize("name", list(COMMANDS))
def test_variant_warm(benchmark, name, filled):
    cache, printed = filled(name)
    benchmark.group = "first run of a multibody variant"
    out = benchmark.pedantic(_run, (cache, COMMANDS[name]), rounds=2, iterations=1)
    assert out == printed
