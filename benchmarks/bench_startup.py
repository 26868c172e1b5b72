"""Start-up: ``brakelab simulate drum-brake --json`` as a whole process, against the
process that only imports numpy, scipy.integrate and matplotlib.pyplot (the peer: what
any such tool pays before it computes anything).

    .venv/bin/python benchmarks/run.py -k bench_startup

Both run with a filled cache folder (the generated code written by a first run), as a
user's second command does. The target (issue 14): brakelab <= 1.5 x the peer.
"""

import os
import subprocess
import sys

import pytest

IMPORTS = "import numpy, scipy.integrate, matplotlib.pyplot"


def _env(cache):
    env = {**os.environ, "BRAKELAB_CACHE": str(cache), "MPLBACKEND": "Agg"}
    env.pop("BRAKELAB_RESULTS", None)
    return env


def _run(cmd, env):
    p = subprocess.run(cmd, env=env, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr[-2000:]
    return p


@pytest.fixture(scope="module")
def cache(tmp_path_factory):
    d = tmp_path_factory.mktemp("cache")
    _run([sys.executable, "-m", "brakelab.cli", "simulate", "drum-brake", "--json"], _env(d))
    return d


def test_startup_brakelab(benchmark, cache):
    benchmark.group = "peers: start-up"
    cmd = [sys.executable, "-m", "brakelab.cli", "simulate", "drum-brake", "--json"]
    p = benchmark.pedantic(_run, (cmd, _env(cache)), rounds=5, iterations=1)
    assert '"braking_time"' in p.stdout


def test_startup_imports(benchmark, cache):
    benchmark.group = "peers: start-up"
    benchmark.pedantic(_run, ([sys.executable, "-c", IMPORTS], _env(cache)), rounds=5, iterations=1)
