"""The ``shipsim`` command line.

Each module of :mod:`shipsim.commands` defines ``register(subparsers)``, which adds its
sub-command (with ``set_defaults(func=...)``); :data:`COMMANDS` lists them, in the order
``shipsim --help`` shows them. A new sub-command is a new module and a new entry there. Heavy
imports happen inside the sub-commands' functions, so ``shipsim --help`` stays fast.
"""

from __future__ import annotations

import argparse
import sys

from shipsim import __version__
from shipsim.commands import (
    compare,
    demo,
    engine,
    evaluate,
    hydro,
    policy,
    propeller,
    seakeeping,
    simulate,
    train,
    tune,
    waves,
)

__all__ = ["main", "build_parser", "COMMANDS"]

COMMANDS = (demo, simulate, compare, waves, hydro, seakeeping, engine, propeller, train,
            evaluate, tune, policy)
"""The sub-command modules, each with a ``register(subparsers)`` function."""


def build_parser() -> argparse.ArgumentParser:
    """The argument parser with every sub-command of :data:`COMMANDS`."""
    parser = argparse.ArgumentParser(
        prog="shipsim",
        description="Simulator of a twin-screw ship's propulsion plant in irregular waves.",
    )
    parser.add_argument("--version", action="version", version=f"shipsim {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for module in COMMANDS:
        module.register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``shipsim`` console script."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if getattr(args, "func", None) is None:
        parser.print_help()
        return 0
    try:
        return int(args.func(args) or 0)
    except (ValueError, FileNotFoundError) as exc:
        # configuration and input errors: a clear message, no traceback
        print(f"shipsim {args.command}: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
