"""Arguments shared by the sub-commands: the config a command works on.

One rule for the whole command line: the config file a command works on is its first
positional argument (``shipsim simulate <scenario.yaml>``, ``shipsim hydro build <ship.yaml>``,
``shipsim engine steady [engine.yaml]``), optional where the command has a default; a second
config is an option named after its kind (``--seakeeping``). The option spelling an older
release used for the first config (``--config``, ``--ship``) is still accepted, hidden from the
help; giving both spellings is an error.
"""

from __future__ import annotations

import argparse

__all__ = ["config_argument", "resolve"]


def config_argument(parser: argparse.ArgumentParser, name: str, *, default: str, what: str,
                    alias: str | None = None) -> None:
    """Add the optional positional config ``name`` (``default``) to ``parser``.

    ``what`` describes the file ("engine config"); ``alias`` (e.g. ``"--config"``) is the
    older option spelling, accepted and hidden. :func:`shipsim.cli.main` resolves
    ``args.<name>`` (:func:`resolve`) before it calls the command.
    """
    parser.add_argument(name, nargs="?", default=None, metavar=name.upper(),
                        help=f"{what} (path, or relative to the configs folder; default: "
                             f"{default})")
    if alias is not None:
        parser.add_argument(alias, dest=f"{name}_alias", default=None, help=argparse.SUPPRESS)
    before = parser.get_default("_config_resolvers") or []
    parser.set_defaults(_config_resolvers=[*before, (name, default, alias)])


def resolve(args: argparse.Namespace) -> argparse.Namespace:
    """Fill each config positional of ``args`` from its alias or its default.

    Raises
    ------
    ValueError
        If a config is given both as the positional argument and by its alias option.
    """
    for name, default, alias in getattr(args, "_config_resolvers", None) or []:
        given = getattr(args, name)
        via_alias = getattr(args, f"{name}_alias", None)
        if given is not None and via_alias is not None:
            raise ValueError(f"the {name} is given twice ({given!r} and {alias} "
                             f"{via_alias!r}); give it once, as the first argument")
        setattr(args, name, given or via_alias or default)
    return args

