"""The thesis's Section VI stability statements beside this model's.

:func:`section_vi_rows` gives, per statement of Section VI (the hover's roots, the worst
instability in each speed band, where every root turns stable, the end's short period and
phugoid), the thesis's words and this model's roots along the thesis programs' transitions
(the Appendix B and C ports), in any form of the closed form; :func:`form_effects` and
:func:`nonaccelerating_form_rows` what each difference between the forms decides;
:func:`worst_root` the fastest-growing root in a speed band; :func:`mw_cg_near` M_w about
the CG near a speed.
"""

from __future__ import annotations

from dataclasses import replace

import pandas as pd

from ..errors import InputError
from ..identification.targets import TARGETS, evaluate_targets
from ..model import AircraftData
from ..thesis.forms import ERRATA
from ..thesis.transition_programs import accelerating, in_form, nonaccelerating

__all__ = ["worst_root", "section_vi_rows", "section_vi_columns", "EFFECT_COLUMNS", "form_effects",
           "nonaccelerating_form_rows", "form_variants", "mw_cg_near"]

def worst_root(points, lo_kts, hi_kts):
    """The fastest-growing unstable root over points in [lo, hi] kt.

    Parameters
    ----------
    points : sequence
        Points with ``V_kts`` and ``modes`` (thesis or FDM).
    lo_kts, hi_kts : float
        The speed window [kt].

    Returns
    -------
    tuple or None
        (time to double [s], V [kt], mode label, period [s] or None); None if no root is unstable.
    """
    cands = [(m.t_double_s, p.V_kts, m.label, m.period_s) for p in points if lo_kts <= p.V_kts <= hi_kts
             for m in p.modes if m.re > 0]
    return min(cands, default=None)


def section_vi_rows(d: AircraftData, transitions=("accelerating", "nonaccelerating"), form: str = "derived",
                    points: dict | None = None, exact=()) -> list:
    """The rows of :func:`pyanalysis.report.validation_tables.section_vi_roots`: (where, the thesis's statement, this model's).

    Parameters
    ----------
    d : AircraftData
    transitions : sequence of str
        Which transitions' rows (``accelerating``, ``nonaccelerating``).
    form : {"derived", "printed", "fortran"}
        The closed form's form (:mod:`pyanalysis.thesis.forms`).
    points : dict, optional
        transition -> its points already computed with ``d`` (any form: they are
        evaluated again in ``form``).
    exact : sequence of str
        Errata taken in the derived form (:func:`pyanalysis.thesis.forms.section_iv_derivatives`).
    """
    unknown = [t for t in transitions if t not in ("accelerating", "nonaccelerating")]
    if unknown:
        raise InputError(f"unknown transition(s) {', '.join(map(repr, unknown))}: accelerating, nonaccelerating")
    points = {} if points is None else points

    def get(name, run):
        if name not in transitions:
            return None
        pts = points[name] if name in points else run(d)
        return pts if pts[0].form == form and not exact else in_form(pts, d, form, exact)

    acc = get("accelerating", accelerating)
    non = get("nonaccelerating", nonaccelerating)

    def worst(points, lo, hi):
        w = worst_root(points, lo, hi)
        if w is None:
            return "every root stable"
        t2, V, label, period = w
        return f"{label}, time to double {t2:.2f} s at {V:.0f} kt" + (f", period {period:.1f} s" if period else "")

    def stable_from(points):
        bad = [p.V_kts for p in points if any(m.re > 0 for m in p.modes)]
        later = [p.V_kts for p in points if not bad or p.V_kts > max(bad)]
        return f"{min(later):.0f} kt" if later else "never"

    def end(points):
        m = {x.label: x for x in points[-1].modes}
        if {"short period", "phugoid"} <= set(m):
            sp, ph = m["short period"], m["phugoid"]
            return (f"at {points[-1].V_kts:.0f} kt: short period {sp.period_s:.1f} s, half {sp.t_half_s:.2f} s; "
                    f"phugoid {ph.period_s:.0f} s, half {ph.t_half_s:.0f} s")
        return ", ".join(x.label for x in points[-1].modes)

    rows = []
    if acc is not None:
        hover = {m.label: m for m in acc[0].modes}

        def t2(label):
            return f"{hover[label].t_double_s:.1f} s" if label in hover else "none"

        rows += [
            ("accelerating, hover", "unstable real 6.5 s to double; unstable oscillatory 8 s",
             f"unstable real {t2('unstable real')}; unstable oscillatory {t2('unstable oscillatory')}"),
            ("accelerating, 0-30 kt", "unstable real root growing to 1.65 s at 30 kt", worst(acc, 0.5, 31.0)),
            ("accelerating, 60-135 kt", "increasingly unstable to 110 kt: 2.5 s to double, period 21.8 s",
             worst(acc, 60.0, 135.0)),
            ("accelerating, stable from", "about 135 kt", stable_from(acc)),
            ("accelerating, end", "short period about 2 s, half 0.7 s; phugoid about 55 s, half 23 s",
             end(acc)),
        ]
    if non is not None:
        rows += [
            ("nonaccelerating, 0-25 kt", "increasingly unstable to 25 kt: 2.5 s to double", worst(non, 0.5, 26.0)),
            ("nonaccelerating, 90-125 kt", "most unstable: about 1.5 s to double at 125 kt",
             worst(non, 90.0, 126.0)),
            ("nonaccelerating, stable from", "about 160 kt", stable_from(non)),
            ("nonaccelerating, end", "as the accelerating transition's end", end(non)),
        ]
    return rows



def section_vi_columns(sets, ports: dict | None = None) -> list:
    """:func:`section_vi_rows` of each (data set, form), each data set's transitions flown once.

    Parameters
    ----------
    sets : sequence of (str, AircraftData, str)
        Column label, data set, form.
    ports : dict, optional
        ``id(data set)`` -> {``accelerating``, ``nonaccelerating``: its points}, ports
        already run (any form); the others are run here.

    Returns
    -------
    list of list
        One list of rows per set, in order.
    """
    cache, cols = dict(ports or {}), []
    for label, d, form in sets:
        key = id(d)
        if key not in cache:
            cache[key] = {"accelerating": accelerating(d), "nonaccelerating": nonaccelerating(d)}
        cols.append(section_vi_rows(d, form=form, points=cache[key]))
    return cols


EFFECT_COLUMNS = (
    ("hover: unstable real root, time to double", "hover real, t2 s", 6.5),
    ("hover: unstable oscillation, time to double", "hover osc., t2 s", 8.0),
    ("30 kt: unstable real root, time to double", "below 30 kt real, t2 s", 1.65),
    ("worst oscillation near 110 kt, time to double", "worst osc. 30-135 kt, t2 s", 2.5),
    ("speed of the worst oscillation", "at kt", 110.0),
    ("period of the worst oscillation", "period s", 21.8),
    ("every root stable from", "stable from kt", 135.0),
    ("end short period", "end s.p. s", 2.0),
    ("end short period time to half", "half s", 0.7),
    ("end phugoid period", "end phugoid s", 55.0),
    ("end phugoid time to half", "half s", 23.0),
)
"""The accelerating transition's stability statements (Sec. VI) an erratum can move, read as the
reconstruction's targets read them (:mod:`pyanalysis.identification.targets`; the end is the
Fortran's last printed point): (target name, column heading, the thesis's value)."""


def form_variants(skip=()) -> list:
    """The variants the form comparisons evaluate: (label, form, errata taken derived).

    ``derived``, ``printed`` and ``fortran``, then the Fortran form with each erratum of
    :data:`pyanalysis.thesis.forms.ERRATA` alone taken derived (``fortran, E<k> derived``).

    Parameters
    ----------
    skip : sequence of str
        Errata left out (the nonaccelerating rows leave out E33, H1's reference shift).
    """
    return [("derived", "derived", ()), ("printed", "printed", ()), ("fortran", "fortran", ())] + \
        [(f"fortran, {e.id} derived", "fortran", (e.id,)) for e in ERRATA if e.id not in skip]


def form_effects(d: AircraftData, points=None) -> "pd.DataFrame":
    """What each difference between the forms decides: the accelerating transition's
    stability statements in the derived, printed and Fortran forms, and in the Fortran form
    with each erratum's term alone taken derived (one at a time).

    Parameters
    ----------
    d : AircraftData
    points : list of TransitionPoint, optional
        The Appendix B port with ``d`` (computed if not given).

    Returns
    -------
    pandas.DataFrame
        One row per variant (``variant``: ``derived``, ``printed``, ``fortran``, then
        ``fortran, E<k> derived``), one column per :data:`EFFECT_COLUMNS` target name.
    """
    pts = accelerating(d) if points is None else points
    names = [t.name for t in TARGETS]
    idx = [names.index(c[0]) for c in EFFECT_COLUMNS]
    variants = form_variants()
    rows = []
    for label, form, exact in variants:
        q = evaluate_targets(in_form(pts, d, form, exact))
        rows.append({"variant": label, **{EFFECT_COLUMNS[j][0]: float(q[i]) for j, i in enumerate(idx)}})
    return pd.DataFrame(rows)



def nonaccelerating_form_rows(d: AircraftData, points=None) -> list:
    """The nonaccelerating transition's Section VI rows (:func:`section_vi_rows`) in each form,
    and in the Fortran form with each erratum's term alone taken derived (as :func:`form_effects`).

    Parameters
    ----------
    d : AircraftData
    points : list of TransitionPoint, optional
        The Appendix C port with ``d`` (computed if not given).

    Returns
    -------
    list of (str, list)
        (variant label, its rows): ``derived``, ``printed``, ``fortran``, then
        ``fortran, E<k> derived``.
    """
    pts = {"nonaccelerating": nonaccelerating(d) if points is None else points}
    variants = form_variants(skip=("E33",))
    return [(label, section_vi_rows(d, ("nonaccelerating",), form, pts, exact)) for label, form, exact in variants]


def mw_cg_near(d: AircraftData, V_kts: float = 110.0, cg_mac: float | None = None, form: str = "derived") -> float:
    """M_w about the CG [1/(ft s)] on the accelerating transition at the point nearest a speed.

    Parameters
    ----------
    d : AircraftData
    V_kts : float
        Airspeed [kt].
    cg_mac : float, optional
        Move the CG to this fraction of the MAC (:meth:`AircraftData.x_at_mac_fraction`).
    form : {"derived", "printed", "fortran"}
        The closed form's form.
    """
    if cg_mac is not None:
        d = replace(d, x_cg_in=d.x_at_mac_fraction(cg_mac))
    p = min(accelerating(d, form=form), key=lambda q: abs(q.V_kts - V_kts))
    return p.body_cg.Mw
