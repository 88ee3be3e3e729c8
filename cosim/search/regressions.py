"""Found failures fed back as regression scenarios (docs/search.md, "Regressions").

``promote(search_dir, dest)`` copies the representative of every distinct failure of a finished
search (search.json's ``distinct``; ``found/<id>.yaml``, the drawn values fixed) into ``dest`` as
``<scenario>_<sampler><seed>_<id>_<reason>.yaml``; the sampler and seed keep searches of one
scenario apart (a search and its random baseline number their trials alike). The header's absolute scenario path is written relative to the working directory
when it lies below it, so the file reads the same on another checkout. Existing files are kept
(a file of that name is the same trial of the same search).
"""
from __future__ import annotations

import json
import os
from pathlib import Path

import yaml

from cosim.search.search import CONFIG, SUMMARY, SearchError


def promote(search_dir: Path, dest: Path) -> list[Path]:
    """Write the distinct failures of ``search_dir`` into ``dest``; returns the files, new or kept,
    in the order of search.json."""
    search_dir, dest = Path(search_dir), Path(dest)
    try:
        summary = json.loads((search_dir / SUMMARY).read_text())
        cfg = yaml.safe_load((search_dir / CONFIG).read_text())
    except (OSError, ValueError) as err:
        raise SearchError(f"{search_dir}: not a finished cosim search folder ({err})") from None
    name = str(cfg["tree"].get("name", Path(cfg["scenario"]).stem))
    scenario = str(cfg["scenario"])
    shown = os.path.relpath(scenario) if Path(scenario).resolve().is_relative_to(Path.cwd().resolve()) else scenario
    dest.mkdir(parents=True, exist_ok=True)
    out = []
    for d in summary["distinct"]:
        path = dest / f"{name}_{cfg['sampler']}{cfg['seed']}_{d['id']}_{d['reason']}.yaml"
        if not path.exists():
            path.write_text((search_dir / d["yaml"]).read_text().replace(scenario, shown, 1))
        out.append(path)
    return out
