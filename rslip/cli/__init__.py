"""The command line: one module per command group, sharing :mod:`rslip.cli.common`."""
