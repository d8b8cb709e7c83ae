"""Markdown of the comparison with Table I and of the Section VI statements (docs/validation.md).

Formats what :mod:`pyanalysis.comparison` computes: the closed form at Table I's rows
against Hawker Siddeley (:func:`report`, with the sensitivity table), the Section VI rows
(:func:`section_vi_roots`, :func:`section_vi_forms`) and what each difference between the
forms decides (:func:`form_effects_table`, :func:`nonaccelerating_form_effects`).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..comparison.section_vi import EFFECT_COLUMNS
from ..comparison.closed_form_at_table1 import TARGET

__all__ = ["report", "section_vi_roots", "section_vi_forms", "form_effects_table", "nonaccelerating_form_effects"]


def _fmt(x, digits=4):
    return f"{x:.{digits}g}"


def report(t: pd.DataFrame, cf: pd.DataFrame, sens: pd.DataFrame) -> tuple[str, str, str, str]:
    """The Markdown tables of docs/validation.md.

    Parameters
    ----------
    t : pandas.DataFrame
        Table I (:func:`pyanalysis.thesis.hawker_siddeley.load_table1`).
    cf : pandas.DataFrame
        :func:`pyanalysis.comparison.closed_form_at_table1.closed_form_at_table1` at its rows.
    sens : pandas.DataFrame
        :func:`pyanalysis.comparison.sensitivity.sensitivity`.

    Returns
    -------
    main, others, wind, sensitivity : str
        X_u, Z_w, M_q against the target; the other body-axis derivatives; the wind-axis
        ones; the sensitivity table.
    """
    lines = ["| V kt | alpha deg | nozzle deg | " + " | ".join(
        f"{k} HS / ours ({'%'})" for k in ("Xu", "Zw", "Mq")) + " |", "|---" * 6 + "|"]
    for (_, r), (_, c) in zip(t.iterrows(), cf.iterrows()):
        cells = []
        for k, hs in (("Xu", r.Xu_b), ("Zw", r.Zw_b), ("Mq", r.Mq_w)):
            ours = c[f"{k}_b"]
            err = (ours - hs) / abs(hs)
            flag = "" if abs(err) <= TARGET[k] else " **miss**"
            cells.append(f"{_fmt(hs, 3)} / {_fmt(ours, 3)} ({err:+.0%}){flag}")
        lines.append(f"| {r.V_kts:.0f} | {r.alpha_deg:g} | {c.nozzle_deg:.1f} | " + " | ".join(cells) + " |")
    main = "\n".join(lines)

    lines = ["| V kt | " + " | ".join(f"{k} HS / ours" for k in ("Xw", "Zu", "Mu", "Mw")) + " | Mwdot ours |",
             "|---" * 6 + "|"]
    for (_, r), (_, c) in zip(t.iterrows(), cf.iterrows()):
        cells = [f"{_fmt(r[f'{k}_b'], 3)} / {_fmt(c[f'{k}_b'], 3)}" for k in ("Xw", "Zu", "Mu", "Mw")]
        lines.append(f"| {r.V_kts:.0f} | " + " | ".join(cells) + f" | {_fmt(c.Mwdot_b, 3)} |")
    others = "\n".join(lines)

    lines = ["| V kt | " + " | ".join(f"{k}' HS / ours" for k in ("Xu", "Xw", "Zu", "Zw", "Mu", "Mw", "Mq")) + " |",
             "|---" * 8 + "|"]
    for (_, r), (_, c) in zip(t.iterrows(), cf.iterrows()):
        cells = [f"{_fmt(r[f'{k}_w'], 3)} / {_fmt(c[f'{k}_w'], 3)}" for k in ("Xu", "Xw", "Zu", "Zw", "Mu", "Mw", "Mq")]
        lines.append(f"| {r.V_kts:.0f} | " + " | ".join(cells) + " |")
    wind = "\n".join(lines)

    lines = ["| estimate at an end of its range | " + " | ".join(sens.columns) + " |", "|---" * (1 + len(sens.columns)) + "|"]
    for label, row in sens.iterrows():
        lines.append(f"| {label} | " + " | ".join(f"{v:.0%}" for v in row) + " |")
    sens_md = "\n".join(lines)
    return main, others, wind, sens_md


def section_vi_roots(rows) -> str:
    """Markdown: the thesis's Section VI statements on the stability roots beside this
    model's, both transitions (the Appendix B and C ports, roots about the CG).

    Parameters
    ----------
    rows : list of (str, str, str)
        :func:`pyanalysis.comparison.section_vi.section_vi_rows`.
    """
    lines = ["| where | thesis (Sec. VI) | this model (thesis programs on its data) |", "|---|---|---|"]
    lines += [f"| {a} | {b} | {c} |" for a, b, c in rows]
    return "\n".join(lines)


def section_vi_forms(labels, cols) -> str:
    """Markdown: Section VI's statements beside the roots of each (data set, form).

    Parameters
    ----------
    labels : sequence of str
        The column labels.
    cols : list of list
        :func:`pyanalysis.comparison.section_vi.section_vi_columns`, one per label.
    """
    head = "| where | thesis (Sec. VI) | " + " | ".join(labels) + " |"
    lines = [head, "|" + "---|" * (2 + len(labels))]
    for i, (where, thesis, _) in enumerate(cols[0]):
        lines.append(f"| {where} | {thesis} | " + " | ".join(c[i][2] for c in cols) + " |")
    return "\n".join(lines)


def form_effects_table(e: pd.DataFrame) -> str:
    """Markdown of :func:`pyanalysis.comparison.section_vi.form_effects`: the thesis's values,
    then each variant; in the one-erratum rows a value is shown only where it differs from the
    Fortran form's.

    Parameters
    ----------
    e : pandas.DataFrame
        :func:`~pyanalysis.comparison.section_vi.form_effects`.
    """
    head = "| | " + " | ".join(c[1] for c in EFFECT_COLUMNS) + " |"
    lines = [head, "|" + "---|" * (1 + len(EFFECT_COLUMNS)),
             "| thesis (Sec. VI) | " + " | ".join(f"{c[2]:g}" for c in EFFECT_COLUMNS) + " |"]
    fortran = e[e.variant == "fortran"].iloc[0]

    def cell(v, ref=None):
        if not np.isfinite(v):
            return "none"
        if ref is not None and np.isfinite(ref) and abs(v - ref) <= 5e-4 * max(1.0, abs(ref)):
            return "="
        return f"{v:.3g}" if abs(v) < 100 else f"{v:.0f}"

    for _, r in e.iterrows():
        one = r.variant.startswith("fortran, ")
        cells = [cell(r[c[0]], fortran[c[0]] if one else None) for c in EFFECT_COLUMNS]
        lines.append(f"| {r.variant} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def nonaccelerating_form_effects(rows) -> str:
    """Markdown: the nonaccelerating transition's Section VI statements in each form, and in
    the Fortran form with each erratum's term alone taken derived ("=": as the Fortran form).

    Parameters
    ----------
    rows : list of (str, list)
        :func:`pyanalysis.comparison.section_vi.nonaccelerating_form_rows`.
    """
    head = "| | " + " | ".join(where.replace("nonaccelerating, ", "") for where, _, _ in rows[0][1]) + " |"
    lines = [head, "|" + "---|" * (1 + len(rows[0][1])),
             "| thesis (Sec. VI) | " + " | ".join(thesis for _, thesis, _ in rows[0][1]) + " |"]
    fortran = rows[2][1]
    for label, r in rows:
        one = label.startswith("fortran, ")
        lines.append(f"| {label} | " + " | ".join("=" if one and c == f[2] else c
                                                   for (_, _, c), f in zip(r, fortran)) + " |")
    return "\n".join(lines)
