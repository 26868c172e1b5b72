"""Benchmarks of the symbolic derivations and the code generation, cold and cached.

    .venv/bin/python benchmarks/run.py -k bench_codegen

*cold*: ``BRAKELAB_CACHE=off`` and every in-memory cache cleared: sympy derives the
equations and lambdify generates the functions. *cached*: a fresh temporary cache
folder filled once, then every in-memory cache cleared before each round: the
derivations are read from disk (pickle) and only the code generation runs.
"""

import functools

import pytest

from brakelab.numeric import car as C
from brakelab.numeric import disc_brake as DB
from brakelab.numeric import drum_brake as D
from brakelab.symbolic import car as SC
from brakelab.symbolic import disc_brake as SDB
from brakelab.symbolic import drum_brake as SD


def _clear_all():
    """Forget every in-memory derivation and generated function (the disk cache stays)."""
    for mod in (SC, SD, SDB, C, D, DB):
        for obj in vars(mod).values():
            if callable(obj) and hasattr(obj, "cache_clear"):
                obj.cache_clear()
    functools  # noqa: B018 - (functools.cache objects also have cache_clear)


def car_all():
    for s in ("standard", "steady", "compressible"):
        C.generated(s)


def drum_all():
    D._generated()
    D._fused()


def disc_all():
    DB._generated()
    DB._fused()


def car_derive_only():
    for s in ("standard", "steady", "compressible"):
        SC.state_model(s)


MODELS = {"car": car_all, "drum": drum_all, "disc": disc_all}


@pytest.fixture
def cold(monkeypatch):
    monkeypatch.setenv("BRAKELAB_CACHE", "off")
    yield
    _clear_all()


@pytest.fixture
def cached(monkeypatch, tmp_path):
    monkeypatch.setenv("BRAKELAB_CACHE", str(tmp_path / "cache"))
    _clear_all()
    for f in MODELS.values():  # fill the disk cache once
        f()
    yield
    _clear_all()


def _rounds(fn, rounds):
    def once():
        _clear_all()
        fn()

    return once, rounds


@pytest.mark.parametrize("model", ["car", "drum", "disc"])
def test_derive_and_codegen_cold(benchmark, cold, model):
    once, rounds = _rounds(MODELS[model], 2)
    benchmark.pedantic(once, rounds=rounds, iterations=1)


@pytest.mark.parametrize("model", ["car", "drum", "disc"])
def test_derive_and_codegen_cached(benchmark, cached, model):
    once, rounds = _rounds(MODELS[model], 3)
    benchmark.pedantic(once, rounds=rounds, iterations=1)


def test_car_derivation_only_cold(benchmark, cold):
    once, rounds = _rounds(car_derive_only, 2)
    benchmark.pedantic(once, rounds=rounds, iterations=1)


def test_car_derivation_only_cached(benchmark, cached):
    once, rounds = _rounds(car_derive_only, 5)
    benchmark.pedantic(once, rounds=rounds, iterations=1)


def test_drum_derivation_only_cold(benchmark, cold):
    once, rounds = _rounds(SD.derive, 2)
    benchmark.pedantic(once, rounds=rounds, iterations=1)


def test_drum_derivation_only_cached(benchmark, cached):
    once, rounds = _rounds(SD.derive, 5)
    benchmark.pedantic(once, rounds=rounds, iterations=1)
