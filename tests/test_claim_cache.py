"""The claim cache (brakelab.report.claim_cache) and the figure cache
(brakelab.plots.render): a kept result is what running again gives, and a change of
its inputs (code, data, matplotlib settings, the figure's content) runs it again."""

import shutil
import subprocess
import sys
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pytest

from brakelab.plots import render
from brakelab.report import build, claim_cache, registry

CHEAP = "B.eq3"  # a closed-form claim that writes a figure (png + svg)


@pytest.fixture
def counted(monkeypatch, tmp_path):
    """A private cache folder and the number of times the claim function of CHEAP runs."""
    monkeypatch.setenv("BRAKELAB_CACHE", str(tmp_path / "cache"))
    monkeypatch.delenv("BRAKELAB_RESULTS", raising=False)
    reg = registry.registered()
    ids, func = reg[CHEAP]
    calls = []

    def counting(ctx, _f=func):
        calls.append(1)
        return _f(ctx)

    counting.__module__, counting.__qualname__ = func.__module__, func.__qualname__
    for i in ids:
        monkeypatch.setitem(registry._CLAIMS, i, (ids, counting))
    return calls


def _run(out):
    rows = build.run_claims(out, ids={CHEAP})
    files = {p.relative_to(out).as_posix(): p.read_bytes() for p in out.rglob("*") if p.is_file()}
    return rows, files


def test_kept_result_is_the_computed_one(counted, tmp_path):
    rows1, files1 = _run(tmp_path / "a")
    assert counted == [1] and any(f.endswith(".png") for f in files1)
    rows2, files2 = _run(tmp_path / "b")
    assert counted == [1], "the second run ran the claim again"
    assert rows2 == rows1 and files2 == files1  # the same rows, the same file bytes


def test_a_changed_data_file_runs_the_claim_again(counted, tmp_path, monkeypatch):
    from brakelab import data

    _run(tmp_path / "a")
    copy = tmp_path / "data"
    shutil.copytree(data.data_dir(), copy)
    f = sorted(copy.rglob("*.toml"))[0]
    f.write_text(f.read_text() + "\n# changed\n")
    monkeypatch.setattr(data, "data_dir", lambda: copy)
    monkeypatch.setattr(claim_cache, "_code_key", claim_cache._code_key.__wrapped__)
    _run(tmp_path / "b")
    assert counted == [1, 1]


def test_changed_settings_or_source_change_the_key(counted, monkeypatch):
    import matplotlib

    func = registry.registered()[CHEAP][1]
    with build._report_style():
        k0 = claim_cache.entry_path(func)
        with matplotlib.rc_context({"lines.linewidth": 3.0}):
            assert claim_cache.entry_path(func) != k0  # drawn otherwise: run again
        assert claim_cache.entry_path(func, ("png",)) != k0  # other formats
        monkeypatch.setattr(claim_cache, "_code_key", lambda m: "edited")
        assert claim_cache.entry_path(func) != k0  # its module's source changed


def test_cache_off_corrupt_entry_and_raising_claim(counted, tmp_path, monkeypatch):
    func = registry.registered()[CHEAP][1]
    _run(tmp_path / "a")
    with build._report_style():
        path = claim_cache.entry_path(func)
    path.write_bytes(b"not a pickle")
    _run(tmp_path / "b")
    assert counted == [1, 1]  # corrupt: run again, rewritten
    _run(tmp_path / "c")
    assert counted == [1, 1]
    monkeypatch.setenv("BRAKELAB_RESULTS", "off")
    assert claim_cache.entry_path(func) is None
    _run(tmp_path / "d")
    assert counted == [1, 1, 1]
    monkeypatch.delenv("BRAKELAB_RESULTS")
    ids = registry.registered()[CHEAP][0]

    def raising(ctx):
        raise RuntimeError("broken")

    raising.__module__, raising.__qualname__ = "probe_module_x", "raising"
    for i in ids:
        monkeypatch.setitem(registry._CLAIMS, i, (ids, raising))
    sys.modules.setdefault("probe_module_x", sys.modules[__name__])
    rows = build.run_claims(tmp_path / "e", ids={CHEAP})
    assert rows[0]["status"] == "fail" and "raised" in rows[0]["note"]
    with build._report_style():
        assert not claim_cache.entry_path(raising).exists()  # a failure is not kept


def _figure(y):
    fig, ax = plt.subplots(layout="constrained")
    ax.plot(np.linspace(0, 1, 50), y, label="curve")
    ax.set_xlabel("t [s]")
    ax.legend()
    return fig


def test_figure_cache_gives_savefig_bytes(tmp_path, monkeypatch):
    import io

    monkeypatch.setenv("BRAKELAB_CACHE", str(tmp_path / "cache"))
    monkeypatch.delenv("BRAKELAB_RESULTS", raising=False)
    y = np.sin(np.linspace(0, 3, 50))
    specs = [("png", {"dpi": 60, "metadata": {"Software": None}})]
    before = dict(render.STATS)
    first = render.render(_figure(y), specs)[0]
    kept = render.render(_figure(y), specs)[0]
    assert render.STATS["miss"] == before["miss"] + 1 and render.STATS["hit"] == before["hit"] + 1
    buf = io.BytesIO()
    _figure(y).savefig(buf, format="png", dpi=60, metadata={"Software": None})
    assert first == kept == buf.getvalue()
    k = render.figure_key(_figure(y), specs)
    assert render.figure_key(_figure(y * 1.001), specs) != k  # other data
    assert render.figure_key(_figure(y), [("png", {"dpi": 61})]) != k  # other arguments
    monkeypatch.setenv("BRAKELAB_CACHE", "off")
    assert render.render(_figure(y), specs)[0] == first


def test_figure_key_is_the_same_in_another_process():
    # a transform's links to its parents pickle as memory addresses: left out of the key
    code = (
        "import matplotlib; matplotlib.use('Agg'); import numpy as np, sys; "
        "sys.path.insert(0, 'tests'); from test_claim_cache import _figure; "
        "from brakelab.plots.render import figure_key; "
        "print(figure_key(_figure(np.sin(np.linspace(0, 3, 50))), [('png', {})]))"
    )
    root = Path(__file__).resolve().parents[1]
    keys = {
        subprocess.run(
            [sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=root
        ).stdout.strip()
        for _ in range(2)
    }
    assert len(keys) == 1 and None not in keys and "None" not in keys
