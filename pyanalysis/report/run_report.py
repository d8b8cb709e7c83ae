"""The per-run report (issue 21): ``report.html``, self-contained (figures embedded), and its
Markdown twin ``report.md`` (figures linked), written by the transition tools into their
output folder.

A report is its run's options, its warnings, its printed summary, its tables and its
figures, in that order; it formats what the run computed and computes nothing itself.
"""

from __future__ import annotations

import base64
import html
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from .. import __version__

if TYPE_CHECKING:  # pandas is imported where a table is made, not on import
    import pandas as pd

__all__ = ["Report", "markdown_table", "table1_markdown", "REPORT_FILES", "FIGURE_CAPTIONS", "worst_level_by_speed", "transition_report"]

REPORT_FILES = ("report.html", "report.md")
"""The files :meth:`Report.write` writes into the output folder."""


def markdown_table(df: pd.DataFrame, float_format: str = "{:.4g}") -> str:
    """A pipe table of ``df`` (no index); empty cells for missing values.

    Parameters
    ----------
    df : pandas.DataFrame
    float_format : str
        Format of the floats.
    """
    import pandas as pd  # here: the tools list FIGURE_CAPTIONS before they pay for pandas

    def cell(v):
        if isinstance(v, float):
            return "" if pd.isna(v) else float_format.format(v)
        return "" if v is None or v is pd.NA else str(v)
    rows = ["| " + " | ".join(map(str, df.columns)) + " |", "|" + "---|" * len(df.columns)]
    rows += ["| " + " | ".join(cell(v) for v in r) + " |" for r in df.itertuples(index=False)]
    return "\n".join(rows)


def table1_markdown(derivs: pd.DataFrame, names=("Xu", "Zw", "Mq", "Mu", "Mw"), source: str = "jsbsim") -> str:
    """A Markdown table of ``source`` and Hawker Siddeley, body axes at the a.c., at the
    Table I speeds the transition reached.

    Parameters
    ----------
    derivs : pandas.DataFrame
        A derivatives.csv frame with ``hawker_siddeley`` rows whose ``point`` ids name
        the points taken at the Table I speeds.
    names : sequence of str
        Derivatives to show.
    source : str
        The source compared (``jsbsim`` or ``closed_form``).

    Returns
    -------
    str
        The table; speeds the transition did not reach are listed below it.
    """
    import pandas as pd
    hs = derivs[(derivs["source"] == "hawker_siddeley") & (derivs["frame"] == "body_ac")]
    ours = derivs[(derivs["source"] == source) & (derivs["frame"] == "body_ac")]
    label = {"jsbsim": "JSBSim", "closed_form": "closed form"}.get(source, source)
    head = f"| V kt | alpha deg {label} / HS | " + " | ".join(f"{k} {label} / HS" for k in names) + " |"
    lines = [head, "|---" * (2 + len(names)) + "|"]
    missing = []
    first = {}  # point id -> its first row (records, not iterrows: a tenth of the time)
    for j in ours.to_dict("records"):
        first.setdefault(j["point"], j)
    for h in hs.to_dict("records"):
        j = first.get(h["point"]) if pd.notna(h["point"]) else None
        if j is None:
            missing.append(f"{h['V_kts']:.0f}")
            continue
        cells = [f"{j[k]:.3g} / {h[k]:.3g}" for k in names]
        lines.append(f"| {h['V_kts']:.0f} | {j['alpha_deg']:.1f} / {h['alpha_deg']:g} | " + " | ".join(cells) + " |")
    if missing:
        lines.append("")
        lines.append(f"Not reached by this transition: {', '.join(missing)} kt.")
    return "\n".join(lines)


def _text(s: str) -> str:
    """``s`` escaped as HTML text (quotes kept: they are text, not an attribute's end)."""
    return html.escape(s, quote=False)


def _markdown_to_html(text: str) -> str:
    """The Markdown the project's tables are written in (pipe tables and paragraphs) as HTML."""
    out, table = [], []

    def flush():
        if table:
            head, body = table[0], table[2:]
            out.append("<table><thead><tr>" + "".join(f"<th>{_text(c)}</th>" for c in head) + "</tr></thead>"
                       "<tbody>" + "".join("<tr>" + "".join(f"<td>{_text(c)}</td>" for c in r) + "</tr>"
                                           for r in body) + "</tbody></table>")
            table.clear()
    for block in text.split("\n"):
        line = block.strip()
        if line.startswith("|"):
            table.append([c.strip() for c in line.strip("|").split("|")])
            continue
        flush()
        if line:
            out.append(f"<p>{_text(line)}</p>")
    flush()
    return "\n".join(out)


@dataclass
class Report:
    """One run's report.

    Parameters
    ----------
    title : str
        What was run (data set, transition).
    options : dict
        The run's options and settings, name -> value (the data set, the closed form's form, the
        pitch control, the rate...), shown as given.
    """

    title: str
    options: dict
    warnings: list = field(default_factory=list)
    summary: str = ""
    tables: list = field(default_factory=list)
    figures: list = field(default_factory=list)

    def table(self, heading: str, content: pd.DataFrame | str, note: str = "") -> None:
        """Add a table: a DataFrame, or Markdown already made (``table1_markdown``).

        Parameters
        ----------
        heading : str
        content : pandas.DataFrame or str
        note : str
            A sentence under the heading: what the table is, its units.
        """
        self.tables.append((heading, content if isinstance(content, str) else markdown_table(content), note))

    def figure(self, path: Path, caption: str) -> None:
        """Add a figure written by the run.

        Parameters
        ----------
        path : Path
            The PNG, in the output folder.
        caption : str
        """
        self.figures.append((Path(path), caption))

    def write(self, out: Path) -> list:
        """Write ``report.html`` and ``report.md`` into ``out``; returns their paths.

        Parameters
        ----------
        out : Path
            The run's output folder (the figures lie under it).
        """
        out = Path(out)
        import jsbsim
        import pandas as pd

        # no date: a rerun writes the same bytes, as every other output of the tools
        stamp = f"pyanalysis {__version__}, JSBSim {jsbsim.__version__}"
        warnings = self.warnings or ["none"]
        options = markdown_table(pd.DataFrame({"option": list(self.options),
                                               "value": [str(v) for v in self.options.values()]}))
        md = [f"# {self.title}", "", stamp, "", "## Options", "", options, "", "## Warnings", ""]
        md += [f"- {w}" for w in warnings]
        if self.summary:
            md += ["", "## Summary", "", "```", self.summary, "```"]
        for heading, text, note in self.tables:
            md += ["", f"## {heading}", ""] + ([note, ""] if note else []) + [text]
        if self.figures:
            md += ["", "## Figures"]
        for path, caption in self.figures:
            md += ["", f"![{caption}]({path.relative_to(out).as_posix()})", "", f"*{caption}*"]
        (out / "report.md").write_text("\n".join(md) + "\n")

        e = _text
        body = [f"<h1>{e(self.title)}</h1>", f"<p class='stamp'>{e(stamp)}</p>", "<h2>Options</h2>",
                _markdown_to_html(options), "<h2>Warnings</h2>",
                "<ul>" + "".join(f"<li>{e(w)}</li>" for w in warnings) + "</ul>"]
        if self.summary:
            body += ["<h2>Summary</h2>", f"<pre>{e(self.summary)}</pre>"]
        for heading, text, note in self.tables:
            body += [f"<h2>{e(heading)}</h2>"] + ([f"<p>{e(note)}</p>"] if note else []) + [_markdown_to_html(text)]
        if self.figures:
            body.append("<h2>Figures</h2>")
        for path, caption in self.figures:
            data = base64.b64encode(path.read_bytes()).decode("ascii")
            body.append(f"<figure><img alt='{html.escape(caption, quote=True)}' src='data:image/png;base64,{data}'>"
                        f"<figcaption>{e(caption)}</figcaption></figure>")
        style = ("body{font-family:sans-serif;max-width:1320px;margin:1em auto;padding:0 1em}"
                 "table{border-collapse:collapse;font-size:small;margin:0.5em 0}"
                 "td,th{border:1px solid #bbb;padding:2px 6px;text-align:right}th{background:#eee}"
                 "img{max-width:100%}figcaption{font-style:italic}.stamp{color:#555}")
        (out / "report.html").write_text("<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'>"
                                         f"<title>{e(self.title)}</title><style>{style}</style></head><body>\n"
                                         + "\n".join(body) + "\n</body></html>\n")
        return [out / name for name in REPORT_FILES]


FIGURE_CAPTIONS = {
    "time_history.png": "The flight against time",
    "performance.png": "Nozzle angle, angle of attack and climb angle against airspeed (thesis Figs. 15-18)",
    "derivatives_body_ac.png": "The derivatives, body axes about the wing-body a.c. (Table I's axes; thesis Figs. 19-26)",
    "derivatives_body_cg.png": "The derivatives, body axes about the CG (thesis Figs. 27-36)",
    "derivatives_wind_ac.png": "The derivatives, wind axes about the wing-body a.c.",
    "roots.png": "The longitudinal roots, by speed band (thesis Figs. 37-42)",
    "lateral_roots.png": "The lateral-directional roots (JSBSim)",
}
"""The figures a transition report shows, in order, with their captions."""


def worst_level_by_speed(hq: pd.DataFrame, source: str = "jsbsim") -> pd.DataFrame:
    """Per speed, the worst level of the applied clauses, open loop and with the SAS, and the
    clause that sets it (``handling_qualities.csv``; 4 is worse than Level 3).

    Parameters
    ----------
    hq : pandas.DataFrame
        ``handling_qualities.csv``.
    source : str
        Whose derivatives.
    """
    import pandas as pd
    worst = {}  # (V, sas) -> the first row of the largest level (as idxmax), in records: no groupby
    for r in hq.to_dict("records"):
        if r["source"] != source or pd.isna(r["level"]):
            continue
        key = (r["V_kts"], bool(r["sas"]))
        if key not in worst or r["level"] > worst[key]["level"]:
            worst[key] = r
    if not worst:
        return pd.DataFrame(columns=["V_kts", "open loop", "with SAS"])
    table = {}
    for (V, sas), w in sorted(worst.items()):
        table.setdefault(V, {})["with SAS" if sas else "open loop"] = \
            f"{int(w['level'])} ({w['mode_name']}: {w['criterion']} = {w['value']:.3g})"
    columns = sorted({c for cells in table.values() for c in cells})
    return pd.DataFrame([{"V_kts": V, **{c: cells.get(c, np.nan) for c in columns}} for V, cells in table.items()],
                        columns=["V_kts", *columns])


def transition_report(out: Path, title: str, options: dict, warnings: list, summary: str, derivs: pd.DataFrame,
                      roots: pd.DataFrame, hq: pd.DataFrame, table1_note: str = "",
                      figures: tuple = tuple(FIGURE_CAPTIONS)) -> list:
    """Write the report of a transition run (``accel_transition.py``, ``steady_transition.py``)
    into ``out``; returns the paths written.

    Parameters
    ----------
    out : Path
        The run's output folder; the figures it holds under ``figures/`` are embedded.
    title : str
    options : dict
        The run's options (data set, form, rate...).
    warnings : list of str
        The envelope warnings the tool printed.
    summary : str
        The tool's printed summary.
    derivs, roots, hq : pandas.DataFrame
        derivatives.csv (with Hawker Siddeley's rows), roots.csv, handling_qualities.csv.
    table1_note : str
        What the Table I comparison compares (the steady transition's points are another flight).
    figures : tuple of str
        The figures this run wrote (names of :data:`FIGURE_CAPTIONS`); others in the folder are
        an earlier run's and are not shown.
    """
    r = Report(title, options, list(warnings), summary)
    r.table("JSBSim against Table I", table1_markdown(derivs), table1_note or
            "Body axes about the wing-body a.c.; each cell JSBSim / Hawker Siddeley. Table I is never fitted.")
    if (derivs["source"] == "closed_form").any():
        r.table("The thesis's closed form against Table I", table1_markdown(derivs, source="closed_form"),
                "The closed form (Sec. IV) at the same points; each cell closed form / Hawker Siddeley.")
    js = roots[(roots["source"] == "jsbsim") & (roots.get("plane", "longitudinal") == "longitudinal")]
    r.table("Longitudinal roots (JSBSim)", js[["point", "V_kts", "re", "im", "t_double_s", "t_half_s", "period_s",
                                               "mode_name"]],
            "About the CG, stick fixed; re (1/s), im (rad/s), times (s); a time is empty where it does not apply "
            "(a stable root does not double, an unstable one does not halve, a real one has no period).")
    r.table("Handling-qualities levels (JSBSim)", worst_level_by_speed(hq),
            "The worst level of the applied clauses at each speed and the clause that sets it "
            "(handling_qualities.csv has every clause).")
    for name in figures:
        f, caption = Path(out) / "figures" / name, FIGURE_CAPTIONS[name]
        if f.is_file():
            r.figure(f, caption)
    return r.write(out)
