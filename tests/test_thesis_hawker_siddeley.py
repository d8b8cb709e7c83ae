"""pyanalysis.thesis.hawker_siddeley: Hawker Siddeley's derivatives as the thesis's Table I prints them.

Every expected value is typed here from the thesis text (AFIT GAM/AE/68-11,
../shared/thesis/GAM-AE-68-11-winters-1968.txt): the table's first half (V, alpha, sin alpha,
cos alpha, sin^2 alpha, X'u', X'w', Z'u', Z'w', M'u') on lines 1064-1070 and its second half
(M'w', M'q', Xu, Xw, Zu, Zw, Mu, Mw) on lines 1073-1079, one row per line;
test_typed_rows_are_on_their_thesis_lines checks each typed row against its line. The
comparison is exact (1e-12): the package's file is a transcription, the printed decimals are
the same decimals. Beyond the transcription, two checks with an outside reference: the printed
sin alpha against math.sin of the printed alpha, and the printed sin^2 alpha against the square
of the printed sin alpha, each within the rounding of the printed digits (so a transcription
slip of a digit in those columns shows as a failure even where the digit is not typed here).

The module's functions take no arguments from a user (the table is package data), so there is
no bad input to refuse.
"""

import math

import pytest

from conftest import thesis_lines
from pyanalysis.thesis.hawker_siddeley import TABLE1_FILE, load_table1, table1_speeds_kts

# thesis line: (V kt, alpha deg, sin a, cos a, sin^2 a, X'u', X'w', Z'u', Z'w', M'u'); "6 1/2" = 6.5
FIRST_HALF = {
    1064: (50, 4.0, .0695, 1, .00483, -.032, -.015, -.04, -.17, .0026),
    1065: (75, 6.5, .113, 1, .0128, -.043, -.025, -.08, -.27, .0040),
    1066: (100, 7.0, .122, 1, .0149, -.050, -.032, -.13, -.36, .0054),
    1067: (125, 6.2, .108, 1, .0117, -.056, -.026, -.16, -.41, .0059),
    1068: (150, 5.5, .096, 1, .0092, -.061, -.002, -.19, -.49, .0036),
    1069: (175, 4.8, .0835, 1, .00697, -.065, .021, -.20, -.52, .0026),
    1070: (200, 3.5, .061, 1, .00372, -.072, .029, -.20, -.62, .0012),
}
# thesis line: (V kt, M'w', M'q', Xu, Xw, Zu, Zw, Mu, Mw)
SECOND_HALF = {
    1073: (50, .003, -.96, -.029, -.0054, -.03, -.173, .0024, .0032),
    1074: (75, .0055, -.23, -.036, .00164, -.055, -.282, .0034, .0060),
    1075: (100, .0075, -.31, -.036, .00774, -.0922, -.379, .0045, .0080),
    1076: (125, .0050, -.42, -.0407, .01305, -.122, -.473, .0054, .0056),
    1077: (150, -.001, -.58, -.047, .039, -.149, -.508, .0037, -.0007),
    1078: (175, -.0055, -.68, -.053, .059, -.162, -.535, .0031, -.0053),
    1079: (200, -.0075, -.72, -.063, .061, -.166, -.630, .0017, -.0074),
}
FIRST_COLUMNS = ("V_kts", "alpha_deg", "sin_alpha", "cos_alpha", "sin2_alpha", "Xu_w", "Xw_w", "Zu_w", "Zw_w",
                 "Mu_w")
SECOND_COLUMNS = ("V_kts", "Mw_w", "Mq_w", "Xu_b", "Xw_b", "Zu_b", "Zw_b", "Mu_b", "Mw_b")
HEADER_LINES = {1060: "Table I", 1061: "Comparison of The Hawker Siddeley Derivatives, Wind and Body Axes"}

# The step of each printed alpha's last digit [deg]: "4" and "7" to the degree, "6 1/2" to the
# half degree, the others to a tenth (lines 1064-1070).
ALPHA_STEP_DEG = {50: 1.0, 75: 0.5, 100: 1.0, 125: 0.1, 150: 0.1, 175: 0.1, 200: 0.1}


def _half_unit(printed_decimals: int) -> float:
    return 0.5 * 10.0 ** -printed_decimals


def _decimals(v: float) -> int:
    """Decimals of a number as typed above (repr of a short decimal is its shortest form)."""
    text = repr(float(v))
    return len(text.split(".")[1]) if "." in text and not text.endswith(".0") else 0


def _rows():
    first = {r[0]: dict(zip(FIRST_COLUMNS, r)) for r in FIRST_HALF.values()}
    second = {r[0]: dict(zip(SECOND_COLUMNS, r)) for r in SECOND_HALF.values()}
    return {v: {**first[v], **second[v]} for v in first}


ROWS = _rows()


@pytest.mark.parametrize("V", list(ROWS), ids=[f"V={v}kt" for v in ROWS])
def test_each_row_is_the_printed_row(V):
    """load_table1()'s row at V holds every printed entry of both halves of Table I, exact."""
    t = load_table1()
    row = t[t.V_kts == V]
    assert len(row) == 1
    got = {k: float(row[k].iloc[0]) for k in ROWS[V]}
    assert got == pytest.approx({k: float(v) for k, v in ROWS[V].items()}, abs=1e-12)


def test_the_speeds_are_table1s_in_its_order():
    """table1_speeds_kts(): the seven printed speeds in the printed order (lines 1064-1070), the
    same as load_table1()'s column; the file is the one the module names."""
    want = tuple(float(r[0]) for _, r in sorted(FIRST_HALF.items()))
    assert table1_speeds_kts() == want == (50.0, 75.0, 100.0, 125.0, 150.0, 175.0, 200.0)
    assert tuple(float(v) for v in load_table1().V_kts) == want
    assert TABLE1_FILE == "table1_hawker_siddeley.csv"


def test_the_units_and_columns():
    """The documented columns: V, alpha, the printed trigonometry, seven wind-axis derivatives
    (M'q' among them), six body-axis ones (the table prints no body M_q), a note."""
    cols = list(load_table1().columns)
    assert cols == ["V_kts", "alpha_deg", "sin_alpha", "cos_alpha", "sin2_alpha",
                    "Xu_w", "Xw_w", "Zu_w", "Zw_w", "Mu_w", "Mw_w", "Mq_w",
                    "Xu_b", "Xw_b", "Zu_b", "Zw_b", "Mu_b", "Mw_b", "note"]


def test_load_table1_returns_a_copy():
    """A caller that edits the frame does not edit the next caller's (the table is cached)."""
    a = load_table1()
    a.loc[:, "Xu_w"] = 0.0
    assert float(load_table1().Xu_w.iloc[0]) == -0.032  # thesis line 1064


@pytest.mark.parametrize("V", list(ROWS), ids=[f"V={v}kt" for v in ROWS])
def test_printed_sin_alpha_is_the_sine_of_the_printed_alpha(V):
    """math.sin of the printed alpha agrees with the printed sin alpha within the two roundings:
    half a unit of sin alpha's last digit, plus half the step of alpha's last printed digit
    (ALPHA_STEP_DEG) times cos(alpha). (At 50 kt the printed .0695 is sin 3.985 deg: "4" deg
    rounded to the degree; at 175 kt .0835 is sin 4.79 deg.)"""
    t = load_table1()
    r = t[t.V_kts == V].iloc[0]
    alpha = math.radians(r.alpha_deg)
    tol = _half_unit(_decimals(ROWS[V]["sin_alpha"])) + math.radians(ALPHA_STEP_DEG[V] / 2.0) * math.cos(alpha)
    assert abs(math.sin(alpha) - r.sin_alpha) <= tol, (math.sin(alpha), r.sin_alpha, tol)


@pytest.mark.parametrize("V", list(ROWS), ids=[f"V={v}kt" for v in ROWS])
def test_printed_sin2_is_the_square_of_the_printed_sin(V):
    """The printed sin^2 alpha is the printed sin alpha squared, rounded: within half a unit of its
    last printed digit (the table's cos alpha = 1 in every row, as printed)."""
    t = load_table1()
    r = t[t.V_kts == V].iloc[0]
    assert abs(r.sin_alpha**2 - r.sin2_alpha) <= _half_unit(_decimals(ROWS[V]["sin2_alpha"]))
    assert r.cos_alpha == 1


def test_typed_rows_are_on_their_thesis_lines():
    """Bookkeeping: each typed row is the text of its thesis line (tab-separated; the degree
    signs and "6 1/2" as printed), and the table's title is on lines 1060-1061."""
    lines = thesis_lines()
    for n, text in HEADER_LINES.items():
        assert lines[n - 1].strip() == text, (n, lines[n - 1])

    def number(cell: str) -> float:
        cell = cell.replace("°", "").strip()
        return 6.5 if cell == "6 1/2" else float(cell)

    for n, row in {**FIRST_HALF, **SECOND_HALF}.items():
        cells = [number(c) for c in lines[n - 1].split("\t")]
        assert cells == pytest.approx([float(v) for v in row], abs=1e-12), (n, lines[n - 1])
