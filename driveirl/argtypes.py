"""argparse pieces shared by the ``driveirl`` and ``cosim`` command lines: bounded integer
options, and parsers whose usage errors are one line with exit code 2 (no usage block)."""
from __future__ import annotations

import argparse
import json


def int_at_least(lo: int):
    """An argparse ``type`` for integers >= lo; anything else is a usage error naming the option."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            value = None
        if value is None or value < lo:
            raise argparse.ArgumentTypeError(f"expected an integer >= {lo}, got {text!r}")
        return value

    return parse


def json_object(text: str) -> dict:
    """An argparse ``type`` for a JSON object given on the command line, e.g. planner options."""
    try:
        value = json.loads(text)
    except json.JSONDecodeError as err:
        raise argparse.ArgumentTypeError(f"expected a JSON object, got {text!r} ({err})") from None
    if not isinstance(value, dict):
        raise argparse.ArgumentTypeError(f"expected a JSON object, got {text!r}")
    return value


class OneLineParser(argparse.ArgumentParser):
    """``PROG: error: MESSAGE (see PROG --help)`` on one line, exit 2; sub-parsers inherit it."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")
