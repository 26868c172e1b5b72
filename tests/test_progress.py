"""Progress bars: when they show, that they move, and that every long job reports to one."""

import io
import time

import pytest

from brakelab import progress
from brakelab.cli import main


@pytest.fixture(autouse=True)
def automatic(monkeypatch):
    """Each test starts with the automatic choice and no BRAKELAB_PROGRESS."""
    monkeypatch.delenv("BRAKELAB_PROGRESS", raising=False)
    progress.configure(None)
    yield
    progress.configure(None)


class _Terminal(io.StringIO):
    def isatty(self):
        return True


def test_when_a_bar_shows(monkeypatch):
    assert progress.enabled(stream=io.StringIO()) is False  # a pipe or a file
    assert progress.enabled(stream=_Terminal()) is True  # a terminal
    monkeypatch.setenv("BRAKELAB_PROGRESS", "1")
    assert progress.enabled(stream=io.StringIO()) is True
    monkeypatch.setenv("BRAKELAB_PROGRESS", "0")
    assert progress.enabled(stream=_Terminal()) is False
    progress.configure(True)  # --progress beats the env
    assert progress.enabled(stream=io.StringIO()) is True
    progress.configure(False)  # --no-progress
    assert progress.enabled(stream=_Terminal()) is False
    assert progress.enabled(True, stream=io.StringIO()) is True  # the caller beats all


def test_bar_draws_on_its_stream_and_hides_when_off():
    out = io.StringIO()
    with progress.bar(3, "demo job", unit="step", show=True, file=out) as b:
        for _ in range(3):
            b.update()
        assert b.n == 3
    text = out.getvalue()
    assert "demo job" in text and "step" in text
    hidden = progress.bar(3, "demo job", show=False)
    assert not isinstance(hidden, progress.Bar)
    hidden.update(2)
    hidden.close()


def test_the_clock_moves_without_a_step(monkeypatch):
    """An open bar is redrawn every TICK even when no step finishes (a long claim)."""
    monkeypatch.setattr(progress, "TICK", 0.05)
    out = io.StringIO()
    b = progress.bar(10, "slow step", show=True, file=out)
    try:
        first = out.getvalue().count("\r")
        deadline = time.monotonic() + 10  # generous: the machine may be busy
        while out.getvalue().count("\r") < first + 2 and time.monotonic() < deadline:
            time.sleep(0.02)
        assert out.getvalue().count("\r") >= first + 2, out.getvalue()
        assert b.n == 0
    finally:
        b.close()


def test_track_yields_everything():
    assert list(progress.track(iter("abc"), "letters", total=3, show=True)) == ["a", "b", "c"]
    assert list(progress.track([1, 2], "numbers", show=False)) == [1, 2]


def test_claim_hook_follows_run_claims(tmp_path, capsys):
    from brakelab.report.build import run_claims

    calls = []
    rows = run_claims(tmp_path, only="B.eq1", progress=lambda *a: calls.append(a))
    assert rows and calls
    total = calls[0][1]
    assert [c[0] for c in calls] == list(range(1, total + 1))  # once per claim, in order
    assert all(c[1] == total for c in calls)
    assert all(c[2].startswith("B.eq1") for c in calls)
    assert {c[2] for c in calls} <= {r["id"] for r in rows}
    # the bar the CLI passes: shown, it names the claim and counts claims
    hook = progress.ClaimProgress("reproduce", show=True)
    for c in calls:
        hook(*c)
    err = capsys.readouterr().err
    assert "reproduce" in err and "claim" in err and f"/{total}" in err


def test_reproduce_flags(tmp_path, capsys):
    args = ["reproduce", "--out", str(tmp_path), "--only", "B.eq2"]
    assert main(args + ["--progress"]) == 0
    assert "reproduce:" in capsys.readouterr().err
    assert main(args + ["--no-progress"]) == 0
    assert "reproduce:" not in capsys.readouterr().err
    assert main(args) == 0  # automatic: stderr here is not a terminal
    assert "reproduce:" not in capsys.readouterr().err
    try:  # one or the other (argparse's exit, or main's)
        code = main(args + ["--progress", "--no-progress"])
    except SystemExit as e:
        code = e.code
    assert code == 2 and "not allowed with" in capsys.readouterr().err


# --- the study counts samples, also those done in worker processes ---------------------------
def slow_sample(p):
    """A study model slow enough for a bar to see single samples (module level: picklable)."""
    time.sleep(0.1)
    return {"y": 2 * p["x"]}


def _counts(err: str, n: int) -> set:
    import re

    return {int(m) for m in re.findall(rf"(\d+)/{n} \[", err)}


@pytest.mark.parametrize("executor", ["serial", "local"])
def test_study_counts_single_samples(executor, capsys):
    """One chunk holds all 10 samples: a bar counting chunks would jump from 0 to 10."""
    from brakelab.studies import Tolerance, run_study

    r = run_study(
        slow_sample,
        [Tolerance("x", 1.0, 0.1)],
        n=10,
        seed=2,
        executor=executor,
        chunk=10,
        progress=True,
    )
    assert r.outputs["y"].tolist() == (2 * r.inputs[:, 0]).tolist()
    seen = _counts(capsys.readouterr().err, 10)
    assert seen & set(range(1, 10)), seen  # some count between 0 and 10 was drawn


def test_worker_queue_counts_every_sample():
    import multiprocessing

    import numpy as np

    from brakelab import studies

    q = multiprocessing.SimpleQueue()
    studies._count_into(q)
    try:
        out = studies._evaluate_chunk(lambda p: {"y": p["x"]}, ["x"], {}, np.ones((4, 1)))
    finally:
        studies._count_into(None)
    assert len(out) == 4 and studies._drain(q) == 4 and studies._drain(q) == 0


def test_frame_sets_report_their_frames(tmp_path, monkeypatch, capsys):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from brakelab.frames import FrameSet, Slider, write_frames

    monkeypatch.setenv("BRAKELAB_CACHE", str(tmp_path / "cache"))

    def figure(a):
        fig, ax = plt.subplots(figsize=(2, 1.5))
        ax.plot([0, 1], [0, a])
        return fig

    progress.configure(True)
    fs = FrameSet("progress-test", "a test", figure, [Slider("a", "a", [1, 2, 3])])
    m = write_frames(fs, tmp_path / "out")
    assert m["name"] == "progress-test"
    assert len(list((tmp_path / "out" / fs.name).glob("*.png"))) == 3
    err = capsys.readouterr().err
    assert "frames progress-test" in err and "/3" in err


def failing_sample(p):
    raise ValueError("a sample that fails")


def test_a_failing_study_closes_its_bar():
    import threading

    from brakelab.studies import Tolerance, run_study

    def tickers():
        return [t for t in threading.enumerate() if t.name == "brakelab-progress"]

    before = len(tickers())
    with pytest.raises(ValueError, match="a sample that fails"):
        run_study(
            failing_sample,
            [Tolerance("x", 1.0, 0.1)],
            n=3,
            seed=1,
            executor="serial",
            progress=True,
        )
    assert len(tickers()) == before  # no clock left ticking
