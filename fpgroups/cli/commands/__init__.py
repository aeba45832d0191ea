"""Subcommands of ``python -m fpgroups``, one module each (discovered by :mod:`fpgroups.cli`)."""
