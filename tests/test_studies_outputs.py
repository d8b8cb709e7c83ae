"""pyanalysis.studies.outputs: the outputs a study may ask for, computed from one transition.

What is checked, and where each expectation comes from:

* ``parse_output`` and ``output_unit``: the three forms of name the module documents, each
  derivative's unit as the README's units table gives it (typed here), and a clear error for a
  name of none of the forms;
* ``evaluate_outputs`` on a transition made up here with chosen roots: the worst time to double
  ln 2 / sigma, its speed and period 2 pi / omega (worked out by hand), in and out of a window,
  the largest real part, where every root turns stable (the first point after the last unstable
  one), the linear interpolation in airspeed and NaN beyond the speeds reached;
* ``track_of`` on the thesis's Appendix B port: its roots are the eigenvalues of the Section V
  equations (thesis lines 1103, 1119, 1133, written out here and solved with numpy.linalg.eigvals)
  at the point's derivatives, and the worst time to double over the transition is ln 2 over the
  largest real part of those roots.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from pyanalysis.derivatives import Derivatives
from pyanalysis.stability import modes
from pyanalysis.studies import outputs as O

from conftest import quotes_off_their_lines, thesis_lines

THESIS_QUOTES = {
    1103: "X_u u + X_w w - g\\theta \\cos\\theta_0 = \\dot{u} + qw_0",
    1119: "Z_u u + Z_w w + Z_{\\dot{w}} \\dot{w} - \\dot{w} + Z_q q + u_0 q - g\\theta \\sin\\theta_0 = 0",
    1133: "M_u u + M_w w + M_{\\dot{w}} \\dot{w} + M_q q",
}
# README.md, "Units of the outputs": the derivatives' units
README_UNITS = {"Xu": "1/s", "Xw": "1/s", "Zu": "1/s", "Zw": "1/s", "Mq": "1/s", "Zq": "ft/s per rad/s",
                "Mu": "1/(ft s)", "Mw": "1/(ft s)", "Mwdot": "1/ft", "Zwdot": "dimensionless"}
G = 32.174


def test_thesis_quotes_are_on_their_lines():
    """Every thesis line this file cites holds the text quoted for it (whitespace-normalised)."""
    bad = quotes_off_their_lines(thesis_lines(), THESIS_QUOTES)
    assert not bad, bad


def test_parse_output_reads_the_three_forms_and_refuses_others():
    """A scalar by its name, ``<D>_<cg|ac>@<V>kt`` (body axes about the CG or the a.c.) and
    ``max_re@<V>kt``; a name of none of these forms, or of a derivative the closed form does not
    have, is a KeyError that lists the accepted forms."""
    assert O.parse_output("worst_t_double_s") == ("scalar", "worst_t_double_s")
    assert O.parse_output("Mw_cg@100kt") == ("derivative", "Mw", "body_cg", 100.0)
    assert O.parse_output("Xu_ac@62.5kt") == ("derivative", "Xu", "body_ac", 62.5)
    assert O.parse_output("max_re@40kt") == ("root", 40.0)
    for bad in ("Mv_cg@100kt", "Mw_wind@100kt", "Mw_cg@100", "max_re", "worst_t2"):
        with pytest.raises(KeyError, match="max_re@<V>kt"):
            O.parse_output(bad)


def test_output_units_are_the_readmes():
    """Each derivative output's unit is the README's units table's (typed here); roots per
    second; the scalars their own (time to double in s, speeds in kt)."""
    for d, unit in README_UNITS.items():
        assert O.output_unit(f"{d}_cg@100kt") == unit, d
    assert O.output_unit("max_re@50kt") == "1/s"
    assert O.output_unit("worst_t_double_s") == "s" and O.output_unit("stable_from_kts") == "kt"


def _made_up():
    """Four points: an unstable real root at 0 kt, an unstable pair at 50 kt, all stable at 100 and
    150 kt; M_w about the CG 0.004, 0.002, -0.002, -0.010 1/(ft s)."""
    roots = {0.0: [0.1, -0.5, complex(-0.2, 0.3), complex(-0.2, -0.3)],
             50.0: [complex(0.05, 0.4), complex(0.05, -0.4), -1.0, -2.0],
             100.0: [complex(-0.1, 1.0), complex(-0.1, -1.0), complex(-0.01, 0.2), complex(-0.01, -0.2)],
             150.0: [complex(-0.2, 1.5), complex(-0.2, -1.5), complex(-0.02, 0.1), complex(-0.02, -0.1)]}
    mw = {0.0: 0.004, 50.0: 0.002, 100.0: -0.002, 150.0: -0.010}
    out = []
    for V, r in roots.items():
        r = np.array(r, dtype=complex)
        d = Derivatives(Mw=mw[V], Xu=-0.02)
        out.append(O.Track(V_kts=V, alpha_deg=2.0 + V / 50.0, derivs={"body_cg": d, "body_ac": d}, roots=r,
                           modes=modes(r)))
    return out


def test_evaluate_outputs_on_a_made_up_transition():
    """Worked by hand: the worst instability is the real root at 0 kt, ln 2/0.1 = 6.93 s, no
    period; in the window 20-200 kt it is the pair at 50 kt, ln 2/0.05 = 13.9 s, period
    2 pi/0.4 = 15.7 s; the largest real part 0.1 1/s (over the whole transition); every root stable
    from 100 kt; the end at 150 kt; the largest alpha 5 deg; M_w at 75 kt halfway between 0.002 and
    -0.002, i.e. 0, and 0.003 at 25 kt; the largest real part at 25 kt halfway between 0.1 and
    0.05; NaN beyond 150 kt. Round-off only."""
    tr = _made_up()
    names = ["worst_t_double_s", "worst_re_per_s", "worst_V_kts", "worst_period_s", "stable_from_kts", "end_V_kts",
             "max_alpha_deg", "Mw_cg@75kt", "Mw_ac@25kt", "max_re@25kt", "Mw_cg@200kt", "max_re@160kt"]
    out = O.evaluate_outputs(tr, names)
    assert out["worst_t_double_s"] == pytest.approx(math.log(2) / 0.1, rel=1e-12)
    assert out["worst_re_per_s"] == pytest.approx(0.1, rel=1e-12)
    assert out["worst_V_kts"] == 0.0 and math.isnan(out["worst_period_s"])
    assert out["stable_from_kts"] == 100.0 and out["end_V_kts"] == 150.0
    assert out["max_alpha_deg"] == pytest.approx(5.0)
    assert out["Mw_cg@75kt"] == pytest.approx(0.0, abs=1e-15) and out["Mw_ac@25kt"] == pytest.approx(0.003, rel=1e-12)
    assert out["max_re@25kt"] == pytest.approx(0.075, rel=1e-12)
    assert math.isnan(out["Mw_cg@200kt"]) and math.isnan(out["max_re@160kt"])
    win = O.evaluate_outputs(tr, ["worst_t_double_s", "worst_V_kts", "worst_period_s"], window_kts=(20.0, 200.0))
    assert win["worst_t_double_s"] == pytest.approx(math.log(2) / 0.05, rel=1e-12)
    assert win["worst_V_kts"] == 50.0 and win["worst_period_s"] == pytest.approx(2 * math.pi / 0.4, rel=1e-12)


def test_a_transition_with_no_unstable_root():
    """No unstable root: the worst time to double is inf (the documented "none"), its speed and
    period NaN, and every root is stable from the first point."""
    tr = _made_up()[2:]
    out = O.evaluate_outputs(tr, ["worst_t_double_s", "worst_V_kts", "worst_period_s", "stable_from_kts"])
    assert out["worst_t_double_s"] == math.inf and math.isnan(out["worst_V_kts"])
    assert math.isnan(out["worst_period_s"]) and out["stable_from_kts"] == 100.0


def _section_v(dv, u0, w0, theta0):
    """The Section V equations (thesis lines 1103, 1119, 1133; theta_dot = q), written out here as a
    state matrix on (u, w, q, theta): the Z equation solved for w_dot, put into M's M_wdot term."""
    c, s = math.cos(theta0), math.sin(theta0)
    Xrow = np.array([dv.Xu, dv.Xw, -w0, -G * c])
    Wrow = np.array([dv.Zu, dv.Zw, dv.Zq + u0, -G * s]) / (1.0 - dv.Zwdot)
    Mrow = np.array([dv.Mu, dv.Mw, dv.Mq, 0.0]) + dv.Mwdot * Wrow
    return np.array([Xrow, Wrow, Mrow, [0.0, 0.0, 1.0, 0.0]])


def test_track_of_the_thesis_port_and_its_worst_root(data):
    """The Appendix B port's points as tracks: each track's roots are the eigenvalues of the
    Section V equations at that point's derivatives about the CG (numpy, 1e-8 of the largest root:
    two eigen-solutions of the same 4x4 matrix), and the worst time to double over the transition
    is ln 2 over the largest real part among them (1e-9)."""
    from pyanalysis.thesis.transition_programs import accelerating
    pts = accelerating(data)
    tr = O.track_of(pts, "closed_form")
    assert [t.V_kts for t in tr] == [p.V_kts for p in pts]
    sig = []
    for p, t in zip(pts, tr):
        assert t.derivs["body_cg"] is p.body_cg and t.derivs["body_ac"] is p.body_ac
        lam = np.linalg.eigvals(_section_v(p.body_cg, p.state.u_fps, p.state.w_fps, math.radians(p.theta_deg)))
        scale = max(1.0, np.abs(lam).max())
        assert np.allclose(np.sort_complex(t.roots), np.sort_complex(lam), atol=1e-8 * scale), p.V_kts
        sig.append(lam.real.max())
    out = O.evaluate_outputs(tr, ["worst_t_double_s", "end_V_kts"])
    assert out["worst_t_double_s"] == pytest.approx(math.log(2) / max(sig), rel=1e-9)
    assert out["end_V_kts"] == pytest.approx(pts[-1].V_kts, rel=1e-12)
