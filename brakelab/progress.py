"""Progress bars for long work: ``reproduce``, ``study``, frame sets, sweeps.

One place decides whether a bar is shown and how it looks; every long loop of brakelab
asks here. A bar is drawn with tqdm on stderr (stdout stays clean for ``--json`` and
pipes) when

- the caller says so (``show=True`` / ``show=False``), else
- the command line said so (``--progress`` / ``--no-progress``, :func:`configure`), else
- the environment says so (``BRAKELAB_PROGRESS=1`` or ``0``), else
- stderr is a terminal.

A notebook kernel's stderr is not a terminal, so the stored notebook outputs never hold
a bar. While a bar is open its clock is redrawn every :data:`TICK` seconds even when no
step finishes (a claim or a chunk of samples can take longer than that), so a running
job always shows that it is alive::

    >>> from brakelab import progress
    >>> with progress.bar(3, "demo", show=False) as b:   # hidden: does nothing
    ...     for _ in range(3):
    ...         b.update()
    >>> list(progress.track(range(3), "demo", show=False))
    [0, 1, 2]
"""

from __future__ import annotations

import argparse
import os
import sys
import threading
from collections.abc import Iterable, Iterator

#: seconds between redraws of an open bar's clock
TICK = 1.0
#: the command line's choice (``None``: automatic); see :func:`configure`
_CHOICE: bool | None = None


def configure(show: bool | None) -> None:
    """Set the process-wide choice: ``True`` always, ``False`` never, ``None`` automatic."""
    global _CHOICE
    _CHOICE = None if show is None else bool(show)


def enabled(show: bool | None = None, stream=None) -> bool:
    """Would a bar be shown? (the rules of the module docstring, in that order)"""
    if show is not None:
        return bool(show)
    if _CHOICE is not None:
        return _CHOICE
    env = os.environ.get("BRAKELAB_PROGRESS", "").strip().lower()
    if env in ("1", "true", "yes", "on"):
        return True
    if env in ("0", "false", "no", "off"):
        return False
    stream = sys.stderr if stream is None else stream
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError):  # no isatty, or a closed stream
        return False


class _Hidden:
    """What :func:`bar` returns when no bar is shown: every call does nothing."""

    n = 0
    total = None

    def update(self, k: int = 1) -> None:
        self.n += k

    def set_postfix_str(self, s: str = "", refresh: bool = True) -> None:
        pass

    def set_description_str(self, s: str = "", refresh: bool = True) -> None:
        pass

    def reset(self, total=None) -> None:
        self.n, self.total = 0, total

    def refresh(self) -> None:
        pass

    def close(self) -> None:
        pass

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


class Bar(_Hidden):
    """A tqdm bar on ``file`` (default stderr) whose clock moves every :data:`TICK` s."""

    def __init__(
        self, total: int | None, desc: str, unit: str = "it", file=None, tick: float | None = None
    ):
        from tqdm import tqdm  # the plain terminal bar (never the notebook widget)

        self._bar = tqdm(
            total=total,
            desc=desc,
            unit=unit,
            file=file or sys.stderr,
            leave=False,
            dynamic_ncols=True,
            mininterval=0.2,
            smoothing=0.1,
        )
        self._stop = threading.Event()
        self._ticker = threading.Thread(
            target=self._tick, args=(tick or TICK,), name="brakelab-progress", daemon=True
        )
        self._ticker.start()

    def _tick(self, every: float) -> None:
        while not self._stop.wait(every):
            try:
                self._bar.refresh()
            except Exception:  # noqa: BLE001 - a closed stream must not kill the work
                return

    @property
    def n(self) -> int:
        return self._bar.n

    @property
    def total(self):
        return self._bar.total

    def update(self, k: int = 1) -> None:
        self._bar.update(k)

    def set_postfix_str(self, s: str = "", refresh: bool = True) -> None:
        self._bar.set_postfix_str(s, refresh=refresh)

    def set_description_str(self, s: str = "", refresh: bool = True) -> None:
        self._bar.set_description_str(s, refresh=refresh)

    def reset(self, total=None) -> None:
        self._bar.reset(total=total)

    def refresh(self) -> None:
        self._bar.refresh()

    def close(self) -> None:
        if not self._stop.is_set():
            self._stop.set()
            self._ticker.join(timeout=2 * TICK)
            self._bar.close()


def bar(
    total: int | None, desc: str, unit: str = "it", show: bool | None = None, file=None
) -> _Hidden:
    """A progress bar of ``total`` steps (``None``: unknown), or a silent stand-in.

    Use it as a context manager (or call ``close()``); ``update(k)`` advances it by
    ``k`` steps, ``set_postfix_str(text)`` names what is being done.
    """
    if not enabled(show, file):
        return _Hidden()
    return Bar(total, desc, unit, file)


def track(
    iterable: Iterable,
    desc: str,
    total: int | None = None,
    unit: str = "it",
    show: bool | None = None,
) -> Iterator:
    """Iterate over ``iterable`` with a bar that advances once per item (a sweep)."""
    if total is None:
        try:
            total = len(iterable)  # type: ignore[arg-type]
        except TypeError:
            total = None
    with bar(total, desc, unit, show) as b:
        for item in iterable:
            yield item
            b.update()


class ClaimProgress:
    """The reproduction report's hook: ``progress(done, total, claim_id)`` once per claim.

    Pass an instance as ``progress=`` to :func:`brakelab.report.build.run_claims`; the
    bar opens at the first call (when the number of claims is known), shows the claim
    just finished, and closes with :meth:`close` (or when the last claim is done).
    """

    def __init__(self, desc: str = "reproduce", show: bool | None = None):
        self.desc, self.show = desc, show
        self._bar: _Hidden | None = None

    def __call__(self, done: int, total: int, claim_id: str) -> None:
        if self._bar is None:
            self._bar = bar(total, self.desc, unit="claim", show=self.show)
        self._bar.set_postfix_str(str(claim_id), refresh=False)
        self._bar.update(done - self._bar.n)
        if done >= total:
            self.close()

    def close(self) -> None:
        if self._bar is not None:
            self._bar.close()


class _Flag(argparse.Action):
    """``--progress`` / ``--no-progress``: sets :func:`configure` when parsed."""

    def __call__(self, parser, namespace, values, option_string=None):
        setattr(namespace, self.dest, self.const)
        configure(self.const)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Add ``--progress`` and ``--no-progress`` to a (sub)command's parser.

    Building the parser resets the choice to automatic (a fresh command line each time
    ``brakelab.cli.main`` runs); parsing either flag then sets it for the whole process.
    """
    configure(None)
    g = parser.add_mutually_exclusive_group()
    g.add_argument(
        "--progress",
        dest="progress",
        action=_Flag,
        nargs=0,
        const=True,
        default=None,
        help="show a progress bar on stderr (default: only when stderr is a terminal)",
    )
    g.add_argument(
        "--no-progress",
        dest="progress",
        action=_Flag,
        nargs=0,
        const=False,
        help="never show a progress bar",
    )
