"""Subcommands of the ``bipedsim`` command, one module each (see :data:`bipedsim.cli.COMMANDS`)."""
