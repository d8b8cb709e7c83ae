"""pyanalysis.comparison.validation_results: every number docs/validation.md reports, computed once.

``validation_results`` runs the whole comparison layer (about 7 s without the lateral flight),
so these tests are slow; the lateral section's flight (:func:`pyanalysis.comparison.lateral_checks.
lateral_results`, tested in tests/test_comparison_lateral_checks.py) is replaced by a stand-in here, and
the tests see that its result is passed through. Checked against outside numbers:

* ``table1`` is the thesis's Table I (typed with its lines) and ``misses`` are exactly the rows
  whose relative error, recomputed here from ``cf`` and the typed Table I, exceeds the issue's
  20 %;
* ``xu_breakdown`` (100 kt) adds up to ``cf``'s X_u at 100 kt;
* the aft-CG M_w is at the aft end of the thesis's CG range (0.145 MAC, thesis line 286), and
  moving the CG aft makes the aircraft less stable statically there (M_w larger);
* the optional parts: ``datcom`` from Digital Datcom's stored output, ``reconstructed`` None
  without a reconstructed data set, the Section VI columns of the data sets given.
"""

from __future__ import annotations

import pytest

from pyanalysis.comparison import validation_results as V

from conftest import quotes_off_their_lines, thesis_lines

THESIS_QUOTES = {
    286: "The C.G. range is approximately from 0.095 to 0.145 of the mean aerodynamic chord",
    1073: "50 .003 -.96 -.029 -.0054 -.03 -.173 .0024 .0032",
    1075: "100 .0075 -.31 -.036 .00774 -.0922 -.379 .0045 .0080",
    1079: "200 -.0075 -.72 -.063 .061 -.166 -.630 .0017 -.0074",
}
# Table I, thesis lines 1073-1079: V kt -> (M'_q' = M_q, X_u, Z_w) body axes
TABLE1 = {50: (-.96, -.029, -.173), 75: (-.23, -.036, -.282), 100: (-.31, -.036, -.379), 125: (-.42, -.0407, -.473),
          150: (-.58, -.047, -.508), 175: (-.68, -.053, -.535), 200: (-.72, -.063, -.630)}
CG_AFT_MAC = 0.145    # thesis line 286
STUB = {"stand-in": "lateral_results"}


def test_thesis_quotes_are_on_their_lines():
    """Every thesis line this file cites holds the text quoted for it (whitespace-normalised)."""
    bad = quotes_off_their_lines(thesis_lines(), THESIS_QUOTES)
    assert not bad, bad


@pytest.fixture(scope="module")
def res(data):
    from conftest import REPO_ROOT
    dd = (REPO_ROOT / "tests" / "data" / "datcom" / "datcom.out").read_text()
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr("pyanalysis.comparison.validation_results.lateral_results", lambda *a, **k: STUB)
        return V.validation_results(data, datcom_output=dd)


@pytest.mark.slow
def test_table1_and_its_misses(res):
    """``table1`` is the thesis's Table I (typed: X_u, Z_w body axes, M_q), and ``misses`` lists
    exactly the rows where X_u, Z_w or M_q of ``cf`` differ from it by more than 20 % (the
    issue's target), with that relative error, recomputed here from the typed values."""
    t = res.table1
    assert list(t.V_kts) == list(TABLE1)
    for _, r in t.iterrows():
        assert (r.Mq_w, r.Xu_b, r.Zw_b) == TABLE1[int(r.V_kts)]
    for k, j in (("Mq", 0), ("Xu", 1), ("Zw", 2)):
        want = []
        for (_, c), V_kts in zip(res.cf.iterrows(), TABLE1):
            hs = TABLE1[V_kts][j]
            e = (c[f"{k}_b"] - hs) / abs(hs)
            if abs(e) > 0.20:
                want.append((V_kts, e))
        assert [v for v, _ in res.misses[k]] == [v for v, _ in want], k
        assert [e for _, e in res.misses[k]] == pytest.approx([e for _, e in want], rel=1e-12), k


@pytest.mark.slow
def test_xu_breakdown_adds_up_to_the_closed_form(res):
    """X_u at 100 kt split by force adds up to the closed form's X_u at Table I's 100 kt row
    (body axes; the chain rule term by term). Round-off only: 1e-12."""
    want = float(res.cf[res.cf.V_kts == 100].Xu_b.iloc[0])
    assert sum(res.xu_breakdown.values()) == pytest.approx(want, rel=1e-12)


@pytest.mark.slow
def test_the_aft_cg_is_the_thesis_s_and_is_less_stable(data, res):
    """``mw110_aft`` is M_w near 110 kt with the CG at the aft end of the thesis's range, 0.145
    MAC (thesis line 286; the same call made here), and it is larger than at the estimated 0.12
    MAC, the direction the shift of the moment reference gives (it adds -(m/I_yy) Z_w dx, Z_w < 0;
    the retrimmed transition moves the rest, so only the sign is a closed result). The Fortran
    form's M_w is the same call in that form."""
    from pyanalysis.comparison.section_vi import mw_cg_near
    assert res.mw110_aft == mw_cg_near(data, cg_mac=CG_AFT_MAC)
    assert res.mw110_aft > res.mw110
    assert res.mw110_fortran == mw_cg_near(data, form="fortran")


@pytest.mark.slow
def test_the_optional_parts(res):
    """Without reconstructed data sets ``reconstructed`` is None and the Section VI columns are
    the independent data set's two forms; with Digital Datcom's output, ``datcom`` holds its 52
    rows (10 lateral-directional and 6 longitudinal derivatives at the printed conditions); the
    lateral section is what ``lateral_results`` returned (the stand-in here)."""
    assert res.reconstructed is None
    labels, cols = res.section_vi_forms
    assert labels == ["independent, derived", "independent, Fortran"] and len(cols) == 2
    assert cols[0] == res.section_vi
    assert len(res.datcom) == 52 and {r.term for r in res.datcom} >= {"CLA", "CNB", "CLDA"}
    assert res.lateral is STUB
    assert list(res.form_effects.variant[:3]) == ["derived", "printed", "fortran"]
