"""``shipsim`` help texts: plain text for a terminal, every sub-command described."""

from __future__ import annotations

import argparse
import re

from shipsim.cli import build_parser, plain_text


def _parsers(parser: argparse.ArgumentParser, name: str = "shipsim"):
    yield name, parser
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for sub_name, child in action.choices.items():
                yield from _parsers(child, f"{name} {sub_name}")


def test_no_rest_markup_in_any_help():
    markup = re.compile(r"``|:(func|mod|class|meth|data|attr|obj|exc):`")
    for name, parser in _parsers(build_parser()):
        text = parser.format_help()
        assert not markup.search(text), f"{name} --help shows reST markup"


def test_every_sub_command_has_a_description():
    for name, parser in _parsers(build_parser()):
        if name != "shipsim":
            assert parser.description, f"{name} has no description"


def test_plain_text_roles():
    assert plain_text(":func:`a.b.c`, :class:`~a.B` and ``x = 1``") == "a.b.c, B and x = 1"


def test_every_option_with_a_default_shows_it():
    for name, parser in _parsers(build_parser()):
        for action in parser._actions:
            d = action.default
            if (not action.option_strings or d is None or d is argparse.SUPPRESS
                    or isinstance(d, bool) or action.nargs == 0):
                continue
            shown = " ".join(map(str, d)) if isinstance(d, list | tuple) else str(d)
            text = (action.help or "") % {"default": d} if action.help else ""
            assert shown in text or (isinstance(d, float) and f"{d:g}" in text), \
                f"{name} {action.option_strings[0]}: default {d!r} not in its help"


def test_every_real_valued_option_names_its_unit():
    """Options taking a physical quantity (type float) say its unit in brackets, e.g. [s]."""
    for name, parser in _parsers(build_parser()):
        for action in parser._actions:
            if action.option_strings and action.type is float:
                assert "[" in (action.help or ""), f"{name} {action.option_strings[0]}: no unit"
