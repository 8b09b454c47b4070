"""The reproduction of Huang et al. 2014: the paper's constants, figures, claims and report.

This package uses the library (rslip.*) and is used by the CLI; the library never imports it
(docs/architecture.md).
"""
