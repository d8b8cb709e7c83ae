"""pyanalysis.report.validation_tables: the Markdown of the comparison with Table I and of Section VI.

The module formats what it is given; here it is given Table I (the thesis's, its entries typed
with their lines where a cell is checked) beside a closed form made up as Table I times (1 + e)
with e known, and made-up Section VI rows and form effects. Each cell is checked against the
number worked out here: Hawker Siddeley's value, ours, the relative error and the issue's 20 %
flag; the thesis's row of the form effects carries Section VI's numbers (thesis lines 1231-1237);
the "=" and "none" conventions; the row and column counts.
"""

from __future__ import annotations

import math

import pandas as pd
import pytest

from pyanalysis.comparison.section_vi import EFFECT_COLUMNS
from pyanalysis.report import validation_tables as V
from pyanalysis.thesis.hawker_siddeley import load_table1

from conftest import quotes_off_their_lines, thesis_lines

THESIS_QUOTES = {
    1075: "100 .0075 -.31 -.036 .00774 -.0922 -.379 .0045 .0080",   # Table I at 100 kt (body axes, M'_q')
    1231: "time to double amplitude of 6.5 sec",
    1235: "time to double amplitude is 2.5 sec. The period of the oscillation is 21.8 sec",
    1237: "completely stable at about 135 kts",
}
XU_100, ZW_100, MQ_100 = -.036, -.379, -.31   # thesis line 1075
SECTION_VI = "| thesis (Sec. VI) | 6.5 | 8 | 1.65 | 2.5 | 110 | 21.8 | 135 | 2 | 0.7 | 55 | 23 |"   # lines 1231-1237


def test_thesis_quotes_are_on_their_lines():
    """Every thesis line this file cites holds the text quoted for it (whitespace-normalised)."""
    bad = quotes_off_their_lines(thesis_lines(), THESIS_QUOTES)
    assert not bad, bad


def _made_up(t, e):
    """A closed form at Table I's rows: every derivative Table I's times (1 + e[name]) (M_q from
    its wind-axis column), M_wdot 0.001, the nozzle angle 84 - V/3 deg."""
    cf = pd.DataFrame({"V_kts": t.V_kts, "alpha_deg": t.alpha_deg, "nozzle_deg": 84.0 - t.V_kts / 3.0})
    for k in ("Xu", "Xw", "Zu", "Zw", "Mu", "Mw"):
        cf[f"{k}_b"] = t[f"{k}_b"] * (1 + e.get(k, 0.0))
        cf[f"{k}_w"] = t[f"{k}_w"] * (1 + e.get(k, 0.0))
    cf["Mq_b"] = t["Mq_w"] * (1 + e.get("Mq", 0.0))
    cf["Mq_w"] = cf["Mq_b"]
    cf["Mwdot_b"] = 0.001
    return cf


@pytest.fixture(scope="module")
def tables():
    t = load_table1()
    sens = pd.DataFrame({"Xu": [0.117, 0.0], "Mq": [0.0, 0.1245]}, index=["hot thrust slope C5 = 0", "tail area"])
    return t, V.report(t, _made_up(t, {"Xu": 0.25, "Zw": -0.10, "Mq": 0.10, "Mw": 0.5}), sens)


def test_the_main_table_s_cells_and_misses(tables):
    """Each cell is "HS / ours (error)", three figures, the error (ours - HS)/|HS| in per cent, and
    "**miss**" beyond the issue's 20 %: at 100 kt (Table I's X_u -0.036, Z_w -0.379, M_q -0.31,
    thesis line 1075) ours are -0.045, -0.3411, -0.341, errors -25 % (a miss), +10 % and -10 %
    (worked out here); the nozzle angle to 0.1 deg."""
    t, (main, _, _, _) = tables
    row = next(ln for ln in main.splitlines() if ln.startswith("| 100 |"))
    assert row == (f"| 100 | 7 | {84 - 100 / 3:.1f} | -0.036 / -0.045 (-25%) **miss** | -0.379 / -0.341 (+10%) | "
                   f"-0.31 / -0.341 (-10%) |")
    lines = main.splitlines()
    assert len(lines) == 2 + len(t) and lines[1] == "|---" * 6 + "|"
    assert sum("**miss**" in ln for ln in lines) == len(t)   # X_u off by 25 % at every row


def test_the_other_tables(tables):
    """The other body-axis derivatives beside Table I's (M_w +50 %: 0.008 / 0.012 at 100 kt) with
    our M_wdot; the wind-axis ones (primed, HS / ours); the sensitivity in per cent, one row per
    estimate."""
    t, (_, others, wind, sens) = tables
    row = next(ln for ln in others.splitlines() if ln.startswith("| 100 |"))
    assert row.endswith("| 0.008 / 0.012 | 0.001 |")
    assert "Xu' HS / ours" in wind.splitlines()[0] and len(wind.splitlines()) == 2 + len(t)
    assert sens.splitlines()[2:] == ["| hot thrust slope C5 = 0 | 12% | 0% |", "| tail area | 0% | 12% |"]


def test_section_vi_tables():
    """The Section VI rows as a three-column table, and the forms side by side: one row per
    statement, the thesis's words once, each column's text in its order."""
    rows = [("accelerating, hover", "6.5 s", "8.8 s"), ("accelerating, stable from", "about 135 kt", "126 kt")]
    md = V.section_vi_roots(rows).splitlines()
    assert md[2:] == ["| accelerating, hover | 6.5 s | 8.8 s |",
                      "| accelerating, stable from | about 135 kt | 126 kt |"]
    other = [(w, th, "x" + c) for w, th, c in rows]
    forms = V.section_vi_forms(["derived", "Fortran"], [rows, other]).splitlines()
    assert forms[0] == "| where | thesis (Sec. VI) | derived | Fortran |" and forms[1] == "|---|---|---|---|"
    assert forms[2] == "| accelerating, hover | 6.5 s | 8.8 s | x8.8 s |"


def _effects(**fortran_e24):
    cols = [c[0] for c in EFFECT_COLUMNS]
    base = dict(zip(cols, [4.59, 13.2, 1.99, 3.36, 112.0, 23.4, 140.0, 2.15, 0.61, 59.8, 27.2]))
    rows = [{"variant": "derived", **{k: v * 1.5 for k, v in base.items()}}, {"variant": "fortran", **base},
            {"variant": "fortran, E24 derived", **{**base, **fortran_e24}}]
    return pd.DataFrame(rows), cols


def test_form_effects_table_thesis_row_and_equal_cells():
    """The thesis's row carries Section VI's numbers (thesis lines 1231-1237); in a one-erratum
    row a value within 5e-4 (relative, or absolute below 1) of the Fortran form's is "=", another
    is printed (three figures, or whole above 100), and a statement with no unstable root (inf)
    is "none"."""
    e, cols = _effects(**{"worst oscillation near 110 kt, time to double": 6.53, "every root stable from": 126.0,
                          "hover: unstable real root, time to double": 4.59 * (1 + 4e-4),
                          "end phugoid period": math.inf})
    lines = V.form_effects_table(e).splitlines()
    assert lines[2] == SECTION_VI
    assert lines[0].count("|") == len(EFFECT_COLUMNS) + 2
    derived, fortran, one = lines[3], lines[4], lines[5]
    assert derived.startswith("| derived | 6.88 | 19.8 |") and "| 168 |" in derived
    assert fortran.startswith("| fortran | 4.59 | 13.2 | 1.99 | 3.36 | 112 | 23.4 | 140 |")
    cells = [c.strip() for c in one.split("|")[2:-1]]
    assert cells[0] == "=" and cells[1] == "=" and cells[3] == "6.53" and cells[6] == "126" and cells[9] == "none"


def test_nonaccelerating_form_effects_marks_cells_equal_to_the_fortran_form():
    """The nonaccelerating statements per variant: the thesis's words once, the headings without
    "nonaccelerating, ", and in a one-erratum row a cell identical to the Fortran form's as "="
    (the third variant is the Fortran form)."""
    def rows(a, b):
        return [("nonaccelerating, 0-25 kt", "2.5 s", a), ("nonaccelerating, stable from", "about 160 kt", b)]
    variants = [("derived", rows("4.16 s", "130 kt")), ("printed", rows("3 s", "140 kt")),
                ("fortran", rows("2 s", "150 kt")), ("fortran, E16 derived", rows("2 s", "145 kt"))]
    lines = V.nonaccelerating_form_effects(variants).splitlines()
    assert lines[0] == "| | 0-25 kt | stable from |"
    assert lines[2] == "| thesis (Sec. VI) | 2.5 s | about 160 kt |"
    assert lines[5] == "| fortran | 2 s | 150 kt |"
    assert lines[6] == "| fortran, E16 derived | = | 145 kt |"
    assert len({ln.count("|") for ln in lines}) == 1
