"""The report's heavy results, computed side by side before its claims run.

Most of a cold ``brakelab reproduce`` is spent in a few results that the claims only
read and that do not depend on each other (:data:`HEAVY`). Each is kept in the results
cache (:func:`brakelab.cache.results`). Before the claims run one after another,
:func:`missing` lists those that a claim still to be run (no kept result,
:mod:`brakelab.report.claim_cache`) will read and that the results cache lacks, and
:func:`compute` runs them in worker processes (spawned, at most ``jobs``), each storing
its entry; the claims then load them as they would any kept result.

Nothing starts when the results cache is off (``BRAKELAB_CACHE=off`` or
``BRAKELAB_RESULTS=off``: a worker's result could not reach the claims), with
``jobs == 1``, or when fewer than two are missing (one worker while this process waits
gains nothing: the claim computes it here, as before). A warm run only looks at files.
A worker that fails costs only time: the claim computes the result itself and, if it
fails again, is reported as failed as it always was.
"""

from __future__ import annotations

import importlib
import warnings
from concurrent.futures import ProcessPoolExecutor, as_completed

#: (heavy result, the claim module that reads it): independent results, each called
#: without arguments and decorated with :func:`brakelab.cache.results`, that dominate a
#: cold reproduce (2-core machine, fresh cache)
HEAVY = (
    # ~70 s: sympy derivation of 5 model variants, numba compile, ~100 simulations
    ("brakelab.numeric.drum_brake_mbs.evidence", "brakelab.report.claims.paper_B_dynamic"),
    # ~60 s: derivations and ~44 Radau runs
    ("brakelab.numeric.disc_brake_mbs.evidence", "brakelab.report.claims.paper_B_dynamic"),
)

#: what the last :func:`compute` of this process did: {qualified name: "stored" or the
#: reason it was not} (the tests and benchmarks read it)
LAST: dict[str, str] = {}


def resolve(name: str):
    """The function of the qualified name ``name`` (``package.module.function``)."""
    module, _, attr = name.rpartition(".")
    return getattr(importlib.import_module(module), attr)


def missing(readers: set[str]) -> list[str]:
    """The heavy results that a claim module in ``readers`` reads and that the results
    cache lacks (none when it is off); computes nothing."""
    from brakelab.cache import results_enabled

    if not results_enabled():
        return []
    out = []
    for name, reader in HEAVY:
        if reader in readers and name not in out and not resolve(name).cached():
            out.append(name)
    return out


def _start_worker(filters) -> None:
    """Pool initializer: the caller's warning filters (the CLI hides numeric warnings),
    no progress bar of the worker's own."""
    from brakelab import progress

    progress.configure(False)
    if filters is not None:
        warnings.filters[:] = filters


def _compute_one(name: str) -> bool:
    """In a worker: compute ``name``'s result (stored by its decorator); was it stored?"""
    f = resolve(name)
    f()
    return f.cached()


def _picklable_filters():
    import pickle

    filters = list(warnings.filters)
    try:
        pickle.dumps(filters)
    except Exception:  # noqa: BLE001 - a filter of a class defined in __main__
        return None
    return filters


def compute(names: list[str], jobs: int, show: bool | None = None) -> dict[str, str]:
    """Compute the results ``names`` in at most ``jobs`` spawned worker processes, each
    storing into the results cache; ``{name: "stored" or why not}``. Never raises
    (a name that failed is computed by the claim that reads it)."""
    from brakelab import progress

    LAST.clear()
    workers = min(jobs, len(names))
    if workers < 2 or len(names) < 2:
        return {}
    import multiprocessing

    status = {n: "not run" for n in names}
    with progress.bar(len(names), f"computing {len(names)} heavy results in {workers} "
                      "processes", unit="result", show=show) as b:
        pool = None
        try:
            pool = ProcessPoolExecutor(max_workers=workers,
                                       mp_context=multiprocessing.get_context("spawn"),
                                       initializer=_start_worker,
                                       initargs=(_picklable_filters(),))
            futures = {pool.submit(_compute_one, n): n for n in names}
            for fut in as_completed(futures):
                n = futures[fut]
                try:
                    status[n] = "stored" if fut.result() else "computed, not stored"
                except Exception as e:  # noqa: BLE001 - the claim computes it instead
                    status[n] = f"{type(e).__name__}: {e}"
                b.set_postfix_str(n.rsplit(".", 2)[-2], refresh=False)
                b.update()
        except Exception as e:  # noqa: BLE001 - no pool (spawn refused): run as before
            for n, s in status.items():
                if s == "not run":
                    status[n] = f"{type(e).__name__}: {e}"
        finally:
            if pool is not None:
                pool.shutdown(wait=True, cancel_futures=True)
    LAST.update(status)
    return status
