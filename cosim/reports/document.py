"""One document, two renderings: the per-run and the suite reports are built as a list of
blocks and written as Markdown (images linked) and as one self-contained HTML page (images
embedded as base64, inline CSS, no external references).

Blocks: ("h1", text), ("h2", text), ("p", text), ("links", [(text, href), ...]) (Markdown only:
the page embeds what they link to), ("table", header, rows), ("img", name, caption). A table
cell is a value or ("link", text, href).
"""
from __future__ import annotations

import base64
import html
import io
import math
from functools import lru_cache
from importlib import resources


CSS = ("body{font-family:sans-serif;max-width:1200px;margin:2em auto;color:#222}"
       "table{border-collapse:collapse;margin:0.5em 0;font-size:0.9em}"
       "td,th{border:1px solid #ccc;padding:3px 8px;text-align:left}"
       "th{background:#f2f2f2}img{max-width:100%;display:block;margin:0.5em 0}"
       "figcaption{color:#555;font-size:0.9em}")
MIME = {"png": "image/png", "gif": "image/gif"}


def fmt(v) -> str:
    """A metric value for a table: - for None, yes/no, 3 decimals."""
    if v is None:
        return "-"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        return f"{v:.3f}" if math.isfinite(v) else str(v)
    return str(v)


def png(fig, dpi: int = 100) -> bytes:
    """A matplotlib Figure as PNG bytes (Agg canvas, no pyplot state; matplotlib is imported
    only by what draws, so a run's start-up does not pay for it)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    FigureCanvasAgg(fig)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    return buf.getvalue()


def _md_cell(c) -> str:
    if isinstance(c, tuple) and c[0] == "link":
        return f"[{c[1]}]({c[2]})"
    return str(c).replace("|", "\\|").replace("\n", " ")


def _html_cell(c) -> str:
    if isinstance(c, tuple) and c[0] == "link":
        return f'<a href="{html.escape(c[2], quote=True)}">{html.escape(c[1])}</a>'
    return html.escape(str(c))


def markdown(blocks: list[tuple], files: dict[str, str]) -> str:
    """Markdown; an image block links ``files[name]``."""
    lines = []
    for b in blocks:
        if b[0] == "h1":
            lines += [f"# {b[1]}", ""]
        elif b[0] == "h2":
            lines += [f"## {b[1]}", ""]
        elif b[0] == "p":
            lines += [b[1], ""]
        elif b[0] == "links":
            lines += [" - ".join(f"[{text}]({href})" for text, href in b[1]), ""]
        elif b[0] == "table":
            lines += ["| " + " | ".join(b[1]) + " |", "|" + "---|" * len(b[1])]
            lines += ["| " + " | ".join(_md_cell(c) for c in row) + " |" for row in b[2]]
            lines.append("")
        elif b[0] == "img":
            lines += [f"![{b[1]}]({files[b[1]]})", "", b[2], ""]
    return "\n".join(lines)


def html_page(blocks: list[tuple], images: dict[str, bytes], files: dict[str, str]) -> str:
    """One self-contained HTML page; image ``name`` is ``images[name]``, typed by ``files[name]``."""
    e = html.escape
    title = next(b[1] for b in blocks if b[0] == "h1")
    parts = ["<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">', f"<title>{e(title)}</title>",
             f"<style>{CSS}</style></head><body>"]
    for b in blocks:
        if b[0] in ("h1", "h2", "p"):
            parts.append(f"<{b[0]}>{e(b[1])}</{b[0]}>")
        elif b[0] == "table":
            parts.append("<table><tr>" + "".join(f"<th>{e(h)}</th>" for h in b[1]) + "</tr>")
            parts += ["<tr>" + "".join(f"<td>{_html_cell(c)}</td>" for c in row) + "</tr>" for row in b[2]]
            parts.append("</table>")
        elif b[0] == "img":
            mime = MIME[files[b[1]].rsplit(".", 1)[1]]
            data = base64.b64encode(images[b[1]]).decode("ascii")
            parts.append(f'<figure><img alt="{e(b[1])}" src="data:{mime};base64,{data}">'
                         f"<figcaption>{e(b[2])}</figcaption></figure>")
    parts.append("</body></html>")
    return "\n".join(parts) + "\n"


@lru_cache(maxsize=None)
def viewer_asset(name: str) -> str:
    """A file of the package's viewer folder (cosim/reports/viewer/: the pages' scripts and
    styles, package data), as text."""
    return resources.files("cosim.reports").joinpath("viewer", name).read_text(encoding="utf-8")


def inline_app(prefix: str, app: str, data_json: str, noscript: str) -> str:
    """An interactive piece of a page, all inline: its mount point ``<div id=prefix>``, the
    viewer's ``app``.css, the data as ``<script type="application/json" id="prefix-data">``
    (``data_json`` must be safe inside a script element) and ``app``.js."""
    return (f'<div id="{prefix}" class="{prefix}"><noscript>{noscript}</noscript></div>\n'
            f"<style>{viewer_asset(app + '.css')}</style>\n"
            f'<script type="application/json" id="{prefix}-data">{data_json}</script>\n'
            f"<script>{viewer_asset(app + '.js')}</script>")

