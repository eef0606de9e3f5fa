"""Command line: ``python -m suspension {reproduce,design,control} [--json]``.

* ``reproduce`` — the paper's numbers beside ours, with how each was obtained;
* ``design`` — the lightest actuator per cooling beside the paper's prototype;
* ``control`` — controllers on ISO 8608 roads: comfort, travel, tyre load, force and energy.
"""

from __future__ import annotations

import argparse
import importlib
import sys

COMMANDS = {
    "reproduce": ("suspension.report.reproduce", "print the paper's numbers beside ours"),
    "design": ("suspension.machine.design", "print the lightest actuator per cooling beside the prototype"),
    "control": ("suspension.system.control", "print the controllers' comfort, travel, tyre load and energy"),
}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m suspension",
                                     description="Electromagnetic active suspension handbook tools.")
    sub = parser.add_subparsers(dest="command", required=True)
    for name, (_, help_text) in COMMANDS.items():
        sub.add_parser(name, help=help_text).add_argument("--json", action="store_true",
                                                          help="print a JSON list of rows")
    args = parser.parse_args(argv)
    module = importlib.import_module(COMMANDS[args.command][0])
    print(module.main(as_json=args.json))
    return 0


if __name__ == "__main__":
    sys.exit(main())
