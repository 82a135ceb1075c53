"""`booster` command line. Each subcommand is one module in ``booster/commands/`` defining

    NAME: str            the subcommand
    HELP: str            one-line description
    add_arguments(p)     argparse options (every option has a help text)
    run(args) -> int     the work; heavy imports inside

A :class:`booster.errors.UserError` (or a missing file) ends the command with a one-line message and
exit status 2; no traceback for user errors. ``BOOSTER_DEBUG=1`` shows tracebacks.
"""

from __future__ import annotations

import argparse
import importlib
import os
import pkgutil
import sys

# OpenMP threads that spin while waiting make torch many times slower whenever another process (a Ray
# worker, a data loader) shares the cores; passive waiting costs nothing measurable on an idle machine.
# Set before torch is imported (commands import it lazily); Ray workers inherit it.
os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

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


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "_run", None):
        parser.print_help()
        return 2
    try:
        rc = args._run(args)
        return int(rc or 0)
    except (UserError, FileNotFoundError, NotADirectoryError) as err:
        if os.environ.get("BOOSTER_DEBUG"):
            raise
        msg = str(err).strip().splitlines()
        print(f"booster {args.command}: error: {msg[0] if msg else type(err).__name__}", file=sys.stderr)
        for extra in msg[1:6]:
            print(f"  {extra}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"booster {args.command}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
