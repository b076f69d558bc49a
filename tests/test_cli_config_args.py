"""The config a command works on is given the same way everywhere: its first positional argument."""

import argparse

import pytest

from shipsim.cli import build_parser, main
from shipsim.commands._args import resolve


def _parse(argv):
    return resolve(build_parser().parse_args(argv))


@pytest.mark.parametrize("argv, name, want", [
    (["engine", "steady", "engines/x.yaml"], "config", "engines/x.yaml"),
    (["engine", "maps", "engines/x.yaml"], "config", "engines/x.yaml"),
    (["engine", "tune", "engines/x.yaml", "--load", "0.4"], "config", "engines/x.yaml"),
    (["engine", "governor-test", "engines/x.yaml"], "config", "engines/x.yaml"),
    (["engine", "load-step", "engines/x.yaml"], "config", "engines/x.yaml"),
    (["engine", "compare", "engines/x.yaml"], "config", "engines/x.yaml"),
    (["engine", "compare"], "config", "engines/medium_speed_12v51.yaml"),
    (["engine", "compare", "--config", "engines/y.yaml"], "config", "engines/y.yaml"),
    (["seakeeping", "validate", "ships/wigley.yaml"], "ship", "ships/wigley.yaml"),
    (["seakeeping", "validate"], "ship", "ships/ropax.yaml"),
    (["seakeeping", "validate", "--ship", "ships/wigley.yaml"], "ship", "ships/wigley.yaml"),
    (["propeller", "propulsion/x.yaml"], "config", "propulsion/x.yaml"),
    (["simulate", "scenarios/x.yaml"], "scenario", "scenarios/x.yaml"),
    (["hydro", "info", "ships/x.yaml"], "ship", "ships/x.yaml"),
    (["waves", "seastates/x.yaml"], "seastate", "seastates/x.yaml"),
    (["train", "train/x.yaml"], "config", "train/x.yaml"),
])
def test_the_config_is_the_first_positional_argument(argv, name, want):
    assert getattr(_parse(argv), name) == want


def test_a_config_given_twice_is_refused(capsys):
    assert main(["engine", "compare", "engines/x.yaml", "--config", "engines/y.yaml"]) == 2
    err = capsys.readouterr().err
    assert "given twice" in err and "first argument" in err


def _subparsers(parser):
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for name, child in action.choices.items():
                yield name, child
                for sub_name, grandchild in _subparsers(child):
                    yield f"{name} {sub_name}", grandchild


def test_no_command_shows_a_config_option_for_its_own_config():
    """--config / --ship are hidden aliases only; the help shows the positional argument."""
    for name, sub in _subparsers(build_parser()):
        shown = [o for a in sub._actions if a.help is not argparse.SUPPRESS
                 for o in a.option_strings]
        assert "--config" not in shown and "--ship" not in shown, name
