"""Command line: ``python -m suspension reproduce [--json]``."""

from __future__ import annotations

import argparse
import sys

from . import reproduce


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m suspension",
                                     description="Electromagnetic active suspension handbook tools.")
    sub = parser.add_subparsers(dest="command", required=True)
    rep = sub.add_parser("reproduce", help="print the paper's numbers beside ours")
    rep.add_argument("--json", action="store_true", help="print a JSON list of rows")
    args = parser.parse_args(argv)
    if args.command == "reproduce":
        print(reproduce.main(as_json=args.json))
    return 0


if __name__ == "__main__":
    sys.exit(main())
