"""Stick-fixed longitudinal stability: the thesis's Section V quartic and its modes.

Winters (1968), AFIT thesis GAM/AE/68-11, Section V "Equations of Motion",
writes the linearised, stick-fixed longitudinal equations in the body axes of
the stability derivatives (x forward, z down; u, w, q, theta perturbations
from a steady reference flight at u0, w0, theta0)::

    X:  u_dot = Xu u + Xw w - g cos(theta0) theta - w0 q
    Z:  (1 - Zwdot) w_dot = Zu u + Zw w + (Zq + u0) q - g sin(theta0) theta
    M:  q_dot = Mu u + Mw w + Mwdot w_dot + Mq q
        theta_dot = q

and reduces their determinant to the characteristic quartic
``A s^4 + B s^3 + C s^2 + D s + E = 0`` whose roots are "the final calculation
of the computer programs in Appendices B and C". This module builds the state
matrix and the quartic exactly (``cos theta0`` and ``sin theta0`` kept), the
roots, and their description as modes (times to double or half amplitude,
periods, damping, short period and phugoid).

Units are the thesis's: ft, s, rad; the derivatives are the dimensional ones
divided by the mass (X, Z) or by Iyy (M), as the programs' ``XUM ... MQM``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .derivatives import Derivatives
from .units import G_FPS2

__all__ = [
    "state_matrix",
    "mode_shapes",
    "MODE_SHAPE_STATES",
    "mode_shape_ratios",
    "quartic",
    "roots",
    "Mode",
    "modes",
    "REAL_TOL",
]

REAL_TOL = 1e-9
"""A root s counts as real when ``|Im s| <= REAL_TOL * max(1, |s|)``."""

_PAIR_TOL = 1e-6
"""Relative distance within which a root and the conjugate of another pair up."""


def _one_minus_zwdot(d: Derivatives) -> float:
    a = 1.0 - d.Zwdot
    if a == 0.0:
        raise ValueError("Zwdot = 1: the Z equation has no w_dot term and cannot be solved for it")
    return a


def state_matrix(d: Derivatives, u0: float, w0: float, theta0_rad: float, g: float = G_FPS2) -> np.ndarray:
    """The 4x4 state matrix of the Section V equations, states (u, w, q, theta).

    The Z equation is solved for ``w_dot`` and substituted into the M equation
    (the ``Mwdot w_dot`` term), exactly; ``cos theta0`` and ``sin theta0`` are kept.

    Parameters
    ----------
    d : Derivatives
        Dimensional body-axis derivatives.
    u0, w0 : float
        Body-axis components of the reference airspeed [ft/s].
    theta0_rad : float
        Reference attitude (pitch angle of the body x axis) [rad].
    g : float, optional
        Gravity [ft/s^2]; default 32.174 (the thesis uses 32.2).

    Returns
    -------
    numpy.ndarray
        ``A`` (4, 4) with ``d/dt [u, w, q, theta] = A @ [u, w, q, theta]``;
        u, w in ft/s, q in rad/s, theta in rad.

    Raises
    ------
    ValueError
        If ``Zwdot == 1``.

    References
    ----------
    Winters, GAM/AE/68-11 (1968), Section V, "Stick Fixed Equations".
    """
    a = _one_minus_zwdot(d)
    c, sn = math.cos(theta0_rad), math.sin(theta0_rad)
    zq = d.Zq + u0
    # Z row: w_dot = (Zu u + Zw w + (Zq + u0) q - g sin(theta0) theta) / (1 - Zwdot)
    zrow = np.array([d.Zu, d.Zw, zq, -g * sn]) / a
    xrow = np.array([d.Xu, d.Xw, -w0, -g * c])
    mrow = np.array([d.Mu, d.Mw, d.Mq, 0.0]) + d.Mwdot * zrow
    return np.array([xrow, zrow, mrow, [0.0, 0.0, 1.0, 0.0]])


def quartic(d: Derivatives, u0: float, w0: float, theta0_rad: float, g: float = G_FPS2) -> np.ndarray:
    """Coefficients [A, B, C, D, E] of the Section V stability quartic.

    ``A s^4 + B s^3 + C s^2 + D s + E = (1 - Zwdot) det(s I - state_matrix)``,
    the determinant of the thesis's stability determinant with each row's sign
    changed (u, w, theta columns; q = s theta), so ``A = 1 - Zwdot``. With
    ``c = cos theta0``, ``S = sin theta0``, ``Zt = Zq + u0`` and ``a = 1 - Zwdot``::

        A = a
        B = -a (Xu + Mq) - Zw - Mwdot Zt
        C = Xu (a Mq + Zw + Mwdot Zt) + Zw Mq - Mw Zt - Zu Xw
            + w0 (Zu Mwdot + a Mu) + g S Mwdot
        D = -Xu (Zw Mq - Mw Zt) + Xw (Zu Mq - Mu Zt) + w0 (Zu Mw - Mu Zw)
            + g c (Zu Mwdot + a Mu) + g S (Mw - Xu Mwdot)
        E = g c (Zu Mw - Mu Zw) + g S (Xw Mu - Xu Mw)

    The thesis prints B..E "assuming cos theta0 ~ 1"; the printed formulas are in
    fact the theta0 -> 0 form (cos theta0 -> 1 *and* the g sin theta0 terms
    dropped, though its determinant carries ``g sin theta0``). This function keeps
    the exact form; at theta0 = 0 it equals the printed one. The programs of
    Appendices B and C use the opposite overall sign (``A = ZWDOTM - 1``), which
    leaves the roots unchanged.

    Parameters
    ----------
    d : Derivatives
        Dimensional body-axis derivatives.
    u0, w0 : float
        Body-axis components of the reference airspeed [ft/s].
    theta0_rad : float
        Reference attitude [rad].
    g : float, optional
        Gravity [ft/s^2]; default 32.174 (the thesis uses 32.2).

    Returns
    -------
    numpy.ndarray
        ``[A, B, C, D, E]``, highest power first (the order ``numpy.roots`` takes).

    Raises
    ------
    ValueError
        If ``Zwdot == 1``.

    References
    ----------
    Winters, GAM/AE/68-11 (1968), Section V (stability determinant and quartic),
    Appendices B and C (``A = ZWDOTM-1.`` ... ``E = 32.2*(...)``).
    """
    a = _one_minus_zwdot(d)
    c, S = math.cos(theta0_rad), math.sin(theta0_rad)
    Xu, Xw, Zu, Zw, Mu, Mw, Mwd, Mq = d.Xu, d.Xw, d.Zu, d.Zw, d.Mu, d.Mw, d.Mwdot, d.Mq
    Zt = d.Zq + u0
    A = a
    B = -a * (Xu + Mq) - Zw - Mwd * Zt
    C = Xu * (a * Mq + Zw + Mwd * Zt) + Zw * Mq - Mw * Zt - Zu * Xw + w0 * (Zu * Mwd + a * Mu) + g * S * Mwd
    D = (
        -Xu * (Zw * Mq - Mw * Zt)
        + Xw * (Zu * Mq - Mu * Zt)
        + w0 * (Zu * Mw - Mu * Zw)
        + g * c * (Zu * Mwd + a * Mu)
        + g * S * (Mw - Xu * Mwd)
    )
    E = g * c * (Zu * Mw - Mu * Zw) + g * S * (Xw * Mu - Xu * Mw)
    return np.array([A, B, C, D, E], dtype=float)


def _sort_roots(r: np.ndarray) -> np.ndarray:
    r = np.asarray(r, dtype=complex)
    return r[np.lexsort((r.imag, r.real))]


def roots(d: Derivatives, u0: float, w0: float, theta0_rad: float, g: float = G_FPS2) -> np.ndarray:
    """The four roots of the Section V quartic [1/s].

    Parameters
    ----------
    d, u0, w0, theta0_rad, g
        As for :func:`quartic`.

    Returns
    -------
    numpy.ndarray
        Complex (4,), ``numpy.roots`` of :func:`quartic`, sorted by ascending real
        part, then ascending imaginary part (a conjugate pair: negative imaginary
        part first). Fewer than four if the leading coefficients vanish.

    References
    ----------
    Winters, GAM/AE/68-11 (1968), Section V; the programs' ``CALL SMULR``.

    Examples
    --------
    A conventional aircraft at u0 = 300 ft/s, theta0 = 0: a short period and a phugoid.

    >>> d = Derivatives(Xu=-0.02, Xw=0.05, Zu=-0.2, Zw=-0.6, Zwdot=0.0, Zq=0.0, Mu=0.0, Mw=-0.01,
    ...                 Mwdot=0.0, Mq=-1.0)
    >>> [m.label for m in modes(roots(d, 300.0, 0.0, 0.0))]
    ['short period', 'phugoid']
    """
    return _sort_roots(np.roots(quartic(d, u0, w0, theta0_rad, g)))


@dataclass(frozen=True)
class Mode:
    """One real root, or one complex-conjugate pair, of the stability quartic.

    Attributes
    ----------
    re : float
        Real part [1/s]; positive is unstable.
    im : float
        Imaginary part [rad/s] of the root with positive imaginary part; 0 if real.
    t_double_s : float or None
        Time to double amplitude ln 2 / re [s] if re > 0, else None.
    t_half_s : float or None
        Time to half amplitude ln 2 / (-re) [s] if re < 0, else None.
    period_s : float or None
        Period 2 pi / im [s] for a pair, None for a real root.
    zeta : float or None
        Damping ratio -re / |s|. For a real root this is -sign(re): +1 for a
        stable (convergent) root, -1 for an unstable (divergent) one. None for s = 0.
    wn : float
        Natural frequency |s| [rad/s]; for a real root, |re| (1 / time constant).
    label : str
        "short period" or "phugoid" in the classical case (two complex pairs),
        else "stable|unstable|neutral real|oscillatory".
    """

    re: float
    im: float
    t_double_s: float | None
    t_half_s: float | None
    period_s: float | None
    zeta: float | None
    wn: float
    label: str

    @property
    def is_real(self) -> bool:
        """True for a real root (``im == 0``)."""
        return self.im == 0.0

    @property
    def stable(self) -> bool:
        """True if the mode decays (re < 0)."""
        return self.re < 0.0


def _is_real(s: complex) -> bool:
    return abs(s.imag) <= REAL_TOL * max(1.0, abs(s))


def _plain_label(re: float, oscillatory: bool) -> str:
    kind = "oscillatory" if oscillatory else "real"
    sense = "unstable" if re > 0 else "stable" if re < 0 else "neutral"
    return f"{sense} {kind}"


def _mode(s: complex, label: str) -> Mode:
    re = float(s.real)
    real = _is_real(s)
    im = 0.0 if real else abs(float(s.imag))
    wn = abs(re) if real else math.hypot(re, im)
    ln2 = math.log(2.0)
    return Mode(
        re=re,
        im=im,
        t_double_s=ln2 / re if re > 0 else None,
        t_half_s=ln2 / -re if re < 0 else None,
        period_s=None if real else 2.0 * math.pi / im,
        zeta=-re / wn if wn > 0 else None,
        wn=wn,
        label=label,
    )


def modes(roots: np.ndarray) -> list[Mode]:
    """Describe roots of the stability quartic as modes.

    Each real root (``|Im s| <= 1e-9 max(1, |s|)``) gives one Mode; each
    complex-conjugate pair gives one Mode, from its root with positive
    imaginary part. If the roots are exactly two complex pairs (the classical
    conventional-aircraft case) the pair of larger natural frequency is the
    "short period" and the other the "phugoid", whatever their stability;
    otherwise (as in the hover, Section VI) each mode is labelled plainly
    "unstable real", "stable real", "unstable oscillatory", "stable
    oscillatory" (or "neutral ..." if re == 0).

    Parameters
    ----------
    roots : array_like
        Roots [1/s], e.g. from :func:`roots`; complex roots must come in
        conjugate pairs (to a relative 1e-6).

    Returns
    -------
    list of Mode
        Sorted by ascending real part, then ascending imaginary part.

    Raises
    ------
    ValueError
        If a complex root has no conjugate partner.

    References
    ----------
    Winters, GAM/AE/68-11 (1968), Section VI, "Stability of the Accelerating
    Transition" (times to double/half amplitude, periods, short period and phugoid).
    """
    r = _sort_roots(np.atleast_1d(np.asarray(roots, dtype=complex)))
    real = [s for s in r if _is_real(s)]
    upper = sorted((s for s in r if not _is_real(s) and s.imag > 0), key=lambda s: (s.real, s.imag))
    lower = sorted((s.conjugate() for s in r if not _is_real(s) and s.imag < 0), key=lambda s: (s.real, s.imag))
    unpaired = len(upper) != len(lower)
    if not unpaired:
        # Pair each upper root with its nearest lower conjugate, one to one.
        free = list(lower)
        for s in upper:
            k = min(range(len(free)), key=lambda i: abs(free[i] - s))
            if abs(free[k] - s) > _PAIR_TOL * max(1.0, abs(s)):
                unpaired = True
                break
            free.pop(k)
    if unpaired:
        raise ValueError(f"complex roots not in conjugate pairs: {r}")
    if not real and len(upper) == 2:
        sp, ph = sorted(upper, key=lambda s: (abs(s), s.imag), reverse=True)
        out = [_mode(sp, "short period"), _mode(ph, "phugoid")]
    else:
        out = [_mode(s, _plain_label(float(s.real), False)) for s in real]
        out += [_mode(s, _plain_label(float(s.real), True)) for s in upper]
    return sorted(out, key=lambda m: (m.re, m.im))


def mode_shapes(d: Derivatives, u0: float, w0: float, theta0_rad: float, g: float = G_FPS2) -> list:
    """Each longitudinal mode's eigenvector of :func:`state_matrix` (states u, w, q, theta),
    scaled to theta = 1 rad at phase 0.

    Parameters
    ----------
    d : Derivatives
        Body axes about the CG.
    u0, w0 : float
        Trim velocities [ft/s].
    theta0_rad : float
        Trim attitude [rad].
    g : float
        Gravity [ft/s^2].

    Returns
    -------
    list of (complex, numpy.ndarray, Mode)
        Root [1/s], eigenvector (u [ft/s], w [ft/s], q [rad/s], theta [rad] per rad of theta)
        and its :class:`Mode` (:func:`modes`), in ascending real part; a complex pair is one
        mode (its root with im >= 0); a mode without theta cannot be so scaled and is left out.
    """
    lam, vec = np.linalg.eig(state_matrix(d, u0, w0, theta0_rad, g))
    named = modes(lam)
    out = []
    for k in np.argsort(lam.real, kind="stable"):
        s_, v = lam[k], vec[:, k]
        if s_.imag < 0 or abs(v[3]) == 0.0:
            continue
        out.append((s_, v / v[3], min(named, key=lambda m: abs(complex(m.re, m.im) - s_))))
    return out


MODE_SHAPE_STATES = ("u", "w", "q")
"""The states :func:`mode_shape_ratios` gives against theta, in its order."""


def mode_shape_ratios(d: Derivatives, u0: float, w0: float, theta0_rad: float, g: float = G_FPS2) -> list[dict]:
    """Each longitudinal mode's shape as magnitudes and phases against theta: :func:`mode_shapes`
    with each eigenvector entry (u, w, q per rad of theta) as ``|v|`` and ``arg v``.

    Parameters
    ----------
    d, u0, w0, theta0_rad, g
        As for :func:`mode_shapes`.

    Returns
    -------
    list of dict
        One per mode, as :func:`mode_shapes` orders them: ``re`` [1/s], ``im`` [rad/s] (of the
        root with im >= 0; 0 for a real mode), ``mode_name`` (the :class:`Mode`'s label), and for
        each of u, w, q ``<state>_per_theta`` (u, w [ft/s per rad], q [rad/s per rad] = ``|s|``)
        and ``<state>_phase_deg`` [deg] relative to theta (q's is ``arg s``).
    """
    out = []
    for s_, v, m in mode_shapes(d, u0, w0, theta0_rad, g):
        out.append({"re": s_.real, "im": s_.imag if m.im else 0.0, "mode_name": m.label,
                    **{f"{n}_per_theta": abs(v[i]) for i, n in enumerate(MODE_SHAPE_STATES)},
                    **{f"{n}_phase_deg": np.degrees(np.angle(v[i])) for i, n in enumerate(MODE_SHAPE_STATES)}})
    return out
