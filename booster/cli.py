"""`booster` command line. Each subcommand is one module in ``booster/commands/`` defining

    NAME: str            the subcommand
    HELP: str            one-line description
    add_arguments(p)     argparse options (every option has a help text)
    run(args) -> int     the work; heavy imports inside

A :class:`booster.errors.UserError` or an ``OSError`` (a missing file, a full disk, a read-only folder, no
permission; also when raised in a Ray worker) ends the command with a one-line message naming the path and
the cause, and exit status 2; no traceback for user errors. ``BOOSTER_DEBUG=1`` shows tracebacks.
"""

from __future__ import annotations

import argparse
import importlib
import logging
import os
import pkgutil
import sys

# OpenMP threads that spin while waiting make torch many times slower whenever another process (a Ray
# worker, a data loader) shares the cores; passive waiting costs nothing measurable on an idle machine.
# Set before torch is imported (commands import it lazily); Ray workers inherit it.
os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
# A Ray Data stage that fails raises its own exception (a StorageError for a full disk, a DataError for bad
# input) instead of Ray's generic "UDF failed" wrapper, whose cause does not survive the trip from the worker;
# the error boundary below can then print it as one line. Read when ray.data is first imported.
os.environ.setdefault("RAY_DATA_RAISE_ORIGINAL_MAP_EXCEPTION", "1")

import booster.commands as commands_pkg
from booster.errors import UserError


def _command_modules():
    mods = []
    for info in sorted(pkgutil.iter_modules(commands_pkg.__path__), key=lambda m: m.name):
        if info.name.startswith("_"):
            continue
        mods.append(importlib.import_module(f"booster.commands.{info.name}"))
    return sorted(mods, key=lambda m: m.NAME)


def build_parser() -> argparse.ArgumentParser:
    from booster import __version__

    parser = argparse.ArgumentParser(
        prog="booster",
        description="BooSTer: stereo data generation (DiffMFS), mixed-source training and zero-shot evaluation.",
    )
    parser.add_argument("--version", action="version", version=f"booster {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for mod in _command_modules():
        p = sub.add_parser(mod.NAME, help=mod.HELP, description=getattr(mod, "DESCRIPTION", mod.HELP))
        mod.add_arguments(p)
        p.set_defaults(_run=mod.run)
    return parser


#: Ray Data's executor logs a failed stage's exception with its traceback before re-raising it to the command,
#: which this module then prints as one line; the executor's record keeps the exception as one line instead
RAY_DATA_ERROR_LOGGER = "ray.data._internal.execution.streaming_executor_state"


#: Ray Data's exception boundary logs an error that a stage raised as itself (above) as if Ray were at fault ("open
#: an issue", then the traceback); for an error the CLI prints as one line that is noise, so it is dropped
RAY_DATA_BOUNDARY_LOGGER = "ray.data.exceptions"


class _DropUserFacing(logging.Filter):
    """Drops the boundary's records while it handles a user-facing error (:func:`user_facing_cause`); a Ray bug
    keeps its traceback."""

    def filter(self, record: logging.LogRecord) -> bool:
        err = record.exc_info[1] if record.exc_info else sys.exc_info()[1]  # logged inside its `except` block
        return err is None or user_facing_cause(err) is None


class _ExceptionAsOneLine(logging.Filter):
    def filter(self, record: logging.LogRecord) -> bool:
        if record.exc_info and record.exc_info[1] is not None:
            err = record.exc_info[1]
            first = (str(getattr(err, "cause", None) or err).strip().splitlines() or [""])[-1]
            record.msg = f"{record.getMessage()} ({type(err).__name__}: {first[:300]})"
            record.args, record.exc_info, record.exc_text = None, None, None
        return True


def main(argv: list[str] | None = None) -> int:
    if not os.environ.get("BOOSTER_DEBUG"):
        one_line = logging.getLogger(RAY_DATA_ERROR_LOGGER)
        if not any(isinstance(f, _ExceptionAsOneLine) for f in one_line.filters):
            one_line.addFilter(_ExceptionAsOneLine())
        boundary = logging.getLogger(RAY_DATA_BOUNDARY_LOGGER)
        if not any(isinstance(f, _DropUserFacing) for f in boundary.filters):
            boundary.addFilter(_DropUserFacing())
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "_run", None):
        parser.print_help()
        return 2
    try:
        rc = args._run(args)
        return int(rc or 0)
    except KeyboardInterrupt:
        print(f"booster {args.command}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # the reader of stdout went away (`| head`): nothing more to say
        sys.stdout = open(os.devnull, "w")  # noqa: SIM115 - replaces the closed stdout until exit
        return 1
    except Exception as err:
        cause = user_facing_cause(err)
        if cause is None or os.environ.get("BOOSTER_DEBUG"):
            raise
        msg = describe_error(cause).strip().splitlines()
        print(f"booster {args.command}: error: {msg[0] if msg else type(cause).__name__}", file=sys.stderr)
        for extra in msg[1:6]:
            print(f"  {extra}", file=sys.stderr)
        return 2


def user_facing_cause(err: BaseException) -> BaseException | None:
    """The error to show the user as one line, or None for a bug (a traceback): ``err`` itself when it is a
    :class:`UserError` or an ``OSError`` (a missing file, a full disk, a read-only folder, no permission),
    else the first such error among its explicit causes (``raise ... from err``; an exception re-raised by Ray
    from a worker carries the worker's exception as ``cause``). An error raised *while handling* an OSError
    (``__context__``) is a bug and keeps its traceback."""
    seen: set[int] = set()
    todo: list[BaseException | None] = [err]
    while todo:
        e = todo.pop(0)
        if e is None or id(e) in seen:
            continue
        seen.add(id(e))
        inner = getattr(e, "cause", None)
        if isinstance(inner, BaseException):  # a wrapper (Ray's RayTaskError, whose text is the worker's
            todo.insert(0, inner)             # traceback, even where it subclasses the cause): its cause speaks
            continue
        if isinstance(e, (UserError, OSError)):
            return e
        todo.append(e.__cause__)  # `raise ... from err` only: an error raised while handling another is a bug
    return None


def describe_error(err: BaseException) -> str:
    """The message of a user-facing error; an OSError as ``<path>: <cause and what to do>``."""
    if isinstance(err, OSError) and not isinstance(err, UserError):
        from booster.storage.messages import describe_local

        where = " -> ".join(str(f) for f in (err.filename, err.filename2) if f)
        return f"{where}: {describe_local(err)}" if where else describe_local(err)
    return str(err)


if __name__ == "__main__":
    sys.exit(main())
