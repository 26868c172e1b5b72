"""The ``brakelab`` command: thin, over the package.

    brakelab [--debug] COMMAND ...
    brakelab reproduce [--out DIR] [--json] [--only PREFIX] [--check | --record]
                       [--expected FILE] [--jobs N]
    brakelab closed-form [--case NAME] [--params FILE] [--set NAME=VALUE ...] [--json]
    brakelab simulate MODEL [--params FILE] [--set NAME=VALUE ...] [--t-end S]
                            [--csv FILE] [--json]
    brakelab models
    brakelab study drum-tolerance [--n N] [--seed S] [--executor serial|local]
                                  [--scheduler ADDRESS] [--json] [--out DIR]
    brakelab lab [--dir WORKSPACE] [--reset] [--port N] [--no-browser] [--dry-run]
    brakelab check-params FILE [--model NAME]

Exit status (:mod:`brakelab.errors`):

- 0: the command ran to the end (also when its output pipe closed early);
- 1: only ``reproduce --check``: a claim's status or basis differs from the committed
  record ``data/expected_claims.toml`` (``reproduce`` itself exits 0 once the report is
  written, whatever the claims' statuses);
- 2: bad input: one line on stderr naming the parameter or path, the value, the unit
  and what is allowed (also a run the inputs make impossible: the car or a brake that
  does not stop in a run without ``--t-end``, a contact too stiff for the solver's
  budget, a result that is not physical; with ``--t-end`` a run that has not stopped
  is shown, its braking time ``n/a`` with the reason);
- 3: an internal error (a bug): one line saying so and how to report it; the
  traceback only with ``--debug``.

Output paths (``--csv``, ``--out``, ``--dir``) are checked before the work starts, and
every file is written atomically (a reader never sees it half-written).
"""

from __future__ import annotations

import argparse
import math
import os
import subprocess
import sys
import traceback
import warnings
from pathlib import Path

from brakelab.errors import (
    EXIT_BAD_INPUT,
    EXIT_BUG,
    EXIT_OK,
    REPORT_BUGS,
    BrakelabError,
    DataFileError,
    ParameterError,
    ResultError,
)
from brakelab.jsonio import check_output_dir, check_output_file, dumps
from brakelab.params import load_params, option_type
from brakelab.progress import ClaimProgress
from brakelab.progress import add_arguments as add_progress_flags

EXIT_CODES = (
    "exit status: 0 the command ran to the end; 1 only 'reproduce --check': a "
    "claim's status or basis differs from the record; 2 bad input (one line on "
    "stderr: the parameter or path, "
    "the value, the unit, what is allowed); 3 an internal error (a bug; "
    "--debug shows the traceback)"
)


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit 2, like every other bad input
        self.exit(2, f"brakelab: error: {message}\n")


def _dump(obj) -> str:
    return dumps(obj)


def cmd_reproduce(a) -> int:
    """Run every claim and write the report; exit 0 when it is written, whatever the
    claims' statuses; with ``--check`` exit 1 when a status or basis differs from the
    committed record (``--record`` rewrites it)."""
    from brakelab.report import expected
    from brakelab.report.build import console_lines, write_report
    from brakelab.report.targets import targets

    if a.only and not any(t.startswith(a.only) for t in targets()):
        raise DataFileError(
            f"--only = {a.only!r} matches no claim ID; IDs start with 'A.' "
            "or 'B.' (data/targets.toml)"
        )
    if a.record and (a.only or a.check):
        raise DataFileError(
            "--record rewrites the whole record: it is not allowed with --only or --check"
        )
    out = Path(a.out)
    if out.exists() and not out.is_dir():
        raise DataFileError(f"--out = {out} is a file; give a folder for the report")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise DataFileError(
            f"--out = {out}: cannot make the report folder ({e.strerror}); give a writable folder"
        ) from None
    record = expected.read(a.expected) if a.check else None
    bar = ClaimProgress("reproduce")  # one step per claim, on stderr (see --progress)
    try:
        doc = write_report(
            out,
            only=a.only,
            progress=bar,
            jobs=a.jobs,
            log=lambda m: print(f"brakelab: claim error: {m}", file=sys.stderr),
        )
    finally:
        bar.close()
    if a.json:
        print(_dump(doc))
    else:
        print("\n".join(console_lines(doc, out)))
    if a.record:
        path = expected.write(doc["claims"], a.expected)
        print(
            f"recorded the status and basis of {len(doc['claims'])} claims in {path}",
            file=sys.stderr,
        )
    if record is not None:
        diffs = expected.compare(doc["claims"], record, full=not a.only)
        for d in diffs[:20]:
            print(f"brakelab: check: {d}", file=sys.stderr)
        if len(diffs) > 20:
            print(f"brakelab: check: ... and {len(diffs) - 20} more", file=sys.stderr)
        if diffs:
            print(
                f"brakelab: check failed: {len(diffs)} difference(s) from the record "
                f"{a.expected or expected.record_path()}",
                file=sys.stderr,
            )
            return 1
        print("brakelab: check: every status and basis as recorded", file=sys.stderr)
    return 0


def _load_params(specs, defaults, params_file, sets):
    """The CLI's parameters: ``defaults``, a ``--params`` file, ``--set`` (checked)."""
    return load_params(specs, defaults, params_file, sets)


def cmd_closed_form(a) -> int:
    from brakelab import output
    from brakelab.numeric import closed_form_case as case

    specs = case.SPECS
    defaults = case.defaults(a.case)
    p = _load_params(specs, defaults, a.params, a.set)
    from brakelab.validate import check

    check("closed-form", p, case.check)
    case.refuse_unread(p, output.changed(p, defaults))
    res = _checked_results(case.evaluate(p))
    if a.json:
        print(
            _dump(
                {
                    "model": "closed-form",
                    "case": a.case,
                    "parameters": dict(p),
                    "results": res,
                    "units": output.closed_form_units(p, specs, res),
                    "changed": output.changed(p, defaults),
                }
            )
        )
    else:
        print(output.closed_form_text(a.case, p, specs, res, defaults))
    return 0


def _checked_results(res: dict) -> dict:
    """Closed-form results: each finite and, being a time, force or radius, > 0."""
    for k, v in res.items():
        if not (math.isfinite(v) and v > 0):
            raise ResultError(
                f"closed-form: the result {k} = {v} is not physical (a time, "
                "force, radius or ratio must be a finite number > 0)"
            )
    return res


def cmd_simulate(a) -> int:
    from brakelab import output
    from brakelab.simulate import models

    ms = models()
    if a.model not in ms:
        raise DataFileError(f"unknown model '{a.model}'; known: {', '.join(sorted(ms))}")
    m = ms[a.model]
    defaults = m.defaults()
    p = _load_params(m.specs, defaults, a.params, a.set)
    res = m.checked_run(p, a.t_end)
    if a.csv:
        res.write_csv(a.csv)
    if a.json:
        print(
            _dump(
                {
                    "model": m.name,
                    "case": m.case,
                    "parameters": dict(p),
                    "metrics": res.metrics,
                    "units": output.units(m.specs, m.metric_units, res.metrics, names=p),
                    "undefined": res.info.get("undefined", {}),
                    "changed": output.changed(p, defaults),
                }
            )
        )
    else:
        print(
            output.simulation_text(m, p, res.metrics, defaults, a.t_end, res.info.get("undefined"))
        )
        if a.csv:
            print(f"wrote {a.csv}")
    return 0


def cmd_models(a) -> int:
    from brakelab import output
    from brakelab.simulate import models

    for _, m in sorted(models().items()):
        print(output.model_text(m, m.defaults()))
    return 0


def cmd_lab(a) -> int:
    from brakelab.classroom import lab_command, notebooks_dir, prepare_workspace

    ws = Path(a.dir)
    cmd = lab_command(ws, port=a.port, open_browser=not a.no_browser)
    if a.dry_run:
        src = notebooks_dir()
        print(
            f"would prepare the workspace {ws.resolve()} with the "
            f"{len(list(src.glob('*.ipynb')))} chapters of {src}"
            f"{' (reset to the pristine notebooks)' if a.reset else ''}"
        )
        print("would run: " + " ".join(cmd))
        return 0
    prepare_workspace(ws, reset=a.reset, log=lambda m: print(f"brakelab: {m}"))
    print(f"brakelab: starting JupyterLab in {ws.resolve()} (Ctrl+C to stop)", flush=True)
    try:
        return subprocess.call(cmd, cwd=ws)
    except KeyboardInterrupt:  # pragma: no cover - interactive
        return 0


def cmd_check_params(a) -> int:
    from brakelab.classroom import validate_file

    model, p = validate_file(a.file, a.model)
    print(f"{a.file}: ok for {model}: {len(p)} parameter(s) ({', '.join(sorted(p)) or 'none'})")
    return 0


def cmd_answers(a) -> int:
    """The instructor's answer key: each exercise's expected answer, computed now."""
    from brakelab.exercises import REGISTRY, answer_key, for_chapter

    if a.chapter and not for_chapter(a.chapter):
        chapters = sorted({e.chapter for e in REGISTRY.values()})
        raise ParameterError("--chapter", a.chapter, "", "one of " + ", ".join(chapters))
    rows = answer_key(a.chapter)
    if a.json:
        print(dumps(rows))
        return 0
    for r in rows:
        unit = "" if r["unit"] in ("", "1") else f" {r['unit']}"
        print(
            f"{r['id']} ({r['chapter']}): {r['answer']:.4g}{unit} "
            f"(within {100 * r['rel_tol']:g} %)\n    {r['question']}"
        )
    return 0


def default_jobs() -> int:
    """``reproduce --jobs``'s default: 2 where there are two cores (two heavy results)."""
    return max(1, min(2, os.cpu_count() or 1))


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(
        prog="brakelab",
        description="Reproduce and explore two friction-brake papers.",
        epilog=EXIT_CODES,
    )
    p.add_argument(
        "--debug",
        action="store_true",
        help="show the traceback of an internal error (exit status 3)",
    )
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)

    r = sub.add_parser(
        "reproduce", help="compute every claim; write report.md/json, figures, tables"
    )
    r.add_argument("--out", default="build/reproduction", help="output folder")
    r.add_argument("--json", action="store_true", help="also print report.json to stdout")
    r.add_argument("--only", default=None, help="only IDs starting with this (e.g. B.)")
    r.add_argument(
        "--check",
        action="store_true",
        help="exit 1 if a claim's status or "
        "basis differs from the committed record (data/expected_claims.toml)",
    )
    r.add_argument("--record", action="store_true", help="rewrite that record from this run")
    r.add_argument(
        "--expected",
        default=None,
        metavar="FILE",
        help="the record to check against or write (default: data/expected_claims.toml)",
    )
    r.add_argument(
        "--jobs",
        type=option_type("--jobs", int, 1),
        default=default_jobs(),
        metavar="N",
        help="processes for the heavy results a cold run computes "
        "(the multibody evidence), while the other claims run; 1: all "
        "in this process (default: %(default)s; there are two such results)",
    )
    add_progress_flags(r)
    r.set_defaults(func=cmd_reproduce)

    c = sub.add_parser("closed-form", help="paper B's closed-form relations for one input set")
    c.add_argument(
        "--case",
        default="table3",
        choices=("table3", "table4", "table5"),
        help="the paper's input set to start from",
    )
    c.add_argument("--params", help="TOML parameter file ([parameters] table)")
    c.add_argument(
        "--set",
        action="append",
        metavar="NAME=VALUE",
        help="change one parameter (bare numbers are SI; or give a unit)",
    )
    c.add_argument("--json", action="store_true")
    c.set_defaults(func=cmd_closed_form)

    s = sub.add_parser("simulate", help="simulate one model (see 'brakelab models')")
    s.add_argument("model")
    s.add_argument("--params", help="TOML parameter file ([parameters] table)")
    s.add_argument(
        "--set",
        action="append",
        metavar="NAME=VALUE",
        help="change one parameter (bare numbers are SI; or give a unit)",
    )
    s.add_argument(
        "--t-end",
        type=option_type("--t-end", float, 0, math.inf, "s", lo_open=True),
        default=None,
        metavar="SECONDS",
        help="end time; default: until the brake stops (at most 60 s for a brake, "
        "600 s for the car)",
    )
    s.add_argument("--csv", help="write the time series to this CSV file")
    s.add_argument("--json", action="store_true")
    s.set_defaults(func=cmd_simulate)

    m = sub.add_parser("models", help="list the simulation models and their parameters")
    m.set_defaults(func=cmd_models)

    from brakelab.studies import add_parser as _add_study  # brakelab study ...

    _add_study(sub)

    lab = sub.add_parser(
        "lab",
        help="copy the notebooks into a student workspace and start JupyterLab there (127.0.0.1)",
    )
    lab.add_argument(
        "--dir",
        default="brakelab-workspace",
        metavar="WORKSPACE",
        help="the workspace folder (made if missing; a student's files are kept)",
    )
    lab.add_argument(
        "--reset",
        action="store_true",
        help="restore the pristine notebooks (changed ones are backed up first)",
    )
    lab.add_argument(
        "--port",
        type=option_type("--port", int, 1, 65535),
        default=None,
        help="port 1..65535 (default: JupyterLab's)",
    )
    lab.add_argument("--no-browser", action="store_true", help="do not open a web browser")
    lab.add_argument(
        "--dry-run", action="store_true", help="print what would be run; change nothing"
    )
    lab.set_defaults(func=cmd_lab)

    cp = sub.add_parser("check-params", help="validate a parameter file (units, ranges, keys)")
    cp.add_argument("file", metavar="FILE")
    cp.add_argument(
        "--model",
        default=None,
        help="closed-form or a simulation model (see "
        "'brakelab models'); default: the one the file fits",
    )
    cp.set_defaults(func=cmd_check_params)

    an = sub.add_parser(
        "answers",
        help="the instructor's answer key of the chapters' "
        "exercises (computed now; the student's book does not show it)",
    )
    an.add_argument(
        "--chapter",
        default=None,
        help="one chapter (the notebook's name, e.g. B_multibody_drum); default: all",
    )
    an.add_argument("--json", action="store_true", help="print the key as JSON")
    an.set_defaults(func=cmd_answers)
    return p


#: options that take a value: ``--t-end -inf`` is read as ``--t-end=-inf`` (argparse
#: would take the negative value for an option and answer without it)
VALUE_OPTIONS = (
    "--t-end",
    "--n",
    "--seed",
    "--port",
    "--set",
    "--out",
    "--csv",
    "--dir",
    "--params",
    "--only",
    "--case",
    "--model",
    "--tolerances",
    "--scheduler",
    "--executor",
    "--jobs",
)


def _join_values(argv: list[str]) -> list[str]:
    out, i = [], 0
    while i < len(argv):
        tok = argv[i]
        if (
            tok in VALUE_OPTIONS
            and i + 1 < len(argv)
            and argv[i + 1].startswith("-")
            and argv[i + 1] not in VALUE_OPTIONS
            and not argv[i + 1].startswith("--")
        ):
            out.append(f"{tok}={argv[i + 1]}")
            i += 2
            continue
        out.append(tok)
        i += 1
    return out


def _check_arguments(a) -> None:
    """What can be checked before the work starts: output paths, the claim prefix."""
    cmd = a.command
    if cmd == "simulate" and a.csv is not None:
        check_output_file(a.csv, "--csv")
    elif cmd == "reproduce":
        check_output_dir(a.out, "--out")
        if a.record and a.expected is not None:
            check_output_file(a.expected, "--expected")
        if getattr(a, "only", None) is not None:
            from brakelab.report.targets import targets

            if not a.only.strip():
                raise ParameterError(
                    "--only",
                    repr(a.only),
                    "",
                    "a prefix of a claim ID (e.g. B.table3); leave --only out for every claim",
                )

            ids = list(targets())
            if not any(t.startswith(a.only) for t in ids):
                heads = sorted({".".join(t.split(".")[:2]) for t in ids})
                raise ParameterError(
                    "--only",
                    repr(a.only),
                    "",
                    "a prefix of a claim ID "
                    f"(e.g. {', '.join(heads[:6])}, ...): none starts with it",
                )
    elif cmd == "study":
        if a.out is not None:
            check_output_dir(a.out, "--out")
        if a.scheduler is not None and not a.scheduler.strip():
            raise ParameterError(
                "--scheduler",
                repr(a.scheduler),
                "",
                "a Dask scheduler address such as tcp://127.0.0.1:8786",
            )
    elif cmd == "lab":
        check_output_dir(a.dir, "--dir")


def _one_line(text: str, limit: int = 400) -> str:
    s = " ".join(str(text).split())
    return s if len(s) <= limit else s[:limit] + " ..."


def _quiet_stdout() -> None:
    """After a closed pipe: point stdout at /dev/null so the exit flush stays quiet."""
    try:
        fd = os.open(os.devnull, os.O_WRONLY)
        os.dup2(fd, sys.stdout.fileno())
    except (OSError, ValueError, AttributeError):
        pass


def main(argv=None) -> int:
    """Run one ``brakelab`` command; return its exit status (see the module docstring)."""
    argv = [str(x) for x in (sys.argv[1:] if argv is None else argv)]
    debug = "--debug" in argv  # anywhere on the line, before or after the command
    argv = [x for x in argv if x != "--debug"]
    try:
        parser = build_parser()
    except Exception as e:  # noqa: BLE001 - a parser that cannot be built is a bug
        return _bug(e, debug)
    try:
        a = parser.parse_args(_join_values(argv))
    except SystemExit as e:  # --help (0) or a usage error (2, one line)
        return e.code if isinstance(e.code, int) else EXIT_BAD_INPUT
    with warnings.catch_warnings():
        if not debug:  # numpy/scipy warnings: every result shown is checked instead
            warnings.simplefilter("ignore", RuntimeWarning)
            warnings.simplefilter("ignore", UserWarning)  # scipy's IntegrationWarning
        try:
            _check_arguments(a)
            code = a.func(a)
            sys.stdout.flush()
            return code
        except BrokenPipeError:  # brakelab models | head -n 1
            _quiet_stdout()
            return EXIT_OK
        except BrakelabError as e:
            print(f"brakelab: error: {_one_line(e)}", file=sys.stderr)
            return EXIT_BAD_INPUT
        except KeyboardInterrupt:
            print("brakelab: interrupted", file=sys.stderr)
            return 130
        except OSError as e:
            if e.filename is None:
                return _bug(e, debug)
            print(f"brakelab: error: cannot use {e.filename}: {e.strerror or e}", file=sys.stderr)
            return EXIT_BAD_INPUT
        except Exception as e:  # noqa: BLE001 - every other exception is a bug
            return _bug(e, debug)


def _bug(e: BaseException, debug: bool) -> int:
    if debug:
        traceback.print_exc()
    print(
        f"brakelab: internal error (a bug, not your input): {type(e).__name__}: "
        f"{_one_line(e, 200)}; {REPORT_BUGS}",
        file=sys.stderr,
    )
    return EXIT_BUG


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
