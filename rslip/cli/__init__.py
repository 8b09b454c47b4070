"""The command line: one module per command group (robot: export and hexapod), sharing
:mod:`rslip.cli.common`. The library never imports this package."""
