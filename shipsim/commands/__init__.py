"""The sub-commands of ``shipsim``: one module each, listed in :data:`shipsim.cli.COMMANDS`."""
