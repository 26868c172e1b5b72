"""The report's prewarm (brakelab.report.prewarm): heavy results missing from the results
cache are computed in worker processes (while the claims that read none of them run) and
then loaded by the claims; a warm run starts no process; a failing worker leaves the
claims to compute the result themselves.

The heavy results here are cheap stand-ins declared for the test (``HEAVY`` patched):
a worker process imports them from this module by name.
"""

import importlib
import multiprocessing
import os
import shutil
import sys

import pytest

from brakelab import cache
from brakelab.cache import results
from brakelab.report import build, prewarm, registry

IDS = ("A.eq3", "A.eq4")  # two cheap claim IDs whose functions the tests replace
OTHER = "A.eq5"  # and one that reads no heavy result (another module)


@results
def heavy_a():
    """A stand-in heavy result: who computed it (``FAIL_IN_WORKER=a``: a worker raises)."""
    if os.environ.get("FAIL_IN_WORKER") == "a" and multiprocessing.parent_process() is not None:
        raise RuntimeError("heavy_a broke in its worker")
    return {"pid": os.getpid(), "value": 1.5}


@results
def heavy_b():
    """A stand-in heavy result (``FAIL_IN_WORKER=b-always``: raises wherever it runs)."""
    if os.environ.get("FAIL_IN_WORKER") == "b-always":
        raise RuntimeError("heavy_b is broken")
    return {"pid": os.getpid(), "value": 2.5}


def _claim_a(ctx):
    a = heavy_a()
    return registry.Result(a["value"], "pass", "reads heavy_a", extra={"pid": a["pid"]})


def _claim_b(ctx):
    b = heavy_b()
    return registry.Result(b["value"], "pass", "reads heavy_b", extra={"pid": b["pid"]})


def _claim_other(ctx):
    # run while the workers compute: the batch not yet waited for
    return registry.Result(
        0.0, "pass", "reads nothing heavy", extra={"waited": sorted(prewarm.LAST)}
    )


_claim_other.__module__ = "brakelab.report.claims.paper_A"


@pytest.fixture
def setup(monkeypatch, tmp_path):
    """A private cache; the two claims of IDS read the stand-ins; HEAVY declares them."""
    monkeypatch.setenv("BRAKELAB_CACHE", str(tmp_path / "cache"))
    monkeypatch.delenv("BRAKELAB_RESULTS", raising=False)
    monkeypatch.delenv("FAIL_IN_WORKER", raising=False)
    registry.registered()  # the real claims first, then replace two
    for tid, f in zip(IDS, (_claim_a, _claim_b), strict=True):
        monkeypatch.setitem(registry._CLAIMS, tid, ((tid,), f))
    monkeypatch.setitem(registry._CLAIMS, OTHER, ((OTHER,), _claim_other))
    monkeypatch.setattr(
        prewarm, "HEAVY", ((f"{__name__}.heavy_a", __name__), (f"{__name__}.heavy_b", __name__))
    )
    prewarm.LAST.clear()
    return tmp_path


def _rows(out, jobs):
    return {r["id"]: r for r in build.run_claims(out, ids={*IDS, OTHER}, jobs=jobs)}


def _no_pool(monkeypatch):
    """Make creating a pool fail loudly and count the attempts."""
    made = []

    def refuse(*a, **k):
        made.append(1)
        raise AssertionError("a pool was created")

    monkeypatch.setattr(prewarm, "ProcessPoolExecutor", refuse)
    return made


def test_missing_results_are_computed_by_workers_and_then_loaded(setup):
    assert not heavy_a.cached() and not heavy_b.cached()
    hits = dict(cache.RESULT_STATS)
    rows = _rows(setup / "out", jobs=2)
    assert prewarm.LAST == {f"{__name__}.heavy_a": "stored", f"{__name__}.heavy_b": "stored"}
    assert heavy_a.cached() and heavy_b.cached()
    for tid in IDS:  # computed in a worker, loaded by the claim here
        assert rows[tid]["status"] == "pass"
        assert rows[tid]["extra"]["pid"] != os.getpid()
    assert cache.RESULT_STATS["hit"] - hits["hit"] == 2
    assert cache.RESULT_STATS["miss"] == hits["miss"]
    assert rows[OTHER]["extra"]["waited"] == []  # it ran while the workers computed
    # the same rows as the sequential path, but for who computed them
    shutil.rmtree(setup / "cache")
    prewarm.LAST.clear()
    seq = _rows(setup / "seq", jobs=1)
    assert prewarm.LAST == {}
    for tid in IDS:
        assert seq[tid]["extra"].pop("pid") == os.getpid()
        rows[tid]["extra"].pop("pid")
    assert seq == rows


def _claim_sibling(ctx):
    # a claim of the readers' own module that reads nothing heavy: how many heavy results
    # the claims had loaded when it ran
    return registry.Result(0.0, "pass", "a sibling", extra={"hits": cache.RESULT_STATS["hit"]})


def test_a_claim_function_as_reader_defers_only_itself(setup, monkeypatch):
    sibling = "A.eq6"
    monkeypatch.setitem(registry._CLAIMS, sibling, ((sibling,), _claim_sibling))
    monkeypatch.setattr(
        prewarm,
        "HEAVY",
        tuple((f"{__name__}.heavy_{x}", f"{__name__}._claim_{x}") for x in ("a", "b")),
    )
    assert prewarm.reader_of(_claim_a) == (__name__, f"{__name__}._claim_a")

    def run(out):
        hits = cache.RESULT_STATS["hit"]
        rows = {r["id"]: r for r in build.run_claims(out, ids={*IDS, sibling}, jobs=2)}
        assert set(prewarm.LAST.values()) == {"stored"}
        assert all(rows[tid]["extra"]["pid"] != os.getpid() for tid in IDS)
        return rows[sibling]["extra"]["hits"] - hits

    # run before the readers although its module reads heavy results
    assert run(setup / "f") == 0
    # a module reader keeps it waiting for both (it runs after the two readers)
    monkeypatch.setattr(prewarm, "HEAVY", tuple((n, __name__) for n, _ in prewarm.HEAVY))
    shutil.rmtree(setup / "cache")
    prewarm.LAST.clear()
    assert run(setup / "m") == 2


def test_warm_runs_start_no_process(setup, monkeypatch):
    made = _no_pool(monkeypatch)
    heavy_a(), heavy_b()  # both results kept
    _rows(setup / "a", jobs=2)  # claims run (not kept yet), results loaded
    _rows(setup / "b", jobs=2)  # claims kept too
    assert made == []
    shutil.rmtree(setup / "cache" / "results")  # results gone, but no claim reads them
    _rows(setup / "c", jobs=2)
    assert made == []
    shutil.rmtree(setup / "cache")
    _rows(setup / "d", jobs=1)  # --jobs 1: as before, in this process
    shutil.rmtree(setup / "cache")
    monkeypatch.setenv("BRAKELAB_RESULTS", "off")  # nothing a worker could share
    assert prewarm.missing({__name__}) == []
    _rows(setup / "e", jobs=2)
    assert made == [] and prewarm.LAST == {}


def test_only_one_missing_is_computed_here(setup, monkeypatch):
    made = _no_pool(monkeypatch)
    heavy_a()
    assert prewarm.missing({__name__}) == [f"{__name__}.heavy_b"]
    rows = _rows(setup / "out", jobs=2)
    assert made == [] and rows[IDS[1]]["extra"]["pid"] == os.getpid()


def test_a_failing_worker_leaves_the_run_working(setup, monkeypatch, capsys):
    from brakelab.progress import ClaimProgress

    monkeypatch.setenv("FAIL_IN_WORKER", "a")
    bar = ClaimProgress("reproduce", show=True)
    rows = {
        r["id"]: r for r in build.run_claims(setup / "out", ids={*IDS, OTHER}, jobs=2, progress=bar)
    }
    bar.close()
    assert "computing 2 heavy results in 2 processes" in capsys.readouterr().err
    assert prewarm.LAST[f"{__name__}.heavy_a"].startswith("RuntimeError: heavy_a broke")
    assert prewarm.LAST[f"{__name__}.heavy_b"] == "stored"
    a, b = rows[IDS[0]], rows[IDS[1]]
    assert a["status"] == "pass" and a["extra"]["pid"] == os.getpid()  # computed here
    assert b["status"] == "pass" and b["extra"]["pid"] != os.getpid()  # from the worker


def test_no_pool_and_a_broken_result_fail_only_their_claim(setup, monkeypatch):
    def refuse(*a, **k):
        raise OSError("no processes here")

    monkeypatch.setattr(prewarm, "ProcessPoolExecutor", refuse)
    monkeypatch.setenv("FAIL_IN_WORKER", "b-always")
    rows = _rows(setup / "out", jobs=2)
    assert set(prewarm.LAST.values()) == {"OSError: no processes here"}
    assert rows[IDS[0]]["status"] == "pass"
    assert rows[IDS[1]]["status"] == "fail" and "heavy_b is broken" in rows[IDS[1]]["note"]


def test_declared_heavy_results_are_cached_functions():
    for name, reader in prewarm.HEAVY:
        f = prewarm.resolve(name)
        assert callable(f.cached)
        assert f.uncached.__name__ == name.split("(")[0].rsplit(".", 1)[1]
        try:  # a claim module, or one claim function of it (``module.function``)
            module = importlib.import_module(reader)
        except ImportError:
            mod_name, _, fn = reader.rpartition(".")
            module = importlib.import_module(mod_name)
            assert prewarm.reader_of(getattr(module, fn))[1] == reader
        # the reader imports its module, itself or through the report module of the
        # helpers it shares with its siblings
        seen = [
            module,
            *{
                sys.modules[v.__module__]
                for v in vars(module).values()
                if callable(v)
                and getattr(v, "__module__", None)
                and v.__module__.startswith("brakelab.report.")
            },
        ]
        mod = sys.modules[f.__module__]
        assert any(v is mod for m in seen for v in vars(m).values()), reader


def _count(tag):
    """Mark one computation of ``tag`` (a file per call, in the test's cache folder)."""
    d = cache.cache_dir() / "computed"
    d.mkdir(parents=True, exist_ok=True)
    (d / f"{tag}-{os.getpid()}-{len(list(d.iterdir()))}").touch()


@results
def heavy_slow(tag: str):
    """A stand-in heavy result with an argument: long enough (0.5 s in a worker) that
    the queue still holds some when this process's own claims are run."""
    import time

    _count(tag)
    if multiprocessing.parent_process() is not None:
        time.sleep(0.5)
    return {"pid": os.getpid(), "value": float(len(tag))}


def test_unstarted_results_are_taken_here_once_each(setup, monkeypatch):
    # five results for two workers: the pool's queue hands at most three to its workers
    # before they free up, so at least the last is still unstarted when this process
    # has run its one claim, and this process computes it; none is computed twice
    names = [f"{__name__}.heavy_slow(r{i})" for i in range(5)]
    monkeypatch.setattr(prewarm, "HEAVY", tuple((n, __name__) for n in names))
    assert prewarm.arguments(names[3]) == ("r3",)
    assert prewarm.missing({__name__}) == names

    def claim(ctx):
        vals = {n: heavy_slow(*prewarm.arguments(n)) for n in names}
        return registry.Result(
            sum(v["value"] for v in vals.values()),
            "pass",
            "reads five",
            extra={"pids": [v["pid"] for v in vals.values()]},
        )

    monkeypatch.setitem(registry._CLAIMS, IDS[0], ((IDS[0],), claim))
    hits = dict(cache.RESULT_STATS)
    rows = {r["id"]: r for r in build.run_claims(setup / "out", ids={IDS[0], OTHER}, jobs=2)}
    here = [n for n, s in prewarm.LAST.items() if s == "stored here"]
    assert names[-1] in here and set(prewarm.LAST.values()) <= {"stored", "stored here"}
    assert len(prewarm.LAST) == 5
    pids = rows[IDS[0]]["extra"]["pids"]
    assert pids[-1] == os.getpid() and pids[0] != os.getpid()
    done = sorted(p.name.split("-")[0] for p in (cache.cache_dir() / "computed").iterdir())
    assert done == [f"r{i}" for i in range(5)]  # each once, wherever
    assert cache.RESULT_STATS["hit"] - hits["hit"] == 5  # the claim loaded all five
    assert rows[IDS[0]]["reproduced"] == 10.0


@results
def heavy_wait(seconds: str):
    """A stand-in heavy result that takes ``seconds`` in a worker."""
    import time

    if multiprocessing.parent_process() is not None:
        time.sleep(float(seconds))
    return {"pid": os.getpid(), "value": float(seconds)}


def _claim_quick(ctx):
    # reads the quick result: is the slow one done by then?
    v = heavy_wait("0")
    return registry.Result(v["value"], "pass", "quick", extra={"slow_done": heavy_wait.cached("3")})


def _claim_slow(ctx):
    return registry.Result(heavy_wait("3")["value"], "pass", "slow")


def test_a_reader_waits_only_for_what_it_reads(setup, monkeypatch):
    # two readers, each of its own result: the one whose result is ready runs while a
    # worker still computes the other's (3 s: the margin against a loaded machine)
    names = [f"{__name__}.heavy_wait(0)", f"{__name__}.heavy_wait(3)"]
    monkeypatch.setattr(
        prewarm,
        "HEAVY",
        tuple(zip(names, (f"{__name__}._claim_quick", f"{__name__}._claim_slow"), strict=True)),
    )
    for tid, f in zip(IDS, (_claim_quick, _claim_slow), strict=True):
        monkeypatch.setitem(registry._CLAIMS, tid, ((tid,), f))
    rows = {r["id"]: r for r in build.run_claims(setup / "out", ids=set(IDS), jobs=2)}
    assert prewarm.LAST == dict.fromkeys(names, "stored")
    assert rows[IDS[0]]["extra"]["slow_done"] is False
    assert rows[IDS[1]]["reproduced"] == 3.0


def test_a_malformed_heavy_name_is_refused():
    with pytest.raises(ValueError, match="module.function"):
        prewarm.arguments("brakelab.x.f(a")


def test_the_45k_parts_cover_its_missed_claims():
    # the parts computed side by side are the evidence's: one what-it-takes part per
    # missed claim, and the evidence made of exactly those
    from brakelab.reproduction import disc_mbs_what_it_takes as W

    parts = {prewarm.arguments(n)[0] for n, _ in prewarm.HEAVY if "what_it_takes_rows" in n}
    assert parts == {cid for cid, _, _ in W.MISSED}


def test_the_45k_evidence_is_its_parts_in_the_order_of_one_call(monkeypatch):
    # evidence() from its parts gives what it gave in one piece: the claims' rows of
    # what_it_takes() in its order (each claim's rows computed alone), without the scans
    from brakelab.reproduction import disc_mbs_evidence as E
    from brakelab.reproduction import disc_mbs_what_it_takes as W

    def fake_wit(claims=None, n_grid=3):
        return [
            dict(claim=cid, input=i, needed=float(n), scan=[(1.0, 2.0)])
            for n, (cid, _, inputs) in enumerate(W.MISSED)
            for i in inputs
            if claims is None or cid in claims
        ]

    monkeypatch.setenv("BRAKELAB_RESULTS", "off")
    monkeypatch.setattr(E, "what_it_takes", fake_wit)
    monkeypatch.setattr(
        E,
        "runs_evidence",
        lambda: dict(
            claims={"c": 1.0},
            ablation=[{"step": "s"}],
            audit={"energy_residual": 0.0},
            first_contact=(0.1, 0.2),
            t_contact=0.1,
            t_stop=0.5,
            held=True,
        ),
    )
    ev = E.evidence()
    assert list(ev) == [
        "claims",
        "ablation",
        "what_it_takes",
        "audit",
        "first_contact",
        "t_contact",
        "t_stop",
        "held",
    ]
    assert ev["what_it_takes"] == [{k: v for k, v in r.items() if k != "scan"} for r in fake_wit()]


@pytest.mark.full  # the 45K's real evidence twice in fresh caches (~2 min of CPU on 2 cores)
def test_the_parallel_45k_evidence_gives_the_serial_rows(monkeypatch, tmp_path):
    # the real HEAVY, the real claims of Table 5: its evidence computed in its parts by
    # the workers (and this process) gives the rows of the one-process run, to the bit
    monkeypatch.delenv("BRAKELAB_RESULTS", raising=False)
    rows = {}
    for jobs in (2, 1):
        monkeypatch.setenv("BRAKELAB_CACHE", str(tmp_path / f"cache{jobs}"))
        prewarm.LAST.clear()
        rows[jobs] = build.run_claims(tmp_path / f"out{jobs}", only="B.table5", jobs=jobs)
        if jobs == 2:
            parts = {n for n, r in prewarm.HEAVY if r.endswith("paper_B_disc")}
            assert set(prewarm.LAST) == parts
            assert set(prewarm.LAST.values()) <= {"stored", "stored here"}
    assert rows[2] == rows[1] and len(rows[1]) >= 5


def test_a_chapters_audit_uses_the_workers(monkeypatch):
    # a chapter's first Run All computes the heavy results its claims read as reproduce
    # does: in default_jobs() workers (2 on two cores or more, 1 on one: no process)
    from brakelab.report import audit

    seen = []
    monkeypatch.setattr(audit, "run_claims", lambda out, ids, jobs=1: seen.append(jobs) or [])
    audit.rows_for("B_multibody_disc")
    assert seen == [prewarm.default_jobs()]
    monkeypatch.setattr(os, "cpu_count", lambda: 1)
    assert prewarm.default_jobs() == 1
    monkeypatch.setattr(os, "cpu_count", lambda: 8)
    assert prewarm.default_jobs() == 2
