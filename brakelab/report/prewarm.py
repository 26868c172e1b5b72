"""The report's heavy results, computed side by side while its other claims run.

Most of a cold ``brakelab reproduce`` is spent in a few results that the claims only
read and that do not depend on each other (:data:`HEAVY`). Each is kept in the results
cache (:func:`brakelab.cache.results`). Before the claims run one after another,
:func:`missing` lists those that a claim still to be run (no kept result,
:mod:`brakelab.report.claim_cache`) will read and that the results cache lacks, and
:func:`start` has them computed in worker processes (spawned, at most ``jobs``), each
storing its entry. Meanwhile this process runs the claims that read none of them; then
it computes the results no worker has started yet and waits for the workers
(:meth:`Batch.wait`) before the first claim that reads one, which then loads it as it
would any kept result. The rows are the same as with ``jobs == 1``.

Nothing starts when the results cache is off (``BRAKELAB_CACHE=off`` or
``BRAKELAB_RESULTS=off``: a worker's result could not reach the claims), with
``jobs == 1``, or when fewer than two are missing (rare: an edit of the numeric code
invalidates them all; the claim computes it here, as before). A warm run only looks at
files. A worker that fails costs only time: the claim computes the result itself and,
if it fails again, is reported as failed as it always was.
"""

from __future__ import annotations

import importlib
import warnings
from concurrent.futures import ProcessPoolExecutor, as_completed

from brakelab import progress
from brakelab.cache import results_enabled

#: (heavy result, the claim module or claim function that reads it; :func:`reader_of`):
#: independent results, each decorated
#: with :func:`brakelab.cache.results` and called without arguments (``module.function``)
#: or with one string (``module.function(ARG)``), that dominate a cold reproduce. Listed
#: longest first, so that the workers take the long ones at once and what is left at the
#: end is short; this process takes what no worker has started once its own claims are
#: run (:meth:`Batch.wait`). The CPU seconds beside each: a cold run on 2 cores.
_DISC_READERS = ("paper_B_fig12", "paper_B_disc")
HEAVY = (
    # the 45K's runs of its claims and ablation (~29 s; Radau: its pins are stiff)
    *(
        ("brakelab.reproduction.disc_mbs_evidence.runs_evidence", f"brakelab.report.claims.{m}")
        for m in _DISC_READERS
    ),
    # the TKT-300's 5 variants compiled, ~100 simulations (~27 s)
    *(
        ("brakelab.reproduction.drum_mbs_evidence.evidence", f"brakelab.report.claims.{m}")
        for m in ("paper_B_drum", "paper_B_drum_times", "paper_B_fig12", "paper_B_fig15")
    ),
    # paper A's sensitivities of the differential brake (18 Radau runs, ~13 s), read by
    # one claim function only: the module's other claims do not wait for it
    (
        "brakelab.reproduction.car_identify.sensitivities(differential)",
        "brakelab.report.claims.paper_A.differential_numbers",
    ),
    # the energy audit written apart from the drum models' equations (~7 s)
    *(
        ("brakelab.reproduction.drum_energy_audit.audits", f"brakelab.report.claims.{m}")
        for m in ("paper_B_drum", "paper_B_drum_times")
    ),
    # what each missed 45K claim would take (~6 s each: 13 compiled runs of ~0.05 s and
    # the variant's compilation, which a process that starts after the first has kept it
    # loads instead); the 45K's evidence itself is then assembled from its kept parts by
    # the claim that reads it
    *(
        (
            f"brakelab.reproduction.disc_mbs_evidence.what_it_takes_rows({cid})",
            f"brakelab.report.claims.{m}",
        )
        for cid in ("B.fig12.Kd_case2", "B.fig12.Kd_case4")
        for m in _DISC_READERS
    ),
    # the same models under the SI reading of the contact stiffness (the reading matrix)
    *(
        ("brakelab.reproduction.contact_si_evidence.disc_evidence", f"brakelab.report.claims.{m}")
        for m in _DISC_READERS
    ),
    *(
        ("brakelab.reproduction.contact_si_evidence.drum_evidence", f"brakelab.report.claims.{m}")
        for m in ("paper_B_drum", "paper_B_drum_times", "paper_B_fig12", "paper_B_fig15")
    ),
)

#: what the last :meth:`Batch.wait` of this process found: {qualified name: "stored" or the
#: reason it was not} (the tests read it)
LAST: dict[str, str] = {}


def default_jobs() -> int:
    """How many worker processes a chapter's audit uses (as ``reproduce --jobs``'s
    default, :func:`brakelab.cli.default_jobs`): 2 where there are two cores or more,
    else 1 (nothing starts)."""
    import os

    return max(1, min(2, os.cpu_count() or 1))


def reader_of(func) -> tuple[str, str]:
    """The two names a claim function may be declared under as a reader in
    :data:`HEAVY`: its module's, and its own (``module.function``)."""
    return func.__module__, f"{func.__module__}.{func.__qualname__}"


def resolve(name: str):
    """The function of the qualified name ``name`` (``package.module.function``, or with
    its argument: ``package.module.function(ARG)``)."""
    module, _, attr = name.split("(", 1)[0].rpartition(".")
    return getattr(importlib.import_module(module), attr)


def arguments(name: str) -> tuple:
    """The arguments of the heavy result ``name``: ``()``, or ``(ARG,)`` for
    ``package.module.function(ARG)`` (one string)."""
    if "(" not in name:
        return ()
    if not name.endswith(")"):
        raise ValueError(f"a heavy result is module.function or module.function(ARG): {name!r}")
    return (name.split("(", 1)[1][:-1],)


def missing(readers: set[str]) -> list[str]:
    """The heavy results that a reader in ``readers`` (claim modules and claim functions
    still to run, :func:`reader_of`) reads and that the results cache lacks (none when
    it is off); computes nothing."""
    if not results_enabled():
        return []
    out = []
    for name, reader in HEAVY:
        if reader in readers and name not in out and not resolve(name).cached(*arguments(name)):
            out.append(name)
    return out


def _start_worker(filters) -> None:
    """Pool initializer: the caller's warning filters (the CLI hides numeric warnings),
    no progress bar of the worker's own."""
    progress.configure(False)
    if filters is not None:
        warnings.filters[:] = filters


def _compute_one(name: str) -> bool:
    """In a worker (or, for one no worker has started, here): compute ``name``'s result
    (stored by its decorator); was it stored?"""
    f = resolve(name)
    f(*arguments(name))
    return f.cached(*arguments(name))


def _picklable_filters():
    import pickle

    filters = list(warnings.filters)
    try:
        pickle.dumps(filters)
    except Exception:  # noqa: BLE001 - a filter of a class defined in __main__
        return None
    return filters


class Batch:
    """Heavy results being computed in worker processes (see :func:`start`).

    The pool is handed one result per worker at a time, the next from the front of the
    queue as one finishes (a feeder thread: a pool given them all at once hands each
    worker the next before it is free, and such a result can no longer be taken back),
    so that what is still queued when this process's own claims are run is computed
    here (:meth:`wait`), from the end of the queue."""

    def __init__(self, names: list[str], jobs: int, show=None):
        import multiprocessing
        import threading
        from collections import deque

        self.status = {n: "not run" for n in names}
        #: the results in the order they are handed out (workers from the front)
        self.order = list(names)
        self._workers = min(jobs, len(names))
        self._bar = progress.bar(
            len(names),
            f"computing {len(names)} heavy results in {self._workers} processes",
            unit="result",
            show=show,
        )
        self._pool = None
        self._futures = {}
        self._queue = deque(names)
        self._done: set[str] = set()  # the results whose status is known
        self._lock = threading.Lock()
        self._feeder = None
        try:
            self._pool = ProcessPoolExecutor(
                max_workers=self._workers,
                mp_context=multiprocessing.get_context("spawn"),
                initializer=_start_worker,
                initargs=(_picklable_filters(),),
            )
            self._top_up()
        except Exception as e:  # noqa: BLE001 - no pool (spawn refused): run as before
            self._queue.clear()
            self._fail_rest(e)
            return
        self._feeder = threading.Thread(target=self._feed, name="brakelab-prewarm", daemon=True)
        self._feeder.start()

    def _top_up(self) -> list:
        """Submit from the front of the queue until every worker has one (under the
        lock); the futures not done."""
        with self._lock:
            busy = [f for f in self._futures if not f.done()]
            while len(busy) < self._workers and self._queue:
                n = self._queue.popleft()
                f = self._pool.submit(_compute_one, n)
                self._futures[f] = n
                busy.append(f)
            return busy if self._queue else []

    def _feed(self) -> None:
        """The feeder thread: top the workers up as each finishes, until the queue is
        empty (a pool that breaks stops it: this process takes what is left)."""
        from concurrent.futures import FIRST_COMPLETED
        from concurrent.futures import wait as wait_any

        try:
            while busy := self._top_up():
                wait_any(busy, return_when=FIRST_COMPLETED)
        except Exception:  # noqa: BLE001 - a broken pool: the rest is computed here
            pass

    def _fail_rest(self, e: BaseException) -> None:
        for n, s in self.status.items():
            if s == "not run":
                self.status[n] = f"{type(e).__name__}: {e}"

    def wait(self) -> dict[str, str]:
        """Compute here the results no worker has started (:meth:`_take_unstarted`), then
        wait for every worker; ``{name: "stored", "stored here" or why not}`` (also in
        :data:`LAST`). Never raises: a result that failed is computed by the claim that
        reads it."""
        try:
            self._take_unstarted()
            if self._feeder is not None:
                self._feeder.join()
            for fut in as_completed(list(self._futures)):
                self._collect(fut)
        except Exception as e:  # noqa: BLE001 - a broken pool: the claims compute them
            self._fail_rest(e)
        finally:
            self.close()
        LAST.update(self.status)
        return dict(self.status)

    def needed(self, reader: tuple[str, ...]) -> list[str]:
        """The results of this batch that a claim declared under the names ``reader``
        (:func:`reader_of`) reads, in the order of :data:`HEAVY`."""
        out = []
        for n, r in HEAVY:
            if r in reader and n in self.status and n not in out:
                out.append(n)
        return out

    def wait_for(self, names: list[str]) -> None:
        """Make the results ``names`` ready for the claim about to read them, rather than
        wait for the whole batch: compute here those no worker has started; while a
        worker still computes one of them, compute here the results still queued (from
        the end of the queue, as :meth:`wait`), then wait for it. Never raises (as
        :meth:`wait`)."""
        try:
            for n in names:
                with self._lock:
                    queued = n in self._queue
                    if queued:
                        self._queue.remove(n)
                if queued:
                    self._here(n)
            while True:
                with self._lock:
                    running = [f for f, n in self._futures.items() if n in names and not f.done()]
                    spare = self._queue.pop() if running and self._queue else None
                if not running:
                    break
                if spare is None:
                    from concurrent.futures import wait as wait_all

                    wait_all(running)
                    break
                self._here(spare)
            with self._lock:
                mine = [f for f, n in self._futures.items() if n in names]
            for f in mine:
                self._collect(f)
        except Exception as e:  # noqa: BLE001 - a broken pool: the claims compute them
            for n in names:
                if self.status.get(n) == "not run":
                    self.status[n] = f"{type(e).__name__}: {e}"

    def _here(self, n: str) -> None:
        """Compute ``n`` in this process (its status: "stored here" or why not)."""
        self._settle(n, lambda: "stored here" if _compute_one(n) else "computed, not stored")

    def _collect(self, fut) -> None:
        """The status of a worker's result ``fut`` (it is done), counted once."""
        n = self._futures[fut]
        if n not in self._done:
            self._settle(n, lambda: "stored" if fut.result() else "computed, not stored")

    def _settle(self, n: str, status) -> None:
        """Record ``n``'s ``status()`` (or why it raised) and count it on the bar."""
        try:
            self.status[n] = status()
        except Exception as e:  # noqa: BLE001 - the claim computes it instead
            self.status[n] = f"{type(e).__name__}: {e}"
        self._done.add(n)
        self._bar.set_postfix_str(n.rsplit(".", 2)[-2], refresh=False)
        self._bar.update()

    def _take_unstarted(self) -> None:
        """This process's claims are run: rather than wait idle, compute here the results
        still queued, one at a time from the end of the queue (the workers are handed
        theirs from its front), so none is computed twice."""
        while True:
            with self._lock:
                if not self._queue:
                    return
                n = self._queue.pop()
            self._here(n)

    def close(self) -> None:
        """Stop the workers (the unfinished ones' results are computed by the claims)."""
        with self._lock:
            self._queue.clear()
        if self._feeder is not None:
            self._feeder.join()
            self._feeder = None
        self._futures = {}
        if self._pool is not None:
            self._pool.shutdown(wait=True, cancel_futures=True)
            self._pool = None
        self._bar.close()


def start(names: list[str], jobs: int, show: bool | None = None):
    """Start computing the results ``names`` (of :func:`missing`) in at most ``jobs``
    spawned worker processes, each storing into the results cache; a :class:`Batch`
    whose :meth:`Batch.wait_for` a reading claim calls before it runs, or None when nothing
    would be gained (``jobs == 1`` or fewer than two results)."""
    LAST.clear()
    if min(jobs, len(names)) < 2:
        return None
    return Batch(names, jobs, show)
