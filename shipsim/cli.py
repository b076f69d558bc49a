"""The ``shipsim`` command line.

Each module of :mod:`shipsim.commands` defines ``register(subparsers)``, which adds its
sub-command (with ``set_defaults(func=...)``); :data:`COMMANDS` lists them, in the order
``shipsim --help`` shows them. A new sub-command is a new module and a new entry there. Heavy
imports happen inside the sub-commands' functions, so ``shipsim --help`` stays fast.
"""

from __future__ import annotations

import argparse
import re
import sys

from shipsim import __version__
from shipsim.commands import (
    campaign,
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
    validate,
    waves,
)
from shipsim.commands._args import resolve as resolve_config_arguments

__all__ = ["main", "build_parser", "plain_text", "COMMANDS"]

COMMANDS = (demo, simulate, compare, waves, hydro, seakeeping, engine, propeller, validate,
            train, evaluate, tune, policy, campaign)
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
    _plain_help(parser)
    return parser


_ROLE = re.compile(r":(?:func|mod|class|meth|data|attr|obj|exc|ref):`~?([^`<]*?)(?:\s*<[^>]*>)?`")


def plain_text(text: str | None) -> str | None:
    """``text`` (a docstring) with its reST markup made plain for the terminal.

    ``code`` becomes code, :func:`a.b` becomes a.b (and :func:`~a.b` b); everything else is
    kept.
    """
    if text is None:
        return None

    def role(m: re.Match) -> str:
        whole = m.group(0)
        name = m.group(1).strip()
        return name.rsplit(".", 1)[-1] if ":`~" in whole else name

    text = _ROLE.sub(role, text)
    return text.replace("``", "")


def _with_default(action: argparse.Action, text: str) -> str:
    """``text`` with ``(default: X)`` appended where an option has a default it does not name."""
    d = action.default
    if (not action.option_strings or d is None or d is argparse.SUPPRESS
            or isinstance(d, bool) or action.nargs == 0):
        return text
    shown = " ".join(map(str, d)) if isinstance(d, list | tuple) else str(d)
    if "%(default)" in text or shown in text or (isinstance(d, float) and f"{d:g}" in text):
        return text
    return f"{text} (default: {shown})"


def _plain_help(parser: argparse.ArgumentParser) -> None:
    """Make every description and option help of ``parser`` and its sub-parsers plain text.

    A sub-command registered without a description gets its one-line help as one.
    """
    parser.description = plain_text(parser.description)
    parser.epilog = plain_text(parser.epilog)
    for action in parser._actions:
        if isinstance(action.help, str):
            action.help = _with_default(action, plain_text(action.help))
        if isinstance(action, argparse._SubParsersAction):
            helps = {}
            for choice in action._choices_actions:
                choice.help = plain_text(choice.help)
                helps[choice.dest] = choice.help
            for name, child in action.choices.items():
                if not child.description and helps.get(name):
                    child.description = helps[name][:1].upper() + helps[name][1:] + "."
                _plain_help(child)


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``shipsim`` console script."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if getattr(args, "func", None) is None:
        parser.print_help()
        return 0
    try:
        return int(args.func(resolve_config_arguments(args)) or 0)
    except (ValueError, FileNotFoundError) as exc:
        # configuration and input errors: a clear message, no traceback
        print(f"shipsim {args.command}: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
