"""Nothing breaks, round two (issue 22): caches that heal, files through the one loader,
servers that are not schedulers, results that mean what they say, the Python API as the
CLI. One regression test (or a few) per class; the property tests are in test_fuzz.py.
"""

import contextlib
import errno
import io
import json
import os
import pickle
import socket
import subprocess
import sys
import threading
import time
from decimal import Decimal
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

from brakelab import cache
from brakelab.cli import main


def run(args):
    """``brakelab ARGS`` in-process: (exit code, stdout, stderr, seconds)."""
    out, err = io.StringIO(), io.StringIO()
    t0 = time.perf_counter()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main([str(a) for a in args])
    return code, out.getvalue(), err.getvalue(), time.perf_counter() - t0


def refused(args, *words):
    """Exit 2 with one line on stderr holding every one of ``words``."""
    code, _, err, _ = run(args)
    assert code == 2, (args, code, err)
    assert err.count("\n") == 1 and err.startswith("brakelab: error: "), err
    for w in words:
        assert w in err, (w, err)
    return err


def _full_disk(monkeypatch):
    """Every atomic write fails as on a full disk (ENOSPC at fsync, after the data)."""
    import brakelab.jsonio as J

    def fsync(fd):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(J.os, "fsync", fsync)


def _leftovers(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.rglob("*") if ".tmp" in p.name)


# --- 1. every cache heals ----------------------------------------------------------------
_CLOSED_FORM = [sys.executable, "-m", "brakelab.cli", "closed-form", "--case", "table4", "--json"]


def _cli(env_cache: Path):
    env = {**os.environ, "BRAKELAB_CACHE": str(env_cache)}
    return subprocess.run(_CLOSED_FORM, capture_output=True, text=True, env=env, timeout=300)


def test_a_truncated_pint_cache_heals(tmp_path):
    # before issue 22 every command exited 2 blaming tkt300.toml's 'mm' from then on
    first = _cli(tmp_path)
    assert first.returncode == 0, first.stderr
    files = sorted((tmp_path / "pint").glob("*.pickle"))
    assert files, "pint keeps its cache under $BRAKELAB_CACHE/pint"
    for f in files:  # a kill or a full disk while pint wrote them
        f.write_bytes(f.read_bytes()[:37])
    second = _cli(tmp_path)
    assert second.returncode == 0, second.stderr
    assert json.loads(second.stdout)["results"] == json.loads(first.stdout)["results"]
    for f in files:  # rewritten whole, in brakelab's envelope
        env = pickle.loads(f.read_bytes())
        assert env[0] == "brakelab-pint-1" and env[1] == f.stem
    assert not _leftovers(tmp_path / "pint")


def test_pint_cache_on_a_full_disk_leaves_no_temporary_file(tmp_path, monkeypatch):
    import pint

    from brakelab import units

    _full_disk(monkeypatch)
    cls = units._healing(pint.delegates.build_disk_cache_class(float))
    dc = cls(tmp_path / "pint")
    out = dc.rawsave(None, {"x": 1}, tmp_path / "pint" / "abc.pickle")
    assert out.name == "abc.pickle" and not out.exists()
    assert list((tmp_path / "pint").iterdir()) == []


def test_pint_entry_under_another_key_is_a_miss(tmp_path):
    import pint

    from brakelab import units

    cls = units._healing(pint.delegates.build_disk_cache_class(float))
    dc = cls(tmp_path)

    class Header:  # what pint's header offers rawload
        def is_valid(self, path):
            return path.exists()

    a, b = tmp_path / "aaa.pickle", tmp_path / "bbb.pickle"
    dc.rawsave(None, {"defs": 1}, a)
    assert dc.rawload(Header(), a) == {"defs": 1}
    b.write_bytes(a.read_bytes())  # an entry under another key
    assert dc.rawload(Header(), b) is None
    b.write_bytes(b"\x80\x05garbage")
    assert dc.rawload(Header(), b) is None


def _square_results(tmp_path, monkeypatch):
    monkeypatch.setenv("BRAKELAB_CACHE", str(tmp_path))
    monkeypatch.delenv("BRAKELAB_RESULTS", raising=False)
    calls = []

    def square(x):
        calls.append(x)
        return {"y": x * x}

    square.__module__, square.__qualname__ = "robust_probe", "square"
    return cache.results(square), calls


def test_results_entry_under_another_key_is_recomputed(tmp_path, monkeypatch):
    f, calls = _square_results(tmp_path, monkeypatch)
    assert f(3.0) == {"y": 9.0} and f(4.0) == {"y": 16.0} and calls == [3.0, 4.0]
    p3 = cache.results_path(f.uncached, x=3.0)
    p4 = cache.results_path(f.uncached, x=4.0)
    p4.write_bytes(p3.read_bytes())  # 3's entry now sits under 4's key
    assert f(4.0) == {"y": 16.0} and calls == [3.0, 4.0, 4.0]
    assert f(4.0) == {"y": 16.0} and calls == [3.0, 4.0, 4.0]  # rewritten: a hit
    p3.write_bytes(p3.read_bytes()[:20])  # truncated
    assert f(3.0) == {"y": 9.0} and calls[-1] == 3.0
    env = pickle.loads(p3.read_bytes())
    assert env[:3] == ("brakelab-result-1", "robust_probe.square", p3.stem)


def test_results_cache_on_a_full_disk_leaves_no_temporary_file(tmp_path, monkeypatch):
    f, calls = _square_results(tmp_path, monkeypatch)
    _full_disk(monkeypatch)
    assert f(5.0) == {"y": 25.0}  # the result, though it could not be kept
    assert not _leftovers(tmp_path) and not any((tmp_path / "results").rglob("*.pkl"))


def test_generated_code_on_a_full_disk_leaves_no_temporary_file(tmp_path, monkeypatch):
    from brakelab import codegen

    _full_disk(monkeypatch)
    file = tmp_path / "gen" / "m.py"
    codegen._store(file, (1.0, "x"), "a probe")
    assert not file.exists() and not _leftovers(tmp_path)


def test_a_generated_module_under_another_key_is_built_again(tmp_path):
    # found by the issue-22 fuzz run: a generated module copied over another builder's
    # file was loaded as that builder's ("outputs expected 3 arguments, got 12", exit 3)
    from brakelab import codegen

    a, b = tmp_path / "gen_a.py", tmp_path / "gen_b.py"
    codegen._store(a, (1.0, "x"), "a probe")
    assert codegen._load(a) == (1.0, "x")
    b.write_bytes(a.read_bytes())
    assert codegen._load(b) is None


def test_a_torn_compiled_module_is_written_again(tmp_path, monkeypatch):
    from brakelab.numeric import compiled

    monkeypatch.setenv("BRAKELAB_CACHE", str(tmp_path))
    src = "X = 41 + 1\n"
    (tmp_path / "generated").mkdir()
    (tmp_path / "generated" / "robust_torn.py").write_text("X = 41 +")  # a torn write
    mod = compiled.import_source(src, "robust_torn", "_brakelab_robust_torn")
    assert mod.X == 42
    assert (tmp_path / "generated" / "robust_torn.py").read_text() == src
    sys.modules.pop("_brakelab_robust_torn", None)


_NUMBA_PROBE = """
import sys
sys.path.insert(0, sys.argv[1])
from brakelab.cache import heal_numba_cache
heal_numba_cache()
import nbprobe
print(nbprobe.f(20))
"""


def test_a_truncated_numba_cache_heals(tmp_path):
    (tmp_path / "nbprobe.py").write_text(
        "from numba import njit\n\n@njit(cache=True)\ndef f(x):\n    return x + 22\n"
    )

    def go():
        return subprocess.run(
            [sys.executable, "-c", _NUMBA_PROBE, str(tmp_path)],
            capture_output=True,
            text=True,
            timeout=300,
        )

    assert go().stdout.strip() == "42"
    kept = list((tmp_path / "__pycache__").glob("nbprobe.f-*.nb*"))
    assert {p.suffix for p in kept} == {".nbi", ".nbc"}
    for p in kept:
        p.write_bytes(p.read_bytes()[:9])  # without the heal: UnpicklingError
    again = go()
    assert again.returncode == 0 and again.stdout.strip() == "42", again.stderr[-800:]
    index = next((tmp_path / "__pycache__").glob("nbprobe.f-*.nbi"))
    assert index.stat().st_size > 9  # the index was rewritten whole


def test_a_broken_frame_set_is_drawn_again(tmp_path):
    from brakelab import frames

    d = tmp_path / "set-key"
    d.mkdir()
    (d / "manifest.json").write_text('{"name": "x", "slid')  # truncated
    (d / "f0.png").write_bytes(b"png")
    assert frames._kept_frames(d, 1) is None and not d.exists()
    d.mkdir()
    (d / "manifest.json").write_text('{"name": "x"}')
    (d / "f0.png").write_bytes(b"png")
    assert frames._kept_frames(d, 2) is None  # a frame missing
    d.mkdir()
    (d / "manifest.json").write_text('{"name": "x"}')
    (d / "f0.png").write_bytes(b"png")
    assert frames._kept_frames(d, 1) == {"name": "x"}


def test_a_truncated_kept_figure_is_drawn_again(tmp_path, monkeypatch):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from brakelab.plots import render

    monkeypatch.setenv("BRAKELAB_CACHE", str(tmp_path))
    monkeypatch.delenv("BRAKELAB_RESULTS", raising=False)
    fig = plt.figure()
    fig.gca().plot([0, 1], [1, 0])
    png = render.savefig_bytes(fig, "png")
    (kept,) = list((tmp_path / "figures").glob("*.png"))
    kept.write_bytes(png[: len(png) // 2])
    miss = render.STATS["miss"]
    assert render.savefig_bytes(fig, "png") == png and render.STATS["miss"] == miss + 1
    plt.close(fig)


def test_claim_entry_under_another_key_is_run_again(tmp_path):
    from brakelab.report import claim_cache

    def claim():
        return {}

    a, b = tmp_path / "c" / "aaa.pkl", tmp_path / "c" / "bbb.pkl"
    claim_cache.store(a, claim, {"X": 1}, {"f.txt": b"1"})
    assert claim_cache.load(a, claim) == ({"X": 1}, {"f.txt": b"1"})
    b.write_bytes(a.read_bytes())
    assert claim_cache.load(b, claim) is None


def test_an_interrupted_report_run_leaves_a_folder_that_says_so(tmp_path, monkeypatch):
    from brakelab.report import build

    def boom(*a, **k):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(build, "run_claims", boom)
    with pytest.raises(OSError):
        build.write_report(tmp_path)
    note = (tmp_path / build.INCOMPLETE).read_text()
    assert "half-written" in note and "No space left" in note

    def interrupted(*a, **k):
        raise KeyboardInterrupt

    monkeypatch.setattr(build, "run_claims", interrupted)
    with pytest.raises(KeyboardInterrupt):
        build.write_report(tmp_path)
    assert "interrupted" in (tmp_path / build.INCOMPLETE).read_text()
    monkeypatch.undo()
    code, out, err, _ = run(["reproduce", "--only", "B.eq1", "--out", tmp_path])
    assert code == 0, err
    assert not (tmp_path / build.INCOMPLETE).exists()  # whole again: the note is gone


# --- 2. every file the user names through the one loader ---------------------------------
@pytest.mark.parametrize(
    "content, words",
    [
        (b"claims = 7\n", ["'claims' must be a table", "an integer"]),
        (b'claims = ["A.x"]\n', ["'claims' must be a table", "an array"]),
        (b"[other]\nx = 1\n", ["'claims' must be a table", "missing"]),
        (b'[claims]\n"B.y" = "pass"\n', ["claim 'B.y' must be a table", "a string"]),
        (b'[claims]\n"B.y" = { status = 3 }\n', ["claim 'B.y'"]),
        (b"[claims]\n\xe9t\xe9 = 1\n", ["not UTF-8"]),
        (b"\x00\x01\x02", ["not valid TOML"]),
        (b"x = " + b"[" * 60 + b"]" * 60 + b"\n", ["nested too deeply"]),
    ],
)
def test_expected_file_is_read_by_the_checked_loader(tmp_path, content, words):
    f = tmp_path / "record.toml"
    f.write_bytes(content)
    refused(
        ["reproduce", "--check", "--expected", f, "--only", "B.eq1", "--out", tmp_path / "out"],
        "--expected",
        *words,
    )


def test_expected_special_and_missing_files(tmp_path):
    refused(
        ["reproduce", "--check", "--expected", "/dev/zero", "--only", "B.eq1", "--out", tmp_path],
        "not a regular file",
    )
    refused(
        [
            "reproduce",
            "--check",
            "--expected",
            tmp_path / "none.toml",
            "--only",
            "B.eq1",
            "--out",
            tmp_path,
        ],
        "does not exist",
    )
    refused(
        ["reproduce", "--record", "--expected", tmp_path, "--out", tmp_path],
        "--expected",
        "directory",
    )


def test_symlink_loop_as_params_is_named_a_loop(tmp_path):
    a, b = tmp_path / "a.toml", tmp_path / "b.toml"
    a.symlink_to(b)
    b.symlink_to(a)
    refused(["closed-form", "--params", a], "loop of symbolic links")
    refused(["check-params", a], "loop of symbolic links")
    dangling = tmp_path / "d.toml"
    dangling.symlink_to(tmp_path / "gone.toml")
    refused(["simulate", "drum-brake", "--params", dangling], "symbolic link", "gone.toml")


# --- 3. --scheduler answers within a bound ------------------------------------------------
class _Server:
    """A TCP server on 127.0.0.1 that is not a Dask scheduler: ``close`` (closes each
    connection at once), ``silent`` (accepts and never answers), ``http`` (answers a
    request like a web server), ``talker`` (greets with a web page at once)."""

    def __init__(self, kind: str):
        self.kind, self.conns = kind, []
        self.sock = socket.socket()
        self.sock.bind(("127.0.0.1", 0))
        self.sock.listen(8)
        self.port = self.sock.getsockname()[1]
        self.thread = threading.Thread(target=self._serve, daemon=True)
        self.thread.start()

    def _serve(self):
        while True:
            try:
                c, _ = self.sock.accept()
            except OSError:
                return
            if self.kind == "close":
                c.close()
            elif self.kind == "silent":
                self.conns.append(c)
            elif self.kind == "http":
                self.conns.append(c)
                threading.Thread(target=self._http, args=(c,), daemon=True).start()
            else:
                c.sendall(b"HTTP/1.1 200 OK\r\nContent-Length: 5\r\n\r\nhello")
                self.conns.append(c)

    @staticmethod
    def _http(c):
        try:
            c.recv(65536)
            c.sendall(b"HTTP/1.1 400 Bad Request\r\nContent-Length: 0\r\n\r\n")
        except OSError:
            pass

    def close(self):
        self.sock.close()
        for c in self.conns:
            c.close()


@pytest.mark.parametrize(
    "kind, words",
    [
        ("close", ["closed the connection"]),
        ("silent", ["no answer"]),
        ("http", ["no answer"]),
        ("talker", ["not a Dask scheduler"]),
    ],
)
def test_scheduler_that_is_not_one_is_refused_within_a_bound(kind, words):
    srv = _Server(kind)
    try:
        code, _, err, dt = run(
            ["study", "drum-tolerance", "--n", "4", "--scheduler", f"tcp://127.0.0.1:{srv.port}"]
        )
    finally:
        srv.close()
    assert code == 2 and err.count("\n") == 1 and "--scheduler" in err, err
    for w in words:
        assert w in err, err
    # the bound: the probe's PROBE_SECONDS (6 s) and some slack for a loaded machine; the
    # issue allows about 15 s, and before the probe a silent server had no answer in 60 s
    assert dt < 15, dt


def test_scheduler_address_without_a_port_and_a_refused_port():
    refused(["study", "drum-tolerance", "--scheduler", "tcp://127.0.0.1"], "HOST:PORT")
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()  # nothing listens there now
    refused(["study", "drum-tolerance", "--scheduler", f"127.0.0.1:{port}"], "connection refused")


# --- 4. a result means what it says -------------------------------------------------------
@pytest.mark.parametrize("model, t_end", [("disc-brake", 0.03), ("drum-brake", 0.06)])
def test_metrics_of_a_run_that_ended_before_full_force_are_na(model, t_end):
    code, out, err, _ = run(["simulate", model, "--t-end", t_end, "--json"])
    assert code == 0, err
    doc = json.loads(out)
    m, why = doc["metrics"], doc["undefined"]
    for k in ("T_B_steady", "Kd_max"):
        assert m[k] is None and "before the spring force was full" in why[k]
    assert all(v is None for v in m["Kd"].values())
    assert m["braking_time"] is None and "had not stopped" in why["braking_time"]
    code, out, _, _ = run(["simulate", model, "--t-end", t_end])
    assert "Kd_max" in out and "n/a (the run ended at" in out


def test_metrics_of_a_whole_run_are_numbers():
    code, out, err, _ = run(["simulate", "disc-brake", "--t-end", "0.3", "--json"])
    doc = json.loads(out)
    assert code == 0 and doc["metrics"]["Kd_max"] > 0 and doc["metrics"]["T_B_steady"] > 0
    assert set(doc["undefined"]) == {"braking_time"}


def test_the_car_and_the_brakes_treat_does_not_stop_alike():
    # without --t-end (until the stop): refused, like a brake that cannot stop
    refused(
        ["simulate", "car-standard", "--set", "F_T=0.4", "--set", "F_CT=0", "--set", "k_B=0"],
        "does not stop",
        "--t-end",
    )
    refused(["simulate", "drum-brake", "--set", "T_R=-1500"], "cannot stop")
    # with --t-end: shown up to that time, the stop's metrics n/a with the reason
    for args in (
        ["car-standard", "--set", "F_T=0.4", "--set", "F_CT=0", "--set", "k_B=0", "--t-end", "4"],
        ["drum-brake", "--set", "T_R=-1500", "--t-end", "0.4"],
    ):
        code, out, err, _ = run(["simulate", *args, "--json"])
        doc = json.loads(out)
        assert code == 0 and doc["metrics"]["braking_time"] is None, err
        assert "had not stopped at --t-end" in doc["undefined"]["braking_time"]


def test_every_metric_a_car_run_leaves_undefined_says_why():
    # the standard brake never damps its elastic mode to 5 % before the stop: decay_time
    # is n/a with that reason, not a bare n/a; every other None metric has a reason too
    code, out, err, _ = run(["simulate", "car-standard", "--json"])
    doc = json.loads(out)
    assert code == 0, err
    m, why = doc["metrics"], doc["undefined"]
    assert m["decay_time"] is None and "stays above 5 %" in why["decay_time"]
    assert {k for k, v in m.items() if v is None} == set(why)
    code, out, _, _ = run(["simulate", "car-standard"])
    assert "decay_time        n/a (the elastic-mode amplitude" in out


@pytest.mark.parametrize("setting", ["Q=30 t", "v=0.5", "eta_M=0.7", "J_1=5", "J_1u=3"])
def test_closed_form_refuses_an_input_no_relation_reads(setting):
    name = setting.split("=")[0]
    refused(["closed-form", "--set", setting], f"parameter {name} =", "no relation")


def test_closed_form_takes_what_its_relations_read():
    code, out, _, _ = run(["closed-form", "--set", "T_R=100", "--json"])
    assert code == 0 and json.loads(out)["changed"] == ["T_R"]


@pytest.mark.parametrize(
    "setting, words",
    [
        ("omega=25 Bq", ["radioactivity"]),
        ("omega=3 MBq", ["radioactivity"]),
        ("omega=1e-9 Ci", ["radioactivity"]),
        ("mu=0.2 count", ["counts"]),
        ("mu=6 dB", ["logarithmic"]),
        ("T_R=3 Gy", ["radiation dose"]),
        ("omega=9 baud", ["information"]),
        ("omega=500 1/min", ["DIN and GOST", "500 rpm", "52.36 rad/s"]),
        ("omega=2 1/h", ["revolutions or radians per h"]),
    ],
)
def test_units_of_another_kind_are_refused(setting, words):
    refused(["closed-form", "--set", setting], *words)


def test_rpm_and_per_second_are_read_as_written():
    code, out, _, _ = run(["closed-form", "--set", "omega=500 rpm", "--json"])
    assert json.loads(out)["parameters"]["omega"] == pytest.approx(500 * 2 * np.pi / 60)
    code, out, _, _ = run(["closed-form", "--set", "omega=60 1/s", "--json"])
    assert json.loads(out)["parameters"]["omega"] == 60.0


def test_k_is_in_newton_per_metre_to_the_n():
    code, out, err, _ = run(
        ["simulate", "disc-brake", "--set", "n=1", "--set", "k=20 N/um", "--t-end", "0.3", "--json"]
    )
    doc = json.loads(out)
    assert code == 0, err
    assert doc["parameters"]["k"] == pytest.approx(2e7) and doc["units"]["k"] == "N/m**1"
    code, out, _, _ = run(
        ["simulate", "disc-brake", "--set", "n=1", "--set", "k=2e7 N/m", "--t-end", "0.3"]
    )
    assert "k* = 2.000e7 N/m¹" in out
    refused(
        ["simulate", "disc-brake", "--set", "n=1", "--set", "k=3e9 N/m**1.5"],
        "parameter k",
        "N/m**1",
    )


def test_k_in_a_parameter_file_follows_the_file_s_n(tmp_path):
    f = tmp_path / "soft.toml"
    f.write_text('[parameters]\nk = "2e4 N/mm"\nn = 1\n')
    code, out, err, _ = run(["simulate", "disc-brake", "--params", f, "--t-end", "0.3", "--json"])
    assert code == 0 and json.loads(out)["parameters"]["k"] == pytest.approx(2e7), err


# --- 5. the Python API answers like the CLI -----------------------------------------------
ID = "B.closed.friction-radius"


def _want():
    from brakelab.exercises import REGISTRY, _builtin

    _builtin()
    return float(REGISTRY[ID].expected())


@pytest.mark.parametrize(
    "answer",
    [
        lambda w: np.array(w),
        lambda w: np.float32(w),
        lambda w: np.float64(w),
        lambda w: Decimal(repr(w)),
        lambda w: Fraction(w),
        lambda w: np.array([w])[0],
    ],
)
def test_check_accepts_every_real_number_type(answer):
    from brakelab.exercises import check

    v = check(ID, answer(_want()))
    assert v and str(v).startswith("right")


@pytest.mark.parametrize(
    "answer, unit, words",
    [
        (10**500, None, ["too large"]),
        (-(10**401), None, ["too large"]),
        (Decimal("1e999"), None, ["too large"]),
        (0.5, 7, ["unit=7 is not a unit"]),
        (0.5, ["m"], ["is not a unit"]),
        (2 + 1j, None, ["complex"]),
        (False, None, ["truth value"]),
        (np.ones(3), None, ["array of shape (3,)"]),
        ({"a": 1}, None, ["dict"]),
        (float("nan"), None, ["not a finite number"]),
    ],
)
def test_check_refuses_in_one_line_with_what_it_expects(answer, unit, words):
    from brakelab.exercises import check

    v = check(ID, answer, unit=unit)
    assert not v and "\n" not in str(v) and "answer with a number" in str(v)
    for w in words:
        assert w in str(v), str(v)


@pytest.mark.parametrize("exercise_id", [5, None, ["B"], 3.5])
def test_check_with_an_id_that_is_not_text(exercise_id):
    from brakelab.exercises import check

    v = check(exercise_id, 1.0)
    assert not v and "must be text" in str(v) and "\n" not in str(v)


@pytest.mark.parametrize("path", [5, None, b"p.toml", ["p.toml"], 2.5, object()])
def test_check_file_of_anything_prints_one_line(path, capsys):
    from brakelab.classroom import check_file

    assert check_file(path) is False
    out = capsys.readouterr().out
    assert out.count("\n") == 1 and "check_file expects the path" in out


def test_check_file_with_a_model_that_is_not_text(tmp_path, capsys):
    from brakelab.classroom import check_file

    f = tmp_path / "p.toml"
    f.write_text("[parameters]\nmu = 0.3\n")
    assert check_file(f, model=3) is False
    assert "model must be the name" in capsys.readouterr().out


# --- 6. documentation and behaviour agree -------------------------------------------------
def test_study_n_help_says_the_estimate_bounds_it():
    from brakelab.cli import build_parser

    text = " ".join(
        build_parser()._subparsers._group_actions[0].choices["study"].format_help().split()
    )
    assert "100000" in text and "4 h of work" in text and "estimate" in text
