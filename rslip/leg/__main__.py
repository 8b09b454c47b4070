"""``python -m rslip.leg [--out FILE]``: write the synthetic example rslip/data/leg_example.csv."""
from __future__ import annotations

import argparse
from pathlib import Path

from rslip.leg.example import EXAMPLE_CSV, write_example_csv


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m rslip.leg", description=__doc__)
    ap.add_argument("--out", type=Path, default=EXAMPLE_CSV, help="output file (default: the shipped example)")
    args = ap.parse_args(argv)
    print(f"wrote {write_example_csv(args.out)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
