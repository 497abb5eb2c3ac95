"""``index.html``: the lecture figures in order, then the worked examples (self-contained).

The page links its PNGs and CSVs by relative paths, has its style inline and loads nothing from
elsewhere, so the output directory can be opened from disk, copied or served as it is. Every text
goes through :func:`html.escape`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from html import escape

from olley import __version__
from olley.lecture.worked import (
    CHARACTERISTIC_EQUATION_NOTE,
    RuleVerdict,
    WorkedValue,
)


@dataclass(frozen=True)
class Entry:
    """One figure as written: its files and the text the page shows for it.

    Attributes
    ----------
    number : int
        Position in the lecture's order, from 1.
    slug : str
        What the figure is, in file-name form.
    title : str
        The slide's title.
    note : str
        One or two sentences on what the figure shows.
    source : str
        The textbook figure or standard it reproduces.
    slide : str
        The lecture slide it belongs to.
    png : str
        File name of the PNG, relative to the output directory.
    csv : str
        File name of the CSV, relative to the output directory.
    width_px, height_px : int
        Size of the PNG [px].
    """

    number: int
    slug: str
    title: str
    note: str
    source: str
    slide: str
    png: str
    csv: str
    width_px: int
    height_px: int

    @property
    def anchor(self) -> str:
        """The id of the figure's section in ``index.html``."""
        return f"fig-{self.number:02d}"


STYLE = """
body { font-family: "DejaVu Sans", Verdana, sans-serif; color: #1d2330; background: #fafafa;
       max-width: 64rem; margin: 0 auto; padding: 1.5rem; line-height: 1.45; }
h1 { font-size: 1.6rem; margin-bottom: 0.2rem; }
h2 { font-size: 1.25rem; border-bottom: 1px solid #cfd4dc; padding-bottom: 0.2rem;
     margin-top: 2.2rem; }
h3 { font-size: 1.05rem; margin-top: 1.6rem; }
figure { margin: 0.8rem 0; }
img { max-width: 100%; height: auto; border: 1px solid #d7dbe2; background: #fff; }
figcaption, .meta { font-size: 0.92rem; }
.meta { color: #4a5263; }
table { border-collapse: collapse; font-size: 0.9rem; margin: 0.6rem 0; width: 100%; }
th, td { border: 1px solid #d7dbe2; padding: 0.25rem 0.45rem; text-align: left;
         vertical-align: top; }
th { background: #eef0f4; }
td.num { font-variant-numeric: tabular-nums; white-space: nowrap; }
.yes { color: #17663a; font-weight: bold; }
.no { color: #a11d1d; font-weight: bold; }
.open { color: #6b6b6b; font-weight: bold; }
nav ol { columns: 2; }
code { font-size: 0.9em; }
""".strip()


def _verdict(value: bool | None, yes: str, no: str, open_: str) -> str:
    if value is None:
        return f'<span class="open">{escape(open_)}</span>'
    return (
        f'<span class="yes">{escape(yes)}</span>'
        if value
        else f'<span class="no">{escape(no)}</span>'
    )


def _figure_section(entry: Entry) -> str:
    return f"""<section id="{escape(entry.anchor)}">
<h2>{entry.number}. {escape(entry.title)}</h2>
<figure>
<img src="{escape(entry.png)}" width="{entry.width_px}" height="{entry.height_px}"
 alt="{escape(entry.title)}">
<figcaption>{escape(entry.note)}</figcaption>
</figure>
<p class="meta">Source: <strong>{escape(entry.source)}</strong> ·
Lecture slide: {escape(entry.slide)} ·
Data: <a href="{escape(entry.csv)}">{escape(entry.csv)}</a></p>
</section>"""


def _values_table(values: Sequence[WorkedValue]) -> str:
    rows = [
        "<tr><th>Quantity</th><th>Symbol</th><th>Lecture</th><th>Olley</th><th>Unit</th>"
        "<th>Agrees</th><th>Comment</th></tr>"
    ]
    for value in values:
        rows.append(
            "<tr>"
            f"<td>{escape(value.quantity)}</td>"
            f"<td>{escape(value.symbol)}</td>"
            f'<td class="num">{escape(value.lecture.replace("-", "−")) or "—"}</td>'
            f'<td class="num">{escape(value.olley_shown.replace("-", "−"))}</td>'
            f"<td>{escape(value.unit)}</td>"
            f"<td>{_verdict(value.agrees, 'yes', 'no', '—')}</td>"
            f"<td>{escape(value.comment)}</td>"
            "</tr>"
        )
    return "<table>\n" + "\n".join(rows) + "\n</table>"


def _rules_table(verdicts: Sequence[RuleVerdict]) -> str:
    rows = ["<tr><th>Rule</th><th>The lecture</th><th>Verdict</th><th>Olley's numbers</th></tr>"]
    for verdict in verdicts:
        rows.append(
            "<tr>"
            f"<td>{verdict.rule}</td>"
            f"<td>{escape(verdict.statement)}</td>"
            f"<td>{_verdict(verdict.passed, 'passed', 'failed', 'not assessed')}</td>"
            f"<td>{escape(verdict.message)}</td>"
            "</tr>"
        )
    return "<table>\n" + "\n".join(rows) + "\n</table>"


def _document_head(contents: str) -> str:
    """The document's head, title, introduction and contents list (``contents``: its items)."""
    return f"""<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>Olley: the lecture figures of MECA0525 "Comfort and road holding"</title>
<style>
{STYLE}
</style>
</head>
<body>
<h1>The lecture's figures, computed by Olley</h1>
<p class="meta">MECA0525 “Comfort and road holding” (after J.Y. Wong, <em>Theory of Ground
Vehicles</em>, and T.D. Gillespie, <em>Fundamentals of Vehicle Dynamics</em>). Every number on this
page comes from Olley's physics core (<code>olley.physics</code>); each figure's data is in its CSV,
with the unit of each column in its header. Written by <code>olley lecture</code>, Olley
{escape(__version__)}.</p>

<nav>
<h2>Contents</h2>
<ol>
{contents}
<li><a href="#worked">Worked examples</a></li>
</ol>
</nav>"""


def _worked_section(
    quarter_car: Sequence[WorkedValue],
    pitch_bounce: Sequence[WorkedValue],
    rules: Sequence[RuleVerdict],
    worked_csv: str,
    worked_json: str,
) -> str:
    """The worked examples: the quarter car, pitch and bounce, and Olley's rules."""
    return f"""<section id="worked">
<h2>Worked examples</h2>
<p class="meta">The lecture's printed numbers beside Olley's. “Agrees” means Olley's value rounds to
the digits the slide prints. Data: <a href="{escape(worked_csv)}">{escape(worked_csv)}</a>,
<a href="{escape(worked_json)}">{escape(worked_json)}</a>.</p>

<h3 id="worked-quarter-car">Quarter car: m_s = 1814 kg, m_us = 181 kg, k_s = 88 kN/m,
k_tr = 704 kN/m</h3>
{_values_table(quarter_car)}

<h3 id="worked-pitch-bounce">Pitch and bounce: m_s = 2120 kg, r_y = 1.33 m, l_f = 1.267 m,
l_r = 1.548 m, k_f = 35 kN/m, k_r = 38 kN/m</h3>
{_values_table(pitch_bounce)}
<p><strong>The characteristic equation, corrected.</strong>
{escape(CHARACTERISTIC_EQUATION_NOTE)}</p>

<h3 id="worked-olley">Olley's four rules on the exercise car</h3>
{_rules_table(rules)}
</section>"""


def render_index(
    entries: Sequence[Entry],
    quarter_car: Sequence[WorkedValue],
    pitch_bounce: Sequence[WorkedValue],
    rules: Sequence[RuleVerdict],
    worked_csv: str,
    worked_json: str,
) -> str:
    """The whole ``index.html``: a contents list, every figure in order, the worked examples.

    Parameters
    ----------
    entries : sequence of Entry
        The figures, in the lecture's order.
    quarter_car, pitch_bounce : sequence of WorkedValue
        The two worked examples.
    rules : sequence of RuleVerdict
        Olley's rules on the exercise car.
    worked_csv, worked_json : str
        File names of the worked examples' CSV and JSON.

    Returns
    -------
    str
        The HTML document.
    """
    contents = "\n".join(
        f'<li><a href="#{escape(e.anchor)}">{escape(e.title)}</a> '
        f'<span class="meta">({escape(e.source)})</span></li>'
        for e in entries
    )
    sections = "\n\n".join(_figure_section(e) for e in entries)
    body = _worked_section(quarter_car, pitch_bounce, rules, worked_csv, worked_json)
    return f"{_document_head(contents)}\n\n{sections}\n\n{body}\n</body>\n</html>\n"
