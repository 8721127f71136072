"""Render a report - a list of sections of paragraphs, tables, figures and lists - as Markdown
and as a self-contained HTML page with the same content."""

from __future__ import annotations

import html
import math
from dataclasses import dataclass, field

import pandas as pd


@dataclass
class Section:
    """One section: a title and blocks, each ("p", text), ("list", [text]), ("table", frame) or
    ("figure", relative_path, caption)."""

    title: str
    blocks: list = field(default_factory=list)

    def p(self, text: str) -> Section:
        self.blocks.append(("p", text))
        return self

    def items(self, texts: list[str]) -> Section:
        self.blocks.append(("list", list(texts)))
        return self

    def table(self, frame: pd.DataFrame) -> Section:
        self.blocks.append(("table", frame))
        return self

    def figure(self, path: str, caption: str) -> Section:
        self.blocks.append(("figure", path, caption))
        return self


def _cell(value) -> str:
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "-"
    if isinstance(value, float):
        return f"{value:.4g}"
    return str(value)


def to_markdown(title: str, sections: list[Section]) -> str:
    lines = [f"# {title}", ""]
    for section in sections:
        lines += [f"## {section.title}", ""]
        for block in section.blocks:
            if block[0] == "p":
                lines += [block[1], ""]
            elif block[0] == "list":
                lines += [f"* {item}" for item in block[1]] + [""]
            elif block[0] == "table":
                frame = block[1]
                lines.append("| " + " | ".join(str(c) for c in frame.columns) + " |")
                lines.append("|" + "---|" * len(frame.columns))
                for row in frame.itertuples(index=False):
                    lines.append("| " + " | ".join(_cell(v).replace("|", "/") for v in row) + " |")
                lines.append("")
            else:
                lines += [f"![{block[2]}]({block[1]})", "", f"*{block[2]}*", ""]
    return "\n".join(lines)


def to_html(title: str, sections: list[Section]) -> str:
    e = html.escape
    parts = ["<!DOCTYPE html>", '<html lang="en">', "<head>", '<meta charset="utf-8">',
             f"<title>{e(title)}</title>", "<style>",
             "body{font-family:sans-serif;max-width:1200px;margin:2em auto;padding:0 1em;"
             "color:#222;line-height:1.45}",
             "table{border-collapse:collapse;margin:1em 0;font-size:0.9em}",
             "th,td{border:1px solid #bbb;padding:0.3em 0.6em;text-align:left;vertical-align:top}",
             "th{background:#eef}figure{margin:1.5em 0}img{max-width:100%}",
             "figcaption{font-style:italic;color:#444}", "</style>", "</head>", "<body>",
             f"<h1>{e(title)}</h1>"]
    for section in sections:
        parts.append(f"<h2>{e(section.title)}</h2>")
        for block in section.blocks:
            if block[0] == "p":
                parts.append(f"<p>{e(block[1])}</p>")
            elif block[0] == "list":
                parts.append("<ul>" + "".join(f"<li>{e(i)}</li>" for i in block[1]) + "</ul>")
            elif block[0] == "table":
                frame = block[1]
                head = "".join(f"<th>{e(str(c))}</th>" for c in frame.columns)
                body = "".join("<tr>" + "".join(f"<td>{e(_cell(v))}</td>" for v in row) + "</tr>"
                               for row in frame.itertuples(index=False))
                parts.append(f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>")
            else:
                parts.append(f'<figure><img src="{e(block[1])}" alt="{e(block[2])}">'
                             f"<figcaption>{e(block[2])}</figcaption></figure>")
    parts += ["</body>", "</html>", ""]
    return "\n".join(parts)
