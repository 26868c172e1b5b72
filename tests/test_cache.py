"""The derivation cache: a warm ``brakelab reproduce`` runs no derivation body, and the
cache key follows the module's source."""

import importlib
import json
import subprocess
import sys
import textwrap

import pytest

from brakelab import cache

# Run in a fresh process: import every module that has derivations, replace the body
# of every @derivation (the function the wrapper closes over) by a counting one, then
# reproduce everything. Prints the number of body calls per derivation as JSON.
_COUNTING_RUN = textwrap.dedent("""
    import functools, json, sys
    import brakelab.report.build as B
    from brakelab import cache
    from brakelab.report.registry import registered
    registered()                                   # imports every claim module
    import brakelab.symbolic.car, brakelab.symbolic.closed_form  # noqa: E401,F401
    import brakelab.symbolic.drum_brake, brakelab.symbolic.disc_brake  # noqa: E401,F401
    calls = {}
    for w in cache.REGISTRY:
        cell = w.__closure__[w.__code__.co_freevars.index("func")]
        body = cell.cell_contents
        name = f"{body.__module__}.{body.__qualname__}"
        calls[name] = 0
        def counting(*a, _body=body, _name=name, **k):
            calls[_name] += 1
            return _body(*a, **k)
        cell.cell_contents = functools.wraps(body)(counting)
    from pathlib import Path
    out = Path(sys.argv[1]); out.mkdir(parents=True, exist_ok=True)
    B.write_report(out, only=(sys.argv[2] or None), log=lambda m: None)
    print(json.dumps(calls))
""")


def _counted_reproduction(out, cache_dir, only="", shipped=True):
    env = {"BRAKELAB_CACHE": str(cache_dir), "MPLBACKEND": "Agg", "PATH": "/usr/bin:/bin"}
    if not shipped:
        env["BRAKELAB_SHIPPED"] = "off"  # ignore brakelab/generated: derive as before
    p = subprocess.run(
        [sys.executable, "-c", _COUNTING_RUN, str(out), only],
        capture_output=True,
        text=True,
        env=env,
        timeout=900,
    )
    assert p.returncode == 0, p.stderr[-3000:]
    return json.loads(p.stdout.strip().splitlines()[-1])


@pytest.mark.full  # derives paper A's model in a fresh cache (minutes on 2 cores), for its
#                    partner below, which reads the whole reproduction (full run only too)
def test_counting_sees_a_cold_derivation(tmp_path):
    # with an empty cache and the shipped code ignored, paper A's claims derive its model:
    # the counting works, so the zeros below (shipped code, warm cache) mean something
    cold = _counted_reproduction(
        tmp_path / "cold", tmp_path / "cache", only="A.text", shipped=False
    )
    assert cold["brakelab.symbolic.car.state_model"] >= 1, cold
    assert cold["brakelab.symbolic.car.lagrange_equations"] == 1, cold  # memoised after
    assert any((tmp_path / "cache").glob("brakelab.symbolic.car.state_model.*.pkl"))


@pytest.mark.full  # the same cold run with the shipped generated code (issue 23)
def test_shipped_code_spares_a_fresh_install_the_derivation(tmp_path):
    # a fresh install has an empty cache but the committed code in brakelab/generated:
    # paper A's claims then run no derivation body at all
    cold = _counted_reproduction(tmp_path / "cold", tmp_path / "cache", only="A.text")
    assert "brakelab.symbolic.car.state_model" in cold, cold
    assert {k: v for k, v in cold.items() if v} == {}, "a fresh install re-derived"


@pytest.mark.slow
def test_warm_reproduce_runs_no_derivation(tmp_path, reproduction):
    # the session's reproduction (tests/conftest.py) filled the session cache; a second,
    # counted, full reproduction with that cache runs no derivation body at all
    import os

    warm = _counted_reproduction(tmp_path / "warm", os.environ["BRAKELAB_CACHE"])
    assert {
        "brakelab.symbolic.car.state_model",
        "brakelab.symbolic.drum_brake.derive",
        "brakelab.symbolic.disc_brake.derive",
    } <= set(warm), warm
    assert {k: v for k, v in warm.items() if v} == {}, "a warm run re-derived"


def _module(tmp_path, body_comment):
    (tmp_path / "cachedmod_probe.py").write_text(
        textwrap.dedent(f"""
        # {body_comment}
        from brakelab.cache import derivation
        CALLS = []

        @derivation
        def square(x):
            CALLS.append(x)
            return x * x

        @derivation
        def power(x, n=2):
            CALLS.append((x, n))
            return x ** n
    """)
    )
    sys.modules.pop("cachedmod_probe", None)
    importlib.invalidate_caches()
    return importlib.import_module("cachedmod_probe")


def test_cache_key_follows_the_source(tmp_path, monkeypatch):
    monkeypatch.setenv("BRAKELAB_CACHE", str(tmp_path / "c"))
    monkeypatch.syspath_prepend(str(tmp_path))
    m = _module(tmp_path, "version 1")
    assert m.square(3) == 9 and m.CALLS == [3]
    p1 = cache.cache_path(m.square.__wrapped__, 3)
    assert p1.is_file()
    m = _module(tmp_path, "version 1")  # same source, new process state: disk hit
    assert m.square(3) == 9 and m.CALLS == []
    m = _module(tmp_path, "version 2")  # the module's source changed: new key
    p2 = cache.cache_path(m.square.__wrapped__, 3)
    assert p2 != p1 and not p2.is_file()
    assert m.square(3) == 9 and m.CALLS == [3]  # derived again
    assert p2.is_file()
    assert cache.cache_path(m.square.__wrapped__, 4) != p2  # and the arguments count


def test_one_key_however_the_call_is_spelt(tmp_path, monkeypatch):
    # power(3), power(3, 2) and power(3, n=2) are one derivation: derived once, one file
    monkeypatch.setenv("BRAKELAB_CACHE", str(tmp_path / "c"))
    monkeypatch.syspath_prepend(str(tmp_path))
    m = _module(tmp_path, "spelling")
    assert m.power(3) == m.power(3, 2) == m.power(3, n=2) == 9
    assert m.CALLS == [(3, 2)]
    assert len(list((tmp_path / "c").glob("cachedmod_probe.power.*.pkl"))) == 1
    m = _module(tmp_path, "spelling")  # a new process state: the disk entry
    assert m.power(x=3, n=2) == 9 and m.CALLS == []
    assert m.power(3, 3) == 27 and m.CALLS == [(3, 3)]  # another argument, another key


def test_cache_off_and_corrupt_entry(tmp_path, monkeypatch):
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.setenv("BRAKELAB_CACHE", "off")
    m = _module(tmp_path, "off")
    assert cache.cache_path(m.square.__wrapped__, 2) is None
    assert m.square(2) == 4 and m.square(2) == 4 and m.CALLS == [2]  # memoised in memory
    monkeypatch.setenv("BRAKELAB_CACHE", str(tmp_path / "c2"))
    m = _module(tmp_path, "corrupt")
    path = cache.cache_path(m.square.__wrapped__, 5)
    path.parent.mkdir(parents=True)
    path.write_bytes(b"not a pickle")
    assert m.square(5) == 25 and m.CALLS == [5]  # derived again, entry rewritten
    m = _module(tmp_path, "corrupt")
    assert m.square(5) == 25 and m.CALLS == []
