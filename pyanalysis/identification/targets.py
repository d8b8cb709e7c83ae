"""The thesis's reported results of the accelerating transition: the reconstruction's targets.

Each target is one statement of the thesis about its *accelerating* transition
(Sec. III and VI), typed once here with the line of the thesis text it comes
from, a quote that is on that line, and a tolerance that reflects how the
thesis states it:

* a plainly printed number: half a unit of its last digit ("4.8 deg": 0.05);
* "about" or "approximately": one unit of the last digit ("about 55 sec": 5 s;
  "approximately 100 kts": 10 kt);
* a speed at which something happens, read from the port's 1 s steps: no finer
  than half the port's speed step there (about 7 kt near 110 kt);
* a root stated at a speed ("1.65 sec" at about 30 kt, "2.5 sec" at 110 kt, the
  period "21.8 sec"): no finer than half the change of that root between the
  port's samples around the speed, which the 1 s steps cannot resolve below
  (about 0.5 s for the real root near 30 kt, 1 s for the oscillation near
  110 kt, 1 s for its period); the coarser of the rules wins.

With the attitude held at 6 deg the climb angle is 6 deg less alpha exactly, so
the thesis's end climb angle, minimum climb angle and its speed are the same
constraints as the end alpha, the maximum alpha and its speed, and are not
typed again (the thesis's 4.8 + 1 deg is 0.2 deg short of 6: a rounding of its
own).

Each target has an extractor that reads the same quantity from the port of the
thesis's Appendix B program (a list of
:class:`~pyanalysis.thesis.transition_programs.TransitionPoint`, 1 s Euler steps).

Nothing here comes from Hawker Siddeley's Table I or from the nonaccelerating
transition (Appendix C): they are held out for validation
(``tests/test_identification_targets.py`` checks it).

"The completion of the transition" is read, by default, as the Fortran's last
printed point (docs/errata.md E31): the program stops when the nozzle angle,
decremented, falls below 0.1 rad (``IF(DELJ.LT.0.1) GO TO 70``), so its last
point has the nozzles at 7 deg, at 22 s. The text's "completed in about 23
seconds" lies between the two readings and settles neither; Sec. III's "until
the nozzle angle reaches zero" speaks for the other, the nozzles at 0 deg
(``end="nozzles_zero"``), which is fitted and reported beside.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np

from ..thesis.transition_programs import isa_speed_of_sound_fps
from ..errors import InputError

__all__ = ["Target", "TARGETS", "END_READINGS", "end_point", "evaluate_targets"]

END_READINGS = ("fortran", "nozzles_zero")
"""How "the completion of the transition" is read (docs/errata.md E31)."""

FORTRAN_STOP_RAD = 0.1
"""App. B: ``IF(DELJ.LT.0.1) GO TO 70`` after the nozzle angle is decremented."""

H_FT = 500.0
"""The port's altitude [ft] (the transitions fly at 500 ft; the thesis gives none)."""


@dataclass(frozen=True)
class Target:
    """One reported result of the thesis's accelerating transition.

    Attributes
    ----------
    name : str
    value : float
        The thesis's number, in ``unit``.
    tolerance : float
        How precisely the thesis states it, in ``unit`` (see the module docstring).
    unit : str
    line : int
        Line of ../shared/thesis/GAM-AE-68-11-winters-1968.txt.
    quote : str
        Text on that line.
    extract : callable
        (points, end) -> the same quantity from the Appendix B port; NaN if the port
        has no such thing (e.g. no unstable oscillation near 110 kt).
    """

    name: str
    value: float
    tolerance: float
    unit: str
    line: int
    quote: str
    extract: Callable


def end_point(points, end: str = "fortran"):
    """The point of "the completion of the transition" under a reading of it.

    Parameters
    ----------
    points : list of TransitionPoint
        The Appendix B port, 1 s steps, from the hover to the nozzles at 0 deg.
    end : {"fortran", "nozzles_zero"}
        The Fortran's last printed point (the last with the nozzle angle at or above
        0.1 rad before its decrement takes it below), or the nozzles at 0 deg.
    """
    if end not in END_READINGS:
        raise InputError(f"end must be one of {END_READINGS}, got {end!r}")
    if end == "nozzles_zero":
        return points[-1]
    stop = math.degrees(FORTRAN_STOP_RAD)
    printed = [p for p in points if p.nozzle_deg >= stop]
    return printed[-1]


def _V(points):
    return np.array([p.V_kts for p in points])


def _at_speed(points, V_kts, attr):
    V = _V(points)
    y = np.array([getattr(p, attr) for p in points])
    return float(np.interp(V_kts, V, y)) if V.max() >= V_kts else math.nan


def _alpha_rate_at(points, V_kts):
    V = _V(points)
    i = int(np.searchsorted(V, V_kts))
    if i == 0 or i >= len(points):
        return math.nan
    a, b = points[i - 1], points[i]
    return (b.alpha_deg - a.alpha_deg) / (b.t_s - a.t_s)


def _flying(points):
    return [p for p in points if p.V_kts >= 30.0]


def _argmax(points, key):
    pts = _flying(points)
    return max(pts, key=key) if pts else None


def _unstable_real_t2(p):
    t = [m.t_double_s for m in p.modes if m.re > 0 and m.is_real]
    return min(t) if t else math.nan


def _speed_at_nozzle(points, nozzle_deg):
    noz = np.array([p.nozzle_deg for p in points])[::-1]  # nozzle angle falls with time
    return float(np.interp(nozzle_deg, noz, _V(points)[::-1]))


def _worst_oscillation(points, lo=30.0, hi=135.0):
    cands = [(m, p) for p in points if lo <= p.V_kts <= hi for m in p.modes if m.re > 0 and not m.is_real]
    return min(cands, key=lambda c: c[0].t_double_s) if cands else (None, None)


def _stable_from(points):
    unstable = [p.V_kts for p in points if any(m.re > 0 for m in p.modes)]
    later = [p.V_kts for p in points if not unstable or p.V_kts > max(unstable)]
    return min(later) if later else math.nan


def _end_mode(points, end, label, attr):
    m = {x.label: x for x in end_point(points, end).modes}.get(label)
    v = getattr(m, attr) if m is not None else None
    return math.nan if v is None else float(v)


def _hover(points, label):
    m = [x for x in points[0].modes if x.label == label and x.re > 0]
    return m[0].t_double_s if m else math.nan


def _mach(p):
    return p.V_fps / isa_speed_of_sound_fps(H_FT)


_TARGETS = [
    # Performance (Sec. III, VI)
    ("end Mach", 0.31, 0.01, "-", 1175, "the Mach number at the completion of the transition is about .31",
     lambda pts, end: _mach(end_point(pts, end))),
    ("end alpha", 2.0, 0.05, "deg", 1167, "the calculated α 2.0",
     lambda pts, end: end_point(pts, end).alpha_deg),
    ("maximum alpha", 4.8, 0.05, "deg", 1167, "the calculated values only 4.8",
     lambda pts, end: max(p.alpha_deg for p in _flying(pts))),
    ("speed of the maximum alpha", 100.0, 10.0, "kt", 1167, "were at approximately 100 kts",
     lambda pts, end: _argmax(pts, lambda p: p.alpha_deg).V_kts),
    ("speed at a nozzle angle of 30 deg", 110.0, 7.0, "kt", 1217, "$\\delta_j = 30^\\circ$ or $V = 110$ kts",
     lambda pts, end: _speed_at_nozzle(pts, 30.0)),
    ("alpha at 30 kt", -5.0, 0.5, "deg", 1205, "At a velocity of 30 kts, the angle of attack is -5°",
     lambda pts, end: _at_speed(pts, 30.0, "alpha_deg")),
    ("nozzle angle at 30 kt", 55.0, 0.5, "deg", 1205, "the nozzle angle is 55°",
     lambda pts, end: _at_speed(pts, 30.0, "nozzle_deg")),
    ("alpha rate at 30 kt", 3.0, 1.0, "deg/s", 1233, "at 30 kts the angle of attack is changing about 3 degrees",
     lambda pts, end: _alpha_rate_at(pts, 30.0)),
    # Stability (Sec. VI, "Stability of the Accelerating Transition")
    ("hover: unstable real root, time to double", 6.5, 0.05, "s", 1231,
     "The unstable real root causes a time to double amplitude of 6.5 sec",
     lambda pts, end: _hover(pts, "unstable real")),
    ("hover: unstable oscillation, time to double", 8.0, 0.5, "s", 1231,
     "a time to double amplitude of 8 sec",
     lambda pts, end: _hover(pts, "unstable oscillatory")),
    # "As the airspeed increased to 30 kts the one positive real root increases ... At about
    # 30 kts ... 1.65 sec": the fastest real divergence before the airfoils fly.
    ("30 kt: unstable real root, time to double", 1.65, 0.25, "s", 1231,
     "a time to double amplitude of 1.65 sec",
     lambda pts, end: min((t for p in pts if 0 < p.V_kts < 30.0 if math.isfinite(t := _unstable_real_t2(p))),
                          default=math.nan)),
    ("worst oscillation near 110 kt, time to double", 2.5, 0.5, "s", 1235,
     "The stability is at its worst at 110 kts when the time to double amplitude is 2.5",
     lambda pts, end: _worst_oscillation(pts)[0].t_double_s if _worst_oscillation(pts)[0] else math.nan),
    ("speed of the worst oscillation", 110.0, 7.0, "kt", 1235, "The stability is at its worst at 110 kts",
     lambda pts, end: _worst_oscillation(pts)[1].V_kts if _worst_oscillation(pts)[1] else math.nan),
    ("period of the worst oscillation", 21.8, 0.5, "s", 1235, "The period of the oscillation is 21.8 sec",
     lambda pts, end: _worst_oscillation(pts)[0].period_s if _worst_oscillation(pts)[0] else math.nan),
    ("every root stable from", 135.0, 7.0, "kt", 1237, "becoming completely stable at about 135 kts",
     lambda pts, end: _stable_from(pts)),
    ("end phugoid period", 55.0, 5.0, "s", 1237, "the phugoid mode has a period of about 55",
     lambda pts, end: _end_mode(pts, end, "phugoid", "period_s")),
    ("end phugoid time to half", 23.0, 0.5, "s", 1237, "with a time to half amplitude of 23 sec",
     lambda pts, end: _end_mode(pts, end, "phugoid", "t_half_s")),
    ("end short period", 2.0, 1.0, "s", 1237, "The short period mode has a period of about 2 secs",
     lambda pts, end: _end_mode(pts, end, "short period", "period_s")),
    ("end short period time to half", 0.7, 0.05, "s", 1237, "me to half amplitude of 0.7 sec",
     lambda pts, end: _end_mode(pts, end, "short period", "t_half_s")),
]

TARGETS = tuple(Target(n, v, tol, u, line, quote, f) for n, v, tol, u, line, quote, f in _TARGETS)
"""The targets, in a fixed order (the residual vector's)."""


def evaluate_targets(points, end: str = "fortran") -> np.ndarray:
    """Each target's quantity from the Appendix B port, in :data:`TARGETS` order.

    Parameters
    ----------
    points : list of TransitionPoint
    end : {"fortran", "nozzles_zero"}
        The reading of "the completion of the transition" (:func:`end_point`).

    Returns
    -------
    numpy.ndarray
        NaN where the port has no such quantity.
    """
    out = []
    for t in TARGETS:
        try:
            out.append(float(t.extract(points, end)))
        except (ValueError, TypeError, AttributeError):
            out.append(math.nan)
    return np.array(out)
