"""pyanalysis.identification.targets: the reconstruction's targets are the thesis's
accelerating-transition statements (each quotes its line and prints its number) and hold
nothing held out (Table I, Appendix C, the nonaccelerating transition); the two end readings,
and the 30 kt target's extraction.
"""

import math

import numpy as np
import pytest

from conftest import REPO_ROOT
from pyanalysis.identification.targets import TARGETS, end_point
from pyanalysis.thesis.transition_programs import accelerating


THESIS = REPO_ROOT.parent / "shared" / "thesis" / "GAM-AE-68-11-winters-1968.txt"


@pytest.fixture(scope="module")
def thesis_lines():
    if not THESIS.is_file():
        pytest.skip(f"the thesis text is not at {THESIS}")
    return THESIS.read_text().splitlines()


@pytest.mark.parametrize("target", TARGETS, ids=lambda t: t.name)
def test_each_target_quotes_its_line(thesis_lines, target):
    assert target.quote in thesis_lines[target.line - 1], (target.line, target.quote)


def test_targets_hold_nothing_from_table1_or_appendix_c(thesis_lines):
    """Held out: Table I (its heading to Section V) and Appendix C (to the end of the text),
    and every statement about the nonaccelerating transition."""
    t1 = next(i for i, l in enumerate(thesis_lines, 1) if l.startswith("Table I"))
    sec5 = next(i for i, l in enumerate(thesis_lines, 1) if l.startswith("V. Equations of Motion"))
    appc = next(i for i, l in enumerate(thesis_lines, 1) if l.startswith("Appendix C"))
    nonacc = next(i for i, l in enumerate(thesis_lines, 1) if l.startswith("Stability of the Nonaccelerating"))
    primary = next(i for i, l in enumerate(thesis_lines, 1) if l.startswith("Primary Conclusions"))
    for t in TARGETS:
        assert not t1 <= t.line < sec5 and t.line < appc and not nonacc <= t.line < primary, t.name
        assert "nonaccelerating" not in t.quote.lower(), t.name


def _number_forms(v: float) -> set:
    s = f"{v:g}"
    forms = {s, s.lstrip("0") if s.startswith("0.") else s, f"{v:.1f}"}
    return forms | {f.replace("-", "") for f in forms}


@pytest.mark.parametrize("target", TARGETS, ids=lambda t: t.name)
def test_each_target_value_is_its_quote(target):
    """Where the fit's input comes from: each target's number is printed in its quote (typed from
    the thesis line, not from anywhere else)."""
    assert any(f in target.quote for f in _number_forms(target.value)), (target.value, target.quote)


def test_end_readings(data):
    """E31: the Fortran's last printed point has the nozzles at 7 deg, at 22 s (84 deg less
    22 steps of 3.5 deg; the next step would take them below 0.1 rad = 5.73 deg); the other
    reading is the nozzles at 0 deg, at 24 s."""
    pts = accelerating(data)
    f, z = end_point(pts, "fortran"), end_point(pts, "nozzles_zero")
    assert f.t_s == 22.0 and f.nozzle_deg == pytest.approx(7.0)
    assert z.t_s == 24.0 and z.nozzle_deg == 0.0
    assert math.degrees(0.1) > f.nozzle_deg - 3.5


def test_the_30kt_real_root_target_skips_points_without_one():
    """The fastest real divergence below 30 kt is found even when some of those points have
    none (a NaN there once hid every other point: min() with NaN first returns NaN). Points
    made for the test: below 30 kt one with no unstable real root, one doubling in 4 s, one in
    2 s (the answer), and one above 30 kt doubling in 1 s (outside the target's range)."""
    from types import SimpleNamespace

    from pyanalysis.identification.targets import TARGETS as T
    from pyanalysis.stability import modes

    def point(V, roots):
        return SimpleNamespace(V_kts=V, modes=modes(np.array(roots, dtype=complex)))
    ln2 = math.log(2)
    pts = [point(5.0, [-1.0, -0.5, complex(-0.1, 0.3), complex(-0.1, -0.3)]),
           point(15.0, [-1.0, ln2 / 4.0, complex(-0.1, 0.3), complex(-0.1, -0.3)]),
           point(25.0, [-1.0, ln2 / 2.0, complex(-0.1, 0.3), complex(-0.1, -0.3)]),
           point(35.0, [-1.0, ln2 / 1.0, complex(-0.1, 0.3), complex(-0.1, -0.3)])]
    target = next(x for x in T if x.name.startswith("30 kt"))
    assert target.extract(pts, "fortran") == pytest.approx(2.0, rel=1e-12)
