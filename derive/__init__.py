"""Symbolic derivation of rslip's models (sympy only).

Each model is declared in one hand-written file, ``derive/models/<name>.py``; the shared code
here turns the declaration into equations of motion and the other contract functions, and
writes ``generated/<name>.py`` (CasADi). Run ``python -m derive`` to regenerate and
``python -m derive --check`` to fail with a diff when ``generated/`` is stale.
"""
