"""The morning answer: summary.md and summary.html of one night."""
from __future__ import annotations

import datetime as dt
import html
import math
from pathlib import Path

from suspension.core.safe_io import SafeDir
from suspension.nightly.night import StudyNight


def _relative_move(f) -> float:
    """Size of a change relative to the baseline; a status, a ranking or a new NaN is the largest."""
    try:
        move = abs(float(f.new) - float(f.old)) / max(abs(float(f.old)), 1e-300)
    except ValueError:
        return math.inf
    return math.inf if math.isnan(move) else move


def digest(findings) -> list[str]:
    """One line per metric (or kind) that moved: how many points, and the largest move.

    A template change moves a metric at every point; the digest is what a reader
    takes in first, the full table below it is for looking a point up.
    """
    by_what: dict[str, list] = {}
    for f in findings:
        if f.regression:
            by_what.setdefault(f.what if f.kind == "metric" else f.kind, []).append(f)
    lines = []
    for what, group in by_what.items():
        worst = max(group, key=_relative_move)
        lines.append(f"- {what}: {len(group)} point{'s' if len(group) > 1 else ''} beyond tolerance; "
                     f"largest {worst.old} -> {worst.new} at {worst.where}")
    return lines


def markdown(results: list[StudyNight], date: str, commits: str) -> str:
    regressed = [r.name for r in results if r.regressed]
    lines = [f"# Nightly {date}", "", f"Commits: `{commits}`", "",
             f"**{'REGRESSION in ' + ', '.join(regressed) if regressed else 'No regression'}** "
             f"({len(results)} studies)", ""]
    for r in results:
        lines += [f"## {r.name}: {'REGRESSED' if r.regressed else 'ok'}", "",
                  f"Runs executed: {r.executed}, reused: {r.reused}.", ""]
        if r.error:
            lines += [f"The study failed to run: `{r.error}`", ""]
            continue
        if r.failures:
            lines += ["Runs that failed (a regression whatever the baseline):", ""]
            lines += [f"- `{line}`" for line in r.failures] + [""]
        if not r.has_baseline:
            lines += ["no baseline (accept one with `suspension nightly --accept " + r.name + "`)", ""]
            continue
        if not r.findings:
            lines += ["Every metric and ranking within tolerance of the baseline.", ""]
            continue
        lines += digest(r.findings) + [""]
        lines += ["| kind | where | what | baseline | tonight | tolerance | regression |",
                  "|---|---|---|---|---|---|---|"]
        for f in r.findings:
            lines.append(f"| {f.kind} | {f.where} | {f.what} | {f.old} | {f.new} | {f.tolerance} | "
                         f"{'yes' if f.regression else 'no'} |")
        lines.append("")
    return "\n".join(lines)


def page(results: list[StudyNight], date: str, commits: str) -> str:
    """The same content as a self-contained HTML page."""
    parts = [f"<h1>Nightly {html.escape(date)}</h1>", f"<p>Commits: <code>{html.escape(commits)}</code></p>"]
    for r in results:
        parts.append(f"<h2>{html.escape(r.name)}: {'REGRESSED' if r.regressed else 'ok'}</h2>")
        parts.append(f"<p>Runs executed: {r.executed}, reused: {r.reused}.</p>")
        if r.failures:
            parts.append("<p>Runs that failed (a regression whatever the baseline):</p><ul>"
                         + "".join(f"<li><code>{html.escape(line)}</code></li>" for line in r.failures) + "</ul>")
        if r.error:
            parts.append(f"<p>The study failed to run: <code>{html.escape(r.error)}</code></p>")
        elif not r.has_baseline:
            parts.append("<p>no baseline</p>")
        elif not r.findings:
            parts.append("<p>Every metric and ranking within tolerance of the baseline.</p>")
        else:
            parts.append("<ul>" + "".join(f"<li>{html.escape(d[2:])}</li>" for d in digest(r.findings)) + "</ul>")
            rows = "".join(
                "<tr>" + "".join(f"<td>{html.escape(str(c))}</td>" for c in
                                 (f.kind, f.where, f.what, f.old, f.new, f.tolerance,
                                  "yes" if f.regression else "no")) + "</tr>" for f in r.findings)
            parts.append("<table><tr><th>kind</th><th>where</th><th>what</th><th>baseline</th><th>tonight</th>"
                         f"<th>tolerance</th><th>regression</th></tr>{rows}</table>")
    style = ("body{font-family:sans-serif;max-width:70em;margin:2em auto}table{border-collapse:collapse}"
             "td,th{border:1px solid #ccc;padding:.2em .5em;font-size:90%}")
    return (f"<!doctype html><html><head><meta charset='utf-8'><title>Nightly {html.escape(date)}</title>"
            f"<style>{style}</style></head><body>{''.join(parts)}</body></html>")


def write(results: list[StudyNight], folder: Path, date: str, commits: str) -> Path:
    """summary.md and summary.html into ``folder``; returns the path of summary.md."""
    out = SafeDir(folder)
    out.write_text("summary.md", markdown(results, date, commits))
    out.write_text("summary.html", page(results, date, commits))
    return folder / "summary.md"


def write_night(results: list[StudyNight], nightly_root: Path, now: dt.datetime, commits: str) -> Path:
    """One night's summary in ``DATE/HHMMSS/``, and the same files in ``latest/``.

    Every run of a day keeps its own folder (a second nightly must not
    overwrite the first one's verdict); ``latest/`` is what a CI artifact or a
    bookmark points at. Returns the dated summary.md.
    """
    date = now.date().isoformat()
    stamp = now.strftime("%H%M%S")
    folder, n = nightly_root / date / stamp, 1
    while folder.exists():  # two nights in one second: keep both
        n += 1
        folder = nightly_root / date / f"{stamp}-{n}"
    path = write(results, folder, date, commits)
    latest = write(results, nightly_root / "latest", date, commits)
    SafeDir(latest.parent).write_text("run.txt", f"{folder.relative_to(nightly_root)}\n")
    return path

