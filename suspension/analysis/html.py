"""One-file HTML for reports: inline CSS, images as data URIs, no scripts, no network.

Every piece of text from the data (descriptions, error messages, factor
names) goes through :func:`html.escape` or pandas' escaping, so a run's error
message cannot break the page.
"""
from __future__ import annotations

import base64
import html
import re
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

_CSS = """
body{font-family:system-ui,-apple-system,'Segoe UI',Roboto,sans-serif;margin:0 auto;max-width:1180px;
padding:0 1.2em 3em;color:#1d2330;line-height:1.45}
h1{margin-top:.8em}h2{border-bottom:2px solid #d8dde6;padding-bottom:.2em;margin-top:2em}
nav{background:#f3f5f8;padding:.5em 1em;border-radius:6px}nav a{margin-right:1.1em}
table{border-collapse:collapse;margin:.6em 0;font-size:.85em}
th,td{border:1px solid #d8dde6;padding:.2em .55em;text-align:right}th{background:#eef1f5}
td:first-child,th:first-child{text-align:left}
img{max-width:100%;border:1px solid #e3e6ea;margin:.4em 0}
.note{color:#555;font-size:.9em}.warn{background:#fff4e0;border-left:4px solid #f0a020;padding:.4em .8em}
code{background:#f3f5f8;padding:0 .25em}.tbl{overflow-x:auto;max-width:100%}
@media print{nav{display:none}body{max-width:none}.tbl{overflow:visible}img,table{break-inside:avoid}h2,h3{break-after:avoid}}
"""


def esc(text: object) -> str:
    """HTML-escaped ``str(text)``."""
    return html.escape(str(text), quote=True)


def slug(text: str) -> str:
    """File- and anchor-safe version of a name."""
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", str(text)).strip("_") or "x"


def table(frame: pd.DataFrame, float_format: str = "{:.4g}", index: bool = False) -> str:
    """A DataFrame as an escaped HTML table."""
    # A wide table scrolls in its own box instead of widening the page.
    return '<div class="tbl">' + frame.to_html(index=index, border=0, escape=True, na_rep="–",
                                               float_format=lambda v: float_format.format(v)) + "</div>"


def para(text: str, cls: str | None = None) -> str:
    """An escaped paragraph, optionally with a class (``note``, ``warn``)."""
    return f'<p{f" class={chr(34)}{cls}{chr(34)}" if cls else ""}>{esc(text)}</p>'


def image(path: str | Path, alt: str) -> str:
    """A PNG embedded as a data URI, so the page is one file that works offline."""
    data = base64.b64encode(Path(path).read_bytes()).decode("ascii")
    return f'<img src="data:image/png;base64,{data}" alt="{esc(alt)}">'


def heading(text: str, level: int = 3) -> str:
    """An escaped sub-heading (one per response, so every table says what it is)."""
    return f"<h{level}>{esc(text)}</h{level}>"


@dataclass
class Page:
    """Sections in order; ``render`` gives the whole document."""

    title: str
    sections: list[tuple[str, str, list[str]]] = field(default_factory=list)

    def section(self, title: str) -> list[str]:
        """Start a section and return the list its HTML parts go into."""
        parts: list[str] = []
        self.sections.append((slug(title).lower(), title, parts))
        return parts

    def images(self) -> list[str]:
        """Sources of every image the page references."""
        return re.findall(r'<img src="([^"]+)"', self.render())

    def render(self) -> str:
        nav = "".join(f'<a href="#{sid}">{esc(t)}</a>' for sid, t, _ in self.sections)
        body = "\n".join(f'<section id="{sid}"><h2>{esc(t)}</h2>\n' + "\n".join(parts) + "</section>"
                         for sid, t, parts in self.sections)
        return (f"<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
                f"<title>{esc(self.title)}</title><style>{_CSS}</style></head>\n<body>"
                f"<h1>{esc(self.title)}</h1><nav>{nav}</nav>\n{body}\n</body></html>\n")
