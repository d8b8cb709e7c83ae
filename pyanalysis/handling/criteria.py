"""Flying-qualities requirements, clause by clause, and the level of a linear model's modes.

MIL-F-8785C (5 Nov 1980), *Flying Qualities of Piloted Airplanes*, read from the
specification's own pages (the EverySpec scan, as committed in the public repository
TLmaK0/avl-editor, ``docs/MIL-F-8785C.pdf``). Its scope (1.1): "the requirements for
the flying and handling qualities ... of U.S. Military, manned, piloted airplanes except
for flight at airspeeds below V_con (MIL-F-83300)".

MIL-F-83300 (1970), *Flying Qualities of Piloted V/STOL Aircraft*, which governs below
V_con (hover, low speed, conversion), could not be found in any source this project can
reach: none of its clauses is implemented, and V_con, which it defines, is not known
from it. What is done instead, and why, is :data:`SCOPE_NOTE`.

The P.1127 is Class IV (MIL-F-8785C 1.3: high-maneuverability, "fighter/interceptor,
attack"); the transition to and from the hover is a terminal flight phase, Category C
(1.4: "take-off, approach, wave-off/go-around, landing").

Modes. Requirements are stated for the short-period and phugoid modes; the roots of the
quartic are assigned to them by speed (:func:`equivalent_modes`): the two fastest roots
form the short period, the two slowest the phugoid, each an equivalent second-order mode
``s^2 + 2 zeta wn s + wn^2`` (two real roots of one sign give zeta >= 1; a real pair of
opposite signs has no equivalent damping ratio, and is an aperiodic divergence).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..units import G_FPS2

__all__ = ["Clause", "CLAUSES", "LATERAL_CLAUSES", "SCOPE_NOTE", "WORSE_THAN_3", "EquivalentMode", "equivalent_modes",
           "level_of", "assess", "assess_lateral", "dutch_roll_zeta_omega_limits", "SPEC_8785C"]

WORSE_THAN_3 = 4
"""The level written for a value outside even Level 3's limits."""

SPEC_8785C = "MIL-F-8785C"
"""The ``spec`` column of the rows its clauses judge."""

SOURCE_8785C = ("MIL-F-8785C, 5 Nov 1980 (EverySpec scan, as committed in github.com/TLmaK0/avl-editor "
                "docs/MIL-F-8785C.pdf)")


@dataclass(frozen=True)
class Clause:
    """One numbered requirement and its limits by level.

    Attributes
    ----------
    paragraph : str
        The specification's paragraph, e.g. ``MIL-F-8785C 3.2.1.2``.
    mode : str
        ``short period``, ``phugoid`` or ``aperiodic``.
    quantity : str
        What is limited, with its unit.
    limits : tuple
        ((lo, hi) for Level 1, Level 2, Level 3); None for no limit on that side.
    quote : str
        The clause's words.
    wing_borne_only : bool
        The clause limits the wing's normal-force response (n/alpha, CAP): applied only
        from V_con (:data:`SCOPE_NOTE`).
    """

    paragraph: str
    mode: str
    quantity: str
    limits: tuple
    quote: str
    wing_borne_only: bool = False


CLAUSES = (
    Clause("MIL-F-8785C 3.2.2.1.2", "short period", "zeta_sp (-)",
           ((0.35, 1.30), (0.25, 2.00), (0.15, None)),
           "The equivalent short-period damping ratio, zeta_sp, shall be within the limits of table IV "
           "(Category C: Level 1 0.35-1.30, Level 2 0.25-2.00, Level 3 at least 0.15)"),
    Clause("MIL-F-8785C 3.2.2.1.1", "short period", "omega_nsp (rad/s)",
           ((0.87, None), (0.6, None), (0.6, None)),
           "Figure 3, Category C, Classes I, II-C and IV: omega_nsp at least about 0.87 rad/s for Level 1 "
           "(the boundary as drawn, read off the scan to about 3 %) and 0.6 for Level 2; 'For Class I, II-C, "
           "and IV airplanes, omega_nsp shall always be greater than 0.6 radians per second for Level 3'"),
    Clause("MIL-F-8785C 3.2.2.1.1", "short period", "CAP = omega_nsp^2/(n/alpha) (1/(g s^2))",
           ((0.16, 3.6), (0.096, 10.0), (0.096, None)),
           "Figure 3, Category C: the constant-CAP boundaries, Level 1 0.16-3.6, Level 2 0.096-10.0; Level 3 "
           "no upper limit is drawn", wing_borne_only=True),
    Clause("MIL-F-8785C 3.2.2.1.1", "short period", "n/alpha (g/rad)",
           ((2.7, None), (1.7, None), (None, None)),
           "Figure 3, Category C, Classes I, II-C and IV: the n/alpha floors as drawn, about 2.7 g/rad for "
           "Level 1 and 1.7 for Level 2 (read off the scan to about 3 %); none for Level 3",
           wing_borne_only=True),
    Clause("MIL-F-8785C 3.2.1.2", "phugoid", "zeta_p (-)",
           ((0.04, None), (0.0, None), (None, None)),
           "Level 1 ----- zeta_p at least 0.04; Level 2 ----- zeta_p at least 0; Level 3 ----- T2 at least "
           "55 seconds (the T2 clause below)"),
    Clause("MIL-F-8785C 3.2.1.2", "phugoid", "T2 (s), time to double of an unstable phugoid",
           ((math.inf, None), (math.inf, None), (55.0, None)),
           "Level 3 ----- T2 at least 55 seconds (Levels 1 and 2: no divergence, zeta_p at least 0)"),
    Clause("MIL-F-8785C 3.2.1.1", "aperiodic", "T2 (s), time to double of an aperiodic divergence",
           ((math.inf, None), (math.inf, None), (6.0, None)),
           "For Levels 1 and 2 there shall be no tendency for airspeed to diverge aperiodically when the "
           "airplane is disturbed from trim with the cockpit controls fixed and with them free ... In no event "
           "shall its time to double amplitude be less than 6 seconds"),
)
"""The clauses implemented: the longitudinal dynamic requirements of MIL-F-8785C for a
Class IV airplane in Category C. A stable mode has T2 = inf (Level 1 of the T2 clauses)."""

LATERAL_CLAUSES = (
    Clause("MIL-F-8785C 3.3.1.1", "dutch_roll", "zeta_d (-)",
           ((0.08, None), (0.02, None), (0.0, None)),
           "The frequency, omega_nd, and damping ratio, zeta_d, of the lateral-directional oscillations "
           "... shall exceed the minimum values in table VI (p. 22: Level 1, Category C, Class IV: min zeta_d "
           "0.08; Level 2, all: 0.02; Level 3, all: 0)"),
    Clause("MIL-F-8785C 3.3.1.1", "dutch_roll", "zeta_d omega_nd (rad/s)",
           ((0.15, None), (0.05, None), (None, None)),
           "Table VI (p. 22): min zeta_d omega_nd, Level 1 Category C Class IV 0.15 rad/s, Level 2 0.05, Level 3 "
           "none; 'When omega_nd^2 |phi/beta|_d is greater than 20 (rad/sec)^2, the minimum zeta_d omega_nd "
           "shall be increased above the zeta_d omega_nd minimums listed above by: Level 1 - 0.014 "
           "(omega_nd^2 |phi/beta|_d - 20), Level 2 - 0.009 (...), Level 3 - 0.005 (...)' "
           "(dutch_roll_zeta_omega_limits)"),
    Clause("MIL-F-8785C 3.3.1.1", "dutch_roll", "omega_nd (rad/s)",
           ((1.0, None), (0.4, None), (0.4, None)),
           "Table VI (p. 22): min omega_nd, Level 1 Category C Class IV 1.0 rad/s, Level 2 and 3 0.4"),
    Clause("MIL-F-8785C 3.3.1.2", "roll_subsidence", "tau_R (s), roll-mode time constant",
           ((None, 1.0), (None, 1.4), (None, 10.0)),
           "The roll-mode time constant, tau_R, shall be no greater than the appropriate value in table VII "
           "(p. 23: Category C, Classes I, II-C, IV: Level 1 1.0 s, Level 2 1.4 s, Level 3 10 s)"),
    Clause("MIL-F-8785C 3.3.1.3", "spiral", "T2 (s), time to double of the spiral (bank)",
           ((12.0, None), (8.0, None), (4.0, None)),
           "following a disturbance in bank of up to 20 degrees, the time for the bank angle to double shall be "
           "greater than the values in table VIII (p. 23: Categories A and C: Level 1 12 sec, Level 2 8 sec, "
           "Level 3 4 sec)"),
    Clause("MIL-F-8785C 3.3.1.4", "roll_spiral_oscillation", "zeta_RS omega_nRS (rad/s)",
           ((0.5, None), (0.3, None), (0.15, None)),
           "A coupled roll-spiral mode will be permitted for Category B and C Flight Phases provided the product "
           "of frequency and damping ratio exceeds the following requirements: Level 1 0.5, Level 2 0.3, "
           "Level 3 0.15 rad/sec (p. 23)"),
)
"""The lateral-directional dynamic requirements of MIL-F-8785C for a Class IV airplane in
Category C, read from the specification's pages 22-23 (Table VI in the scan's text, Tables VII
and VIII from the page's image). A stable spiral has T2 = inf (Level 1)."""


def dutch_roll_zeta_omega_limits(omega_nd: float, phi_beta: float) -> tuple:
    """The limits of 3.3.1.1's zeta_d omega_nd with the table's increase where
    omega_nd^2 |phi/beta|_d exceeds 20 (rad/s)^2.

    Parameters
    ----------
    omega_nd : float
        Dutch roll frequency [rad/s].
    phi_beta : float
        |phi/beta|_d of its eigenvector (bank over sideslip, both in rad).

    Returns
    -------
    tuple
        ((lo, None) per level 1, 2, 3); Level 3's table minimum is none, taken as 0 under the
        increase.
    """
    (clause,) = [c for c in LATERAL_CLAUSES if c.quantity == "zeta_d omega_nd (rad/s)"]
    x = omega_nd**2 * phi_beta - 20.0
    if not x > 0:
        return clause.limits
    return tuple(((lo or 0.0) + k * x, None) for (lo, _), k in zip(clause.limits, (0.014, 0.009, 0.005)))


SCOPE_NOTE = (
    "MIL-F-8785C applies from V_con up, MIL-F-83300 below (MIL-F-8785C 1.1); MIL-F-83300 and its definition "
    "of V_con were not found. This project takes V_con as the end of the transition (the nozzles at 0 deg: the "
    "conversion complete) and, below it, applies MIL-F-8785C's clauses on the modes' damping, frequency and "
    "divergence as a surrogate (in_scope false). The clauses on n/alpha and CAP are applied only from V_con: "
    "they limit the wing's normal-force response to attitude, and below V_con the flight path is held by the "
    "thrust; there their values are reported, with no level. The lateral-directional clauses (3.3.1.1-3.3.1.4, on "
    "JSBSim's lateral model) are likewise applied only from V_con, and below it reported with no level: no "
    "conventional clause stands in for MIL-F-83300's lateral ones.")
"""How the specifications are applied through the transition (an assumption, stated)."""


def level_of(value: float, limits: tuple) -> int:
    """The best level whose limits hold ``value``.

    Parameters
    ----------
    value : float
        The quantity; NaN (no such mode, e.g. no equivalent damping ratio) meets no level.
    limits : tuple
        ((lo, hi) per level 1, 2, 3); None is no limit.

    Returns
    -------
    int
        1, 2 or 3, or :data:`WORSE_THAN_3`.
    """
    if not np.isfinite(value) and value != math.inf:
        return WORSE_THAN_3
    for level, (lo, hi) in enumerate(limits, start=1):
        if (lo is None or value >= lo) and (hi is None or value <= hi):
            return level
    return WORSE_THAN_3


@dataclass(frozen=True)
class EquivalentMode:
    """A second-order equivalent of two roots.

    Attributes
    ----------
    roots : tuple of complex
    zeta : float
        Damping ratio; NaN if the two roots are real of opposite signs.
    wn : float
        Natural frequency [rad/s] (sqrt of the roots' product; NaN as zeta).
    t_double_s : float
        Time to double of its fastest divergence [s]; inf if it does not diverge.
    """

    roots: tuple
    zeta: float
    wn: float
    t_double_s: float


def _equivalent(r) -> EquivalentMode:
    r1, r2 = complex(r[0]), complex(r[1])
    prod, total = (r1 * r2).real, (r1 + r2).real
    wn = math.sqrt(prod) if prod > 0 else math.nan
    zeta = -total / (2 * wn) if prod > 0 else math.nan
    grow = max(r1.real, r2.real)
    return EquivalentMode((r1, r2), zeta, wn, math.log(2) / grow if grow > 0 else math.inf)


def equivalent_modes(roots) -> dict:
    """The short period and phugoid of four roots, by speed.

    A complex pair stays together. With a pair and two real roots, the pair is the short
    period if it is faster than the real roots' geometric mean, else the phugoid.

    Parameters
    ----------
    roots : array_like
        The four roots of the quartic [1/s].

    Returns
    -------
    dict
        ``short period`` and ``phugoid`` -> :class:`EquivalentMode`.
    """
    r = np.asarray(roots, dtype=complex)
    if len(r) != 4:
        raise ValueError(f"four roots expected, got {len(r)}")
    real = [s for s in r if abs(s.imag) <= 1e-9 * max(1.0, abs(s))]
    pairs = [s for s in r if s.imag > 1e-9 * max(1.0, abs(s))]
    if len(pairs) == 1:
        p = pairs[0]
        rr = sorted((s.real for s in real), key=abs)
        if abs(p) > math.sqrt(abs(rr[0] * rr[1])):
            return {"short period": _equivalent((p, p.conjugate())), "phugoid": _equivalent(rr)}
        return {"short period": _equivalent(rr), "phugoid": _equivalent((p, p.conjugate()))}
    by_speed = sorted(r, key=lambda s: (abs(s), s.imag))
    return {"short period": _equivalent(by_speed[2:]), "phugoid": _equivalent(by_speed[:2])}


def assess(roots, Zw: float, u0_fps: float, in_scope: bool, g: float = G_FPS2) -> list:
    """Every clause of :data:`CLAUSES` at one point.

    Parameters
    ----------
    roots : array_like
        The four roots [1/s] (open loop, or with the SAS).
    Zw : float
        Z_w [1/s], body axes, for n/alpha = -Z_w u0 / g (the steady normal acceleration per
        unit angle of attack).
    u0_fps : float
        Reference forward speed [ft/s].
    in_scope : bool
        Whether MIL-F-8785C applies here (at or above V_con, :data:`SCOPE_NOTE`).
    g : float
        Gravity [ft/s^2].

    Returns
    -------
    list of dict
        One per clause: ``mode``, ``criterion`` (paragraph and quantity), ``value``,
        ``level`` (None where the clause is not applied: n/alpha and CAP below V_con; the
        phugoid's clauses where the phugoid is an aperiodic divergence, which 3.2.1.1 judges),
        ``in_scope``.
    """
    eq = equivalent_modes(roots)
    sp, ph = eq["short period"], eq["phugoid"]
    n_alpha = -Zw * u0_fps / g
    real_growth = [s.real for s in np.asarray(roots, dtype=complex)
                   if abs(s.imag) <= 1e-9 * max(1.0, abs(s)) and s.real > 0]
    values = {
        "zeta_sp (-)": sp.zeta,
        "omega_nsp (rad/s)": sp.wn,
        "CAP = omega_nsp^2/(n/alpha) (1/(g s^2))": sp.wn**2 / n_alpha if n_alpha > 0 else math.nan,
        "n/alpha (g/rad)": n_alpha,
        "zeta_p (-)": ph.zeta,
        "T2 (s), time to double of an unstable phugoid": ph.t_double_s,
        "T2 (s), time to double of an aperiodic divergence":
            math.log(2) / max(real_growth) if real_growth else math.inf,
    }
    # A phugoid of two real roots with a divergence is no oscillation: 3.2.1.2 ("long-period
    # airspeed oscillations") does not apply, 3.2.1.1 (aperiodic divergence) judges it.
    aperiodic_phugoid = not np.isfinite(ph.zeta)
    rows = []
    for c in CLAUSES:
        v = values[c.quantity]
        applied = (in_scope or not c.wing_borne_only) and not (c.mode == "phugoid" and aperiodic_phugoid)
        rows.append({"spec": SPEC_8785C, "mode_name": c.mode, "criterion": f"{c.paragraph} {c.quantity}",
                     "value": v, "level": level_of(v, c.limits) if applied else None, "in_scope": in_scope})
    return rows


def assess_lateral(roots, phi_beta_d: float, in_scope: bool) -> list:
    """Every clause of :data:`LATERAL_CLAUSES` at one point.

    Parameters
    ----------
    roots : list of (complex, str)
        The lateral roots [1/s] and their names (:func:`pyanalysis.fdm.lateral_linearize.classify_lateral`:
        ``dutch_roll``, ``roll_spiral_oscillation``, ``roll_subsidence``, ``spiral``).
    phi_beta_d : float
        |phi/beta| of the Dutch roll's eigenvector (NaN without a Dutch roll).
    in_scope : bool
        At or above V_con, where MIL-F-8785C applies. Below, the values are reported with no
        level: MIL-F-83300's lateral clauses were not found, and a conventional clause does not
        stand in for them.

    Returns
    -------
    list of dict
        As :func:`assess`. A clause whose mode the point does not have: the Dutch roll's (no
        oscillation: its damping and frequency are NaN, worse than Level 3); the roll mode's and
        the spiral's where they have coupled into a roll-spiral oscillation, and 3.3.1.4 where
        they have not (not applicable: no level).
    """
    by = {}
    for lam, name in roots:
        if complex(lam).imag >= 0:
            by.setdefault(name, complex(lam))
    dr, rs = by.get("dutch_roll"), by.get("roll_spiral_oscillation")
    wn = abs(dr) if dr is not None else math.nan
    values = {
        "zeta_d (-)": -dr.real / wn if dr is not None else math.nan,
        "zeta_d omega_nd (rad/s)": -dr.real if dr is not None else math.nan,
        "omega_nd (rad/s)": wn,
        "tau_R (s), roll-mode time constant":
            (-1.0 / by["roll_subsidence"].real if by["roll_subsidence"].real < 0 else math.nan)
            if "roll_subsidence" in by else math.nan,
        "T2 (s), time to double of the spiral (bank)":
            (math.log(2) / by["spiral"].real if by["spiral"].real > 0 else math.inf) if "spiral" in by else math.nan,
        "zeta_RS omega_nRS (rad/s)": -rs.real if rs is not None else math.nan,
    }
    applies = {"roll_subsidence": rs is None, "spiral": rs is None, "roll_spiral_oscillation": rs is not None,
               "dutch_roll": True}
    rows = []
    for c in LATERAL_CLAUSES:
        v = values[c.quantity]
        limits = dutch_roll_zeta_omega_limits(wn, phi_beta_d) if c.quantity == "zeta_d omega_nd (rad/s)" and \
            np.isfinite(phi_beta_d) else c.limits
        applied = in_scope and applies[c.mode]
        rows.append({"spec": SPEC_8785C, "mode_name": c.mode, "criterion": f"{c.paragraph} {c.quantity}", "value": v,
                     "level": level_of(v, limits) if applied else None, "in_scope": in_scope})
    return rows
