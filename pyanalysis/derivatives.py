"""The longitudinal stability derivatives: one type, its axis conversion and reference shift.

:class:`Derivatives` is the one representation of a set of dimensional
derivatives in the package: the closed form and the JSBSim linearization both
return it, the stability quartic takes it, and the tables are written from it.

The thesis (AFIT GAM/AE/68-11, Winters 1968, Section IV, "Hawker Siddeley Derivatives")
compares its derivatives with Hawker Siddeley's (Ref 2), which were given in wind axes
at the wing-body aerodynamic centre. It converts them to body axes at the same point with
equations "derived by a method similar to Babister (Ref 7:696-698)" and tabulates the
result in Table I. This module implements that conversion, its exact inverse, and the
shift of the moment reference point that the thesis's Appendix C performs through its
``H1`` (distance from the wing apex to the moment reference centre).

Derivative names and units (dimensional, per unit mass or per unit pitch inertia, as in
the thesis's Section IV):

=========  ===============================  ==================
key        definition                       unit
=========  ===============================  ==================
``Xu``     (1/m) dX/du                      1/s
``Xw``     (1/m) dX/dw                      1/s
``Zu``     (1/m) dZ/du                      1/s
``Zw``     (1/m) dZ/dw                      1/s
``Zwdot``  (1/m) dZ/dwdot                   dimensionless
``Zq``     (1/m) dZ/dq                      ft/s per rad/s
``Mu``     (1/Iyy) dM/du                    1/(ft s)
``Mw``     (1/Iyy) dM/dw                    1/(ft s)
``Mwdot``  (1/Iyy) dM/dwdot                 1/ft
``Mq``     (1/Iyy) dM/dq                    1/s
=========  ===============================  ==================

Axes are the usual stability-and-control ones: x forward, z down, y to starboard,
pitching moment M positive nose up. The same key names are used in both axis systems;
which system a mapping is in is the caller's bookkeeping (the thesis primes the wind-axis
ones: X'_u', ...).

Missing derivatives
-------------------
Any of the ten may be left out (Table I gives no Z_wdot, say). A missing derivative is
NaN, so every result that depends on it is NaN. (In the shift of the moment reference a
force derivative whose arm is exactly zero is not used, so e.g. ``Xu`` may be missing
when ``dz_ft == 0``.) :meth:`Derivatives.from_mapping` refuses names other than the ten,
so that a derivative this module does not transform (``Xq``, ``Xwdot``, ...) is never
passed through untransformed by mistake. Values may be floats or arrays (broadcast
together), for transforming a whole table at once.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, fields, replace

import numpy as np

from .errors import InputError

__all__ = ["DERIVATIVES", "UNITS", "NONDIMENSIONAL", "Derivatives", "moment_about", "CONTROLS", "CONTROL_STEPS", "ControlDerivatives",
           "difference_stencil", "state_derivative"]

DERIVATIVES = ("Xu", "Xw", "Zu", "Zw", "Zwdot", "Zq", "Mu", "Mw", "Mwdot", "Mq")
"""The longitudinal derivatives, in the order of the thesis's equations."""

UNITS = {
    "Xu": "1/s", "Xw": "1/s", "Zu": "1/s", "Zw": "1/s", "Zwdot": "dimensionless", "Zq": "ft/s per rad/s",
    "Mu": "1/(ft s)", "Mw": "1/(ft s)", "Mwdot": "1/ft", "Mq": "1/s",
}
"""Unit of each derivative (thesis Sec. IV, dimensional)."""

_NAN = float("nan")


def moment_about(X, Z, dx_ft, dz_ft):
    """Pitching moment [ft lbf, nose up] of a force (X, Z) [lbf, body axes x forward,
    z down] about a point ``dx_ft`` AFT of and ``dz_ft`` UP from its line of action's
    reference point: dz X - dx Z (a lift, Z < 0, ahead of the point pitches nose up).

    Parameters
    ----------
    X, Z : float or array_like
        Force components [lbf] (or their derivatives).
    dx_ft, dz_ft : float
        Where the moment reference lies relative to the force's point of application
        [ft]: aft (``dx_ft``) and up (``dz_ft``).

    Notes
    -----
    The one lever-arm formula of the package: the force model's moments about the CG
    (:mod:`pyanalysis.thesis.forces`) and :meth:`Derivatives.shift_reference` use it.

    Examples
    --------
    A lift of 100 lbf (Z = -100) acting 2 ft ahead of the point pitches the nose up:

    >>> moment_about(0.0, -100.0, 2.0, 0.0)
    200.0
    """
    return dz_ft * X - dx_ft * Z


@dataclass(frozen=True)
class Derivatives:
    """Dimensional longitudinal stability derivatives (thesis Sec. IV-V).

    X and Z derivatives are per unit mass, M derivatives per unit I_yy, as in the
    thesis's programs (``XUM = XU*32.2/WEI``, ``MUPM = MUP/IYY``, ...). Which axes and
    which moment reference a set is in is the caller's bookkeeping (the thesis primes
    the wind-axis ones: X'_u', ...). Missing values are NaN; values may be arrays.

    Attributes
    ----------
    Xu, Xw : float
        dX/du / m, dX/dw / m [1/s].
    Zu, Zw : float
        dZ/du / m, dZ/dw / m [1/s].
    Zwdot : float
        dZ/dw_dot / m [dimensionless].
    Zq : float
        dZ/dq / m [ft/s per rad/s].
    Mu, Mw : float
        dM/du / Iyy, dM/dw / Iyy [1/(ft s)] (rad/s^2 per ft/s).
    Mwdot : float
        dM/dw_dot / Iyy [1/ft] (rad/s^2 per ft/s^2).
    Mq : float
        dM/dq / Iyy [1/s].
    """

    Xu: float = _NAN
    Xw: float = _NAN
    Zu: float = _NAN
    Zw: float = _NAN
    Zwdot: float = _NAN
    Zq: float = _NAN
    Mu: float = _NAN
    Mw: float = _NAN
    Mwdot: float = _NAN
    Mq: float = _NAN

    @classmethod
    def from_mapping(cls, d: Mapping) -> "Derivatives":
        """From a mapping of any subset of :data:`DERIVATIVES` (missing: NaN).

        Raises
        ------
        KeyError
            For a name that is not one of the ten.
        """
        unknown = [k for k in d.keys() if k not in DERIVATIVES]
        if unknown:
            raise KeyError(f"unknown derivative keys {unknown}; expected a subset of {DERIVATIVES}")
        return cls(**{k: _value(d[k]) for k in d})

    def as_dict(self) -> dict:
        """The ten derivatives by name (floats, or arrays for array values)."""
        return {f.name: getattr(self, f.name) for f in fields(self)}

    def to_body(self, alpha_rad=None, *, sin_alpha=None, cos_alpha=None) -> "Derivatives":
        """These wind-axis derivatives in body axes (same origin); see :func:`wind_to_body`.

        Parameters
        ----------
        alpha_rad : float or array_like, optional
            Angle of attack [rad].
        sin_alpha, cos_alpha : float or array_like, optional
            Instead of ``alpha_rad``, the sine and cosine to use.
        """
        return wind_to_body(self, alpha_rad, sin_alpha=sin_alpha, cos_alpha=cos_alpha)

    def to_wind(self, alpha_rad=None, *, sin_alpha=None, cos_alpha=None) -> "Derivatives":
        """These body-axis derivatives in wind axes (same origin); see :func:`body_to_wind`.

        Parameters
        ----------
        alpha_rad : float or array_like, optional
            Angle of attack [rad].
        sin_alpha, cos_alpha : float or array_like, optional
            Instead of ``alpha_rad``, the sine and cosine to use.
        """
        return body_to_wind(self, alpha_rad, sin_alpha=sin_alpha, cos_alpha=cos_alpha)

    def shift_reference(self, dx_ft: float, dz_ft: float = 0.0, *, mass_slug: float,
                        Iyy_slug_ft2: float) -> "Derivatives":
        """These body-axis derivatives about another moment reference; see
        :func:`shift_moment_reference`.

        Parameters
        ----------
        dx_ft, dz_ft : float
            How far the new reference lies aft of and up from the old one [ft].
        mass_slug : float
            Mass [slug].
        Iyy_slug_ft2 : float
            Pitch inertia [slug ft^2].
        """
        return shift_moment_reference(self, dx_ft, dz_ft, mass_slug=mass_slug, Iyy_slug_ft2=Iyy_slug_ft2)

    def nondimensional(self, V_fps: float, rho_slug_ft3: float, *, S_ft2: float, c_bar_ft: float,
                       mass_slug: float, Iyy_slug_ft2: float) -> dict:
        """These derivatives as coefficient derivatives, in the axes they are in.

        Forces over q S = (1/2) rho V^2 S, moments over q S c_bar; velocities over V (so
        w / V is alpha), q over 2 V / c_bar, w_dot over 2 V^2 / c_bar (Etkin & Reid,
        *Dynamics of Flight*, 3rd ed., Sec. 4.4; the "American" normalization with
        q_hat = q c_bar / 2V). With the thesis's X_u = (1/m) dX/du and M_u = (1/I_yy) dM/du::

            CX_u = m X_u / (rho V S / 2)        CX_alpha = m X_w / (rho V S / 2)
            CZ_u, CZ_alpha likewise from Z_u, Z_w;   Cm_u, Cm_alpha = I_yy (M_u, M_w) / (rho V S c_bar / 2)
            CZ_q = 2 m Z_q / (rho V S c_bar / 2)     Cm_q = 2 I_yy M_q / (rho V S c_bar^2 / 2)
            CZ_alphadot = 2 m Z_wdot / (rho S c_bar / 2)   Cm_alphadot = 2 I_yy M_wdot / (rho S c_bar^2 / 2)

        CX_u etc. are the force's derivative, not its coefficient's: dC_X/d(u/V) + 2 C_X.
        Undefined (NaN) at V = 0, where the jets carry the weight and no dynamic pressure
        scales anything; large near it.

        Parameters
        ----------
        V_fps : float
            Airspeed [ft/s].
        rho_slug_ft3 : float
            Air density [slug/ft^3].
        S_ft2, c_bar_ft : float
            Wing area [ft^2] and mean aerodynamic chord [ft].
        mass_slug : float
            Mass [slug].
        Iyy_slug_ft2 : float
            Pitch inertia [slug ft^2].

        Returns
        -------
        dict
            :data:`NONDIMENSIONAL` -> value [-] (per rad for the alpha and rate derivatives).

        Examples
        --------
        A Cm_alpha of -1 per rad at 200 ft/s, sea level, S = 200 ft^2, c_bar = 8 ft:
        M_w = Cm_alpha (rho V S c_bar / 2) / I_yy.

        >>> rho, V, S, c, m, I = 0.0023769, 200.0, 200.0, 8.0, 400.0, 20000.0
        >>> d = Derivatives(Mw=-1.0 * 0.5 * rho * V * S * c / I)
        >>> round(d.nondimensional(V, rho, S_ft2=S, c_bar_ft=c, mass_slug=m, Iyy_slug_ft2=I)["Cm_alpha"], 12)
        -1.0
        """
        if not V_fps > 0.0:
            return {k: _NAN for k in NONDIMENSIONAL}
        f = 0.5 * rho_slug_ft3 * V_fps * S_ft2       # dX/du per unit C_X_u
        fc = f * c_bar_ft
        r = {"CX_u": mass_slug * self.Xu / f, "CX_alpha": mass_slug * self.Xw / f,
             "CZ_u": mass_slug * self.Zu / f, "CZ_alpha": mass_slug * self.Zw / f,
             "CZ_alphadot": 2.0 * mass_slug * self.Zwdot / (0.5 * rho_slug_ft3 * S_ft2 * c_bar_ft),
             "CZ_q": 2.0 * mass_slug * self.Zq / fc,
             "Cm_u": Iyy_slug_ft2 * self.Mu / fc, "Cm_alpha": Iyy_slug_ft2 * self.Mw / fc,
             "Cm_alphadot": 2.0 * Iyy_slug_ft2 * self.Mwdot / (0.5 * rho_slug_ft3 * S_ft2 * c_bar_ft ** 2),
             "Cm_q": 2.0 * Iyy_slug_ft2 * self.Mq / (fc * c_bar_ft)}
        return {k: float(r[k]) for k in NONDIMENSIONAL}


NONDIMENSIONAL = ("CX_u", "CX_alpha", "CZ_u", "CZ_alpha", "CZ_alphadot", "CZ_q", "Cm_u", "Cm_alpha",
                  "Cm_alphadot", "Cm_q")
"""The coefficient derivatives of :meth:`Derivatives.nondimensional`, in its order."""


def _value(v):
    a = np.asarray(v, dtype=float)
    return float(a) if a.ndim == 0 else a


def _read(d) -> dict:
    """The ten derivatives of ``d`` (a Derivatives or a mapping) as float arrays, NaN where missing."""
    if not isinstance(d, Derivatives):
        d = Derivatives.from_mapping(d)
    return {k: np.asarray(v, dtype=float) for k, v in d.as_dict().items()}


def _out(values: dict) -> Derivatives:
    """A Derivatives of plain floats for 0-d results, arrays otherwise."""
    return Derivatives(**{k: _value(values[k]) for k in DERIVATIVES})


def _sin_cos(alpha_rad, sin_alpha, cos_alpha):
    if sin_alpha is None and cos_alpha is None:
        if alpha_rad is None:
            raise TypeError("give alpha_rad, or both sin_alpha and cos_alpha")
        a = np.asarray(alpha_rad, dtype=float)
        return np.sin(a), np.cos(a)
    if sin_alpha is None or cos_alpha is None:
        raise TypeError("sin_alpha and cos_alpha must be given together")
    if alpha_rad is not None:
        raise TypeError("give either alpha_rad or (sin_alpha, cos_alpha), not both")
    return np.asarray(sin_alpha, dtype=float), np.asarray(cos_alpha, dtype=float)


def _rotate(p: dict, s, c) -> dict:
    """J -> R J R^T and m -> m R^T for the u, w derivatives, R = [[c, -s], [s, c]]."""
    Xu, Xw, Zu, Zw, Mu, Mw = (p[k] for k in ("Xu", "Xw", "Zu", "Zw", "Mu", "Mw"))
    return {
        "Xu": Xu * c * c - (Xw + Zu) * s * c + Zw * s * s,
        "Xw": Xw * c * c + (Xu - Zw) * s * c - Zu * s * s,
        "Zu": Zu * c * c + (Xu - Zw) * s * c - Xw * s * s,
        "Zw": Zw * c * c + (Zu + Xw) * s * c + Xu * s * s,
        "Mu": Mu * c - Mw * s,
        "Mw": Mw * c + Mu * s,
    }


def wind_to_body(d, alpha_rad=None, *, sin_alpha=None, cos_alpha=None) -> Derivatives:
    """Convert longitudinal derivatives from wind axes to body axes (same origin).

    Implements the conversion of the thesis, AFIT GAM/AE/68-11 (Winters 1968), Section IV,
    "Hawker Siddeley Derivatives" (after Babister, Ref 7:696-698), used to produce the
    body-axis columns of its Table I.

    Parameters
    ----------
    d : Derivatives or mapping
        Wind-axis derivatives (the thesis's primed X'_u', ...), any subset of
        :data:`DERIVATIVES`: ``Xu, Xw, Zu, Zw`` [1/s], ``Zwdot`` [-], ``Zq``
        [ft/s per rad/s], ``Mu, Mw`` [1/(ft s)], ``Mwdot`` [1/ft], ``Mq`` [1/s]. Values may
        be floats or arrays (broadcast against ``alpha_rad``). Missing keys are NaN
        (see the module docstring); unknown keys raise ``KeyError``.
    alpha_rad : float or array_like, optional
        Angle of attack [rad]: the body x axis lies ``alpha_rad`` nose-up of the wind x
        axis (the flight-path direction).
    sin_alpha, cos_alpha : float or array_like, optional
        Instead of ``alpha_rad``: the sine and cosine to use, for reproducing a hand
        computation made with tabulated or approximated values (Table I uses its printed
        sin alpha and cos alpha = 1). With values off the unit circle the map is no longer
        a rotation and :func:`body_to_wind` is no longer its exact inverse.

    Returns
    -------
    Derivatives
        Body-axis derivatives, same units; floats for scalar input.

    Notes
    -----
    With the body axes rotated nose-up by alpha from the wind axes, a vector's body and
    wind components are related by the rotation R = [[c, -s], [s, c]] (c = cos alpha,
    s = sin alpha)::

        X = X' c - Z' s            u = u' c - w' s       u' = u c + w s
        Z = Z' c + X' s            w = u' s + w' c       w' = w c - u s
        M = M'                     q = q'

    so the force Jacobian transforms as J = R J' R^T and the moment row as m = m' R^T::

        Xu = X'u c^2 - (X'w + Z'u) s c + Z'w s^2
        Xw = X'w c^2 + (X'u - Z'w) s c - Z'u s^2
        Zu = Z'u c^2 + (X'u - Z'w) s c - X'w s^2
        Zw = Z'w c^2 + (Z'u + X'w) s c + X'u s^2
        Mu = M'u c - M'w s
        Mw = M'w c + M'u s

    These are the thesis's printed results. Its printed intermediate relations
    "Z = Z' cos a - X' sin a" and "w' = w cos a + u sin a" carry the wrong sign on the
    second term (a misprint: they are not a rotation, and do not lead to the printed
    Xu ... Zw); the rotation above does, and is the form that reproduces Table I.

    Rate derivatives, as in the thesis::

        Zwdot = Z'wdot c        Zq = Z'q c        Mwdot = M'wdot c        Mq = M'q

    ``Zq``, ``Mwdot`` and ``Mq`` are exact given X'q = X'wdot = 0 (the thesis has no such
    derivatives). ``Zwdot`` is the thesis's approximation: since wdot' = wdot c - udot s,
    the exact rotation gives Zwdot = Z'wdot c^2 and, in addition, derivatives the
    linearized body-axis equations (Section V) do not carry: Xwdot = -Z'wdot s c,
    Xudot = Z'wdot s^2, Zudot = -Z'wdot s c, Mudot = -M'wdot s. The thesis drops the udot
    terms and keeps a single cos alpha factor in Zwdot; this function does the same.
    (Hawker Siddeley gave no Z'wdot, so Table I does not test this term.)
    """
    p = _read(d)
    s, c = _sin_cos(alpha_rad, sin_alpha, cos_alpha)
    out = _rotate(p, s, c)
    out.update(
        Zwdot=p["Zwdot"] * c,
        Zq=p["Zq"] * c,
        Mwdot=p["Mwdot"] * c,
        Mq=p["Mq"] * np.ones_like(c),
    )
    return _out({k: out[k] for k in DERIVATIVES})


def body_to_wind(d, alpha_rad=None, *, sin_alpha=None, cos_alpha=None) -> Derivatives:
    """Convert longitudinal derivatives from body axes to wind axes (same origin).

    The inverse of :func:`wind_to_body` (AFIT GAM/AE/68-11, Section IV, "Hawker Siddeley
    Derivatives").

    Parameters
    ----------
    d : Derivatives or mapping
        Body-axis derivatives, any subset of :data:`DERIVATIVES`, units as in
        :func:`wind_to_body`. Missing keys are NaN; unknown keys raise ``KeyError``.
    alpha_rad : float or array_like, optional
        Angle of attack [rad] (body x axis nose-up of the wind x axis).
    sin_alpha, cos_alpha : float or array_like, optional
        Instead of ``alpha_rad``, the sine and cosine to use.

    Returns
    -------
    Derivatives
        Wind-axis derivatives, same units.

    Notes
    -----
    For the u, w derivatives J' = R^T J R and m' = m R, i.e. :func:`wind_to_body` with
    alpha replaced by -alpha; for a true angle this is the exact inverse. For the rate
    terms it inverts the thesis's approximation exactly: Z'wdot = Zwdot / c,
    Z'q = Zq / c, M'wdot = Mwdot / c, M'q = Mq (so it is not the same as rotating by
    -alpha, which would multiply by c).
    """
    p = _read(d)
    s, c = _sin_cos(alpha_rad, sin_alpha, cos_alpha)
    out = _rotate(p, -s, c)
    out.update(
        Zwdot=p["Zwdot"] / c,
        Zq=p["Zq"] / c,
        Mwdot=p["Mwdot"] / c,
        Mq=p["Mq"] * np.ones_like(c),
    )
    return _out({k: out[k] for k in DERIVATIVES})


def shift_moment_reference(d, dx_ft: float, dz_ft: float = 0.0, *,
                           mass_slug: float, Iyy_slug_ft2: float) -> Derivatives:
    """Move the moment reference point of a set of body-axis derivatives.

    The thesis computes its derivatives about a moment reference centre ``H1`` aft of the
    wing apex (AFIT GAM/AE/68-11, Appendix C comment cards: the wing-body aerodynamic
    centre for the comparison with Hawker Siddeley, Section IV; the centre of mass for
    the equations of motion). This function moves that point.

    Parameters
    ----------
    d : Derivatives or mapping
        Body-axis derivatives about the old reference point, any subset of
        :data:`DERIVATIVES`: ``Xu, Xw, Zu, Zw`` [1/s], ``Zwdot`` [-], ``Zq``
        [ft/s per rad/s], ``Mu, Mw`` [1/(ft s)], ``Mwdot`` [1/ft], ``Mq`` [1/s].
    dx_ft : float
        How far the new reference point lies AFT of the old one [ft] (along -x body).
    dz_ft : float, optional
        How far the new reference point lies UP from the old one [ft] (along -z body).
        Default 0.
    mass_slug : float
        Mass m [slug] that divides the X and Z derivatives.
    Iyy_slug_ft2 : float
        Pitch inertia Iyy [slug ft^2] that divides the M derivatives (kept the same
        before and after the shift, see Notes).

    Returns
    -------
    Derivatives
        Derivatives about the new point. The X and Z ones are unchanged.

    Notes
    -----
    The new point is P = O + r with r = (-dx, 0, -dz) in body axes. The moment of a force
    F about P is M_P = M_O - (r x F)_y = M_O - (r_z X - r_x Z) = M_O + dz X - dx Z (lift,
    Z < 0, ahead of a point further aft pitches nose up). Differentiating, with
    M. = (1/Iyy) dM/d(.) and X. = (1/m) dX/d(.), and k = m / Iyy::

        Mu    = M_O,u    + k (dz Xu - dx Zu)
        Mw    = M_O,w    + k (dz Xw - dx Zw)
        Mwdot = M_O,wdot - k dx Zwdot          (X_wdot = 0)
        Mq    = M_O,q    - k dx Zq             (X_q = 0)

    Kept as simple as the thesis, which changes only the moment arms (``H1 - h``) in its
    M derivatives:

    - The motion variables u, w, q are not redefined: strictly, the velocities of the new
      point are u_P = u_O - q dz and w_P = w_O + q dx, which would add -dx Z_w + dz Z_u to
      Z_q (and similar terms to X_q, M_q, and qdot terms through wdot_P). These kinematic
      terms are neglected, so X and Z derivatives are unchanged.
    - Iyy is not moved by the parallel-axis theorem: all M derivatives before and after
      are divided by the same ``Iyy_slug_ft2``, as in the thesis.

    Shifting by (dx, dz) and then by (-dx, -dz) is the identity.
    """
    p = _read(d)
    k = mass_slug / Iyy_slug_ft2

    def arm(X, Z):  # a force derivative whose arm is exactly zero is not used (may be NaN)
        return moment_about(0.0 if dz_ft == 0 else X, 0.0 if dx_ft == 0 else Z, dx_ft, dz_ft)

    out = dict(p)
    out["Mu"] = p["Mu"] + k * arm(p["Xu"], p["Zu"])
    out["Mw"] = p["Mw"] + k * arm(p["Xw"], p["Zw"])
    out["Mwdot"] = p["Mwdot"] + k * arm(0.0, p["Zwdot"])
    out["Mq"] = p["Mq"] + k * arm(0.0, p["Zq"])
    return _out(out)


CONTROLS = {"stick_in": "in, positive forward", "nozzle_deg": "deg", "rpm_pct": "% of maximum engine speed"}
"""The longitudinal control inputs of the P.1127 (thesis Sec. II, III): the pilot's stick
(through the Fig. 10 tailplane and Fig. 11 puffer gearing), the nozzle angle delta_j and
the engine speed; name -> unit."""

CONTROL_STEPS = {"stick_in": 1e-3, "nozzle_deg": 1e-3, "rpm_pct": 1e-3}
"""Finite-difference steps of the control derivatives [in, deg, %]: small against the
gearing tables' breakpoint spacing (0.6 in, 20 deg), large against round-off."""


def difference_stencil(x: float, h: float, lo: float, hi: float) -> tuple:
    """Offsets and weights of a second-order derivative at ``x`` within ``[lo, hi]``.

    Central ``(f(x+h) - f(x-h)) / 2h`` inside the travel; at an end (a nozzle at
    0 deg, the engine at 100 %) one-sided ``(-3 f0 + 4 f1 - f2) / 2h`` inwards, the
    only side the control can move to.

    Parameters
    ----------
    x : float
        Where the derivative is taken.
    h : float
        Step, in the unit of ``x``.
    lo, hi : float
        The input's travel.

    Returns
    -------
    tuple of (offset, weight)
        ``df/dx ~ sum(weight * f(x + offset))``.
    """
    if x - h < lo:
        return ((0.0, -1.5 / h), (h, 2.0 / h), (2 * h, -0.5 / h))
    if x + h > hi:
        return ((0.0, 1.5 / h), (-h, -2.0 / h), (-2 * h, 0.5 / h))
    return ((h, 0.5 / h), (-h, -0.5 / h))


def state_derivative(f, state, name: str, h: float, lo: float = -np.inf, hi: float = np.inf):
    """d f / d(``state.name``) by :func:`difference_stencil`: the one difference scheme of the
    FDM's and the force model's linearizations.

    Parameters
    ----------
    f : callable
        ``f(state) -> numpy.ndarray`` (forces and moments at a state).
    state : dataclass
        The point (a FlightState); ``name`` is stepped on copies of it.
    name : str
        The field differentiated.
    h : float
        Step, in the field's unit.
    lo, hi : float
        The field's travel (one-sided at an end).

    Returns
    -------
    numpy.ndarray
        The derivative per unit of the field.
    """
    x = getattr(state, name)
    return sum(wt * f(replace(state, **{name: x + off})) for off, wt in difference_stencil(x, h, lo, hi))


@dataclass(frozen=True)
class ControlDerivatives:
    """Dimensional longitudinal control derivatives: the B matrix of the Section V
    equations, body axes, moments about the CG.

    Attributes
    ----------
    X, Z : dict
        input -> (1/m) dX/d(input), (1/m) dZ/d(input) [ft/s^2 per unit input].
    M : dict
        input -> (1/I_yy) dM/d(input) [rad/s^2 per unit input].

    The inputs are :data:`CONTROLS` (stick per in, nozzle per deg, engine speed per %).
    """

    X: dict
    Z: dict
    M: dict

    @property
    def inputs(self) -> tuple:
        """The input names, in :data:`CONTROLS` order."""
        return tuple(k for k in CONTROLS if k in self.X)

    def matrix(self) -> np.ndarray:
        """(3, n): rows X/m, Z/m, M/I_yy; columns :attr:`inputs`."""
        return np.array([[getattr(self, r)[k] for k in self.inputs] for r in ("X", "Z", "M")], dtype=float)

    @classmethod
    def from_jacobian(cls, J: np.ndarray, mass_slug: float, Iyy_slug_ft2: float,
                      inputs=tuple(CONTROLS)) -> "ControlDerivatives":
        """From d(X, Z, M_cg)/d(inputs) [lbf, lbf, ft lbf per unit], (3, n).

        Parameters
        ----------
        J : numpy.ndarray
            Rows X, Z, M about the CG; columns ``inputs``.
        mass_slug, Iyy_slug_ft2 : float
            Mass and pitch inertia.
        inputs : tuple of str
            Column names, from :data:`CONTROLS`.
        """
        unknown = set(inputs) - set(CONTROLS)
        if unknown:
            raise InputError(f"unknown control inputs {sorted(unknown)}; known: {list(CONTROLS)}")
        J = np.asarray(J, dtype=float)
        return cls(X=dict(zip(inputs, J[0] / mass_slug)), Z=dict(zip(inputs, J[1] / mass_slug)),
                   M=dict(zip(inputs, J[2] / Iyy_slug_ft2)))
