"""The SUMO road networks shipped in ``networks/``: where they are, how to rebuild them.

Each network lives in its own folder ``networks/<name>/`` with plain-XML sources, a netconvert
configuration ``<name>.netccfg`` that holds every option, the built (committed) ``<name>.net.xml``,
optional ``<name>.add.xml`` additionals and ``network.yaml`` metadata (named routes, bays,
intersections, ego routes) for the harness.

Pure Python + subprocess: nothing here imports libsumo/traci, so importing this module is cheap.
"""
from __future__ import annotations

import copy
import functools
import os
import shutil
import subprocess
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

NETWORKS_DIR = Path(__file__).resolve().parents[2] / "networks"

NETCONVERT_TIMEOUT_S = 300.0  # [s] a build takes about a second; this only guards against hangs


@dataclass(frozen=True)
class NetworkFiles:
    name: str
    folder: Path
    net: Path  # the built .net.xml
    additional: Path | None  # <name>.add.xml when the network has one
    meta: dict[str, Any] = field(default_factory=dict, compare=False, hash=False)  # network.yaml

    @property
    def additional_files(self) -> list[Path]:
        """Every additional file listed in network.yaml (default: ``additional`` if it exists)."""
        listed = self.meta.get("additional")
        if listed is None:
            return [self.additional] if self.additional is not None else []
        if isinstance(listed, str):
            listed = [listed]
        return [self.folder / p for p in listed]


def _sumo_home() -> Path | None:
    env = os.environ.get("SUMO_HOME")
    if env and (Path(env) / "bin").is_dir():
        return Path(env)
    try:
        import sumo  # the eclipse-sumo wheel: a plain package, no simulation is loaded

        return Path(sumo.SUMO_HOME)
    except ImportError:
        return None


def netconvert_binary() -> Path:
    """Path of the netconvert executable: $SUMO_HOME/bin, the eclipse-sumo wheel, or PATH."""
    exe = "netconvert.exe" if os.name == "nt" else "netconvert"
    home = _sumo_home()
    if home is not None and (home / "bin" / exe).is_file():
        return home / "bin" / exe
    found = shutil.which("netconvert")
    if found:
        return Path(found)
    raise RuntimeError(
        "netconvert not found: install eclipse-sumo (pip install eclipse-sumo) or set SUMO_HOME")


def list_networks() -> list[str]:
    """Names of the networks in NETWORKS_DIR (folders that hold a <name>.netccfg)."""
    if not NETWORKS_DIR.is_dir():
        return []
    return sorted(p.name for p in NETWORKS_DIR.iterdir()
                  if p.is_dir() and (p / f"{p.name}.netccfg").is_file())


def _folder(name: str) -> Path:
    folder = NETWORKS_DIR / name
    if not (folder / f"{name}.netccfg").is_file():
        known = ", ".join(list_networks()) or "none"
        raise FileNotFoundError(f"no network '{name}' in {NETWORKS_DIR} (known: {known})")
    return folder


def build(name: str, output: str | Path | None = None) -> Path:
    """Run ``netconvert -c <name>.netccfg`` in the network's folder; return the built net.

    ``output`` writes the net elsewhere (netconvert ``-o``) instead of the committed
    ``<name>.net.xml``. Raises RuntimeError with netconvert's stderr when it fails.
    """
    folder = _folder(name)
    cfg = folder / f"{name}.netccfg"
    out = Path(output).resolve() if output is not None else folder / f"{name}.net.xml"
    out.parent.mkdir(parents=True, exist_ok=True)
    cmd = [str(netconvert_binary()), "-c", cfg.name, "-o", str(out)]
    env = dict(os.environ)
    home = _sumo_home()
    if home is not None:
        env["SUMO_HOME"] = str(home)  # enables XML schema validation of the sources
    try:
        proc = subprocess.run(cmd, cwd=folder, env=env, capture_output=True, text=True,
                              timeout=NETCONVERT_TIMEOUT_S)
    except subprocess.TimeoutExpired as exc:
        raise RuntimeError(f"netconvert timed out after {exc.timeout:.0f} s building '{name}'") from exc
    if proc.returncode != 0 or not out.is_file():
        msg = (proc.stderr or proc.stdout or "").strip()
        raise RuntimeError(
            f"netconvert failed building '{name}' (exit {proc.returncode}): {' '.join(cmd)}\n{msg}")
    return out


def build_all() -> list[Path]:
    """Rebuild every network from its sources; returns the built .net.xml paths."""
    return [build(name) for name in list_networks()]


@functools.lru_cache(maxsize=32)
def _read_meta(path: str, mtime_ns: int) -> dict:
    """network.yaml parsed, once per file version (the strip's takes 0.1-0.7 s to parse, and
    every run of a suite reads it)."""
    import yaml

    return yaml.safe_load(Path(path).read_text()) or {}


def network_files(name: str) -> NetworkFiles:
    """The committed files of one network and its network.yaml metadata."""
    folder = _folder(name)
    meta_path = folder / "network.yaml"
    meta: dict[str, Any] = {}
    if meta_path.is_file():
        meta = copy.deepcopy(_read_meta(str(meta_path), meta_path.stat().st_mtime_ns))
    net = folder / meta.get("net", f"{name}.net.xml")
    if not net.is_file():
        raise FileNotFoundError(f"{net} is missing: run `cosim networks build`")
    add = folder / f"{name}.add.xml"
    return NetworkFiles(name=name, folder=folder, net=net,
                        additional=add if add.is_file() else None, meta=meta)
