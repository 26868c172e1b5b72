"""Errors that reach the user as one clear line, and the command line's exit codes.

Every error raised on purpose by brakelab derives from :class:`BrakelabError`;
the CLI prints ``str(error)`` on one line and exits with status 2
(:data:`EXIT_BAD_INPUT`). Anything else that escapes is a bug: one line saying so,
exit status 3 (:data:`EXIT_BUG`), the traceback only with ``--debug``.

Exit codes of ``brakelab``:

- 0 (:data:`EXIT_OK`): the command ran to the end (also when its output pipe was
  closed early, ``brakelab models | head -n 1``);
- 1 (:data:`EXIT_CLAIM_CHANGED`): only ``brakelab reproduce`` uses it, for a claim
  that fails or (with ``--check``) changed its recorded status;
- 2 (:data:`EXIT_BAD_INPUT`): bad input (a parameter, unit, file, path, option), or
  a run the inputs make impossible (a brake that cannot stop within the time
  budget, a result that is not physical); one line on stderr;
- 3 (:data:`EXIT_BUG`): an internal error of brakelab (a bug); one line on stderr.
"""

from __future__ import annotations

EXIT_OK = 0
EXIT_CLAIM_CHANGED = 1
EXIT_BAD_INPUT = 2
EXIT_BUG = 3

#: where a bug is reported (printed with exit status 3)
REPORT_BUGS = (
    "please report it with the command line and the output of the same "
    "command with --debug to the brakelab maintainers (the project's issue "
    "tracker)"
)


class BrakelabError(Exception):
    """Base class of the errors brakelab raises on purpose."""

    def __str__(self) -> str:  # always one line
        return " ".join(super().__str__().split())


class ParameterError(BrakelabError, ValueError):
    """A parameter value, unit or file that brakelab cannot accept.

    Parameters
    ----------
    name : str
        The parameter's name as the papers write it (``J``, ``mu``, ``R_o``).
    value : object
        The offending value, as given.
    unit : str
        The unit the value was given in (or expected in), e.g. ``"kg*m**2"``.
    allowed : str
        What is allowed, e.g. ``"> 0 kg*m**2"``.
    where : str, optional
        Where the value came from (a file and key, or ``--set``).
    """

    def __init__(self, name, value, unit="", allowed="", where=""):
        self.name, self.value, self.unit, self.allowed, self.where = (
            name,
            value,
            unit,
            allowed,
            where,
        )
        u = f" {unit}" if unit and unit not in ("1", "dimensionless") else ""
        loc = f" ({where})" if where else ""
        msg = f"parameter {name} = {_short(value)}{u}{loc} is not allowed: {allowed}"
        super().__init__(msg)


def _short(value, limit: int = 60) -> str:
    """``value`` as text, cut to ``limit`` characters (a 500-digit number stays readable)."""
    s = " ".join(str(value).split())
    return s if len(s) <= limit else s[: limit - 15] + f"... ({len(s)} chars)"


class DataFileError(BrakelabError, ValueError):
    """A data or parameter file that is malformed (not TOML, unknown key, ...)."""


class OutputPathError(BrakelabError, OSError):
    """An output path that cannot be written (missing folder, a file in the way, ...)."""


class SolverError(BrakelabError, RuntimeError):
    """A numeric solver that did not converge or did not reach its event."""


class BudgetError(SolverError):
    """A simulation that would spend more than its time budget (simulated span, solver
    steps, right-hand-side evaluations) for the inputs given."""


class ResultError(SolverError):
    """A result that cannot be physical (non-finite, or of an impossible sign)."""


class NoStopError(BrakelabError, ValueError):
    """The brake cannot stop the load (braking torque not above the load torque)."""
