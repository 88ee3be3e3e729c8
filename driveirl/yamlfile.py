"""The one YAML reader of the project's files (scenario, suite, record, training and experiment
configs): every way a file can be unreadable is one line naming it."""
from __future__ import annotations

from pathlib import Path

import yaml


def read_yaml(path: str | Path, error: type[Exception], missing_hint: str = ""):
    """The parsed YAML of ``path`` (any value); ``error`` with one line naming the file when it is
    missing (plus ``missing_hint``), a folder, not UTF-8 text, unreadable or not YAML."""
    try:
        return yaml.safe_load(Path(path).read_text())
    except FileNotFoundError:
        raise error(f"{path}: file not found{missing_hint}") from None
    except IsADirectoryError:
        raise error(f"{path}: is a folder, expected a YAML file") from None
    except UnicodeDecodeError:
        raise error(f"{path}: not a text file (expected UTF-8 YAML)") from None
    except PermissionError:
        raise error(f"{path}: cannot be read (permission denied)") from None
    except yaml.YAMLError as err:
        raise error(f"{path}: not valid YAML: {str(err).splitlines()[0]}") from None


def read_mapping(path: str | Path, error: type[Exception], empty_ok: bool = False, missing_hint: str = "") -> dict:
    """The top-level mapping of ``path``: :func:`read_yaml`'s errors, and ``error`` when it is not a
    mapping (an empty file is ``{}`` when ``empty_ok``)."""
    d = read_yaml(path, error, missing_hint)
    if d is None and empty_ok:
        d = {}
    if not isinstance(d, dict):
        raise error(f"{path}: expected a mapping at the top level")
    return d
