"""JSBSim's own linearizer, ``jsbsim.FGLinearization``, as an independent cross-check.

``FGLinearization(fdm)`` (JSBSim ``src/initialization/FGLinearization.cpp`` and
``src/math/FGStateSpace.h``) differentiates the FDM numerically at its current
state and returns ``A, B, C, D`` of ``x_dot = A x + B u``, ``y = C x + D u``
(``y = x``). What it does, as read in the source and checked on the P.1127
(JSBSim 1.3.3):

* States, in this order, with the units it reports in ``x_units``: Vt [ft/s],
  Alpha [rad], Theta [rad], Q [rad/s], Beta [rad], Phi [rad], P [rad/s],
  Psi [rad], R [rad/s], Latitude [rad], Longitude [rad], Alt [ft] (a propeller
  engine would add Rpm states after Q; the P.1127 has none). Inputs: ThtlCmd,
  DaCmd, DeCmd, DrCmd [norm], i.e. ``fcs/throttle-cmd-norm``,
  ``fcs/aileron-cmd-norm``, ``fcs/elevator-cmd-norm``, ``fcs/rudder-cmd-norm``.
  The P.1127 reads the throttle and the normalized stick, pedals and lateral
  stick, but its analysis controls are the stick in inches, the nozzle angle and
  the flaps (``fcs/stick-cmd-in``, ``fcs/nozzle-cmd-deg``, ``fcs/flap-cmd-norm``),
  which FGLinearization does not perturb, so only ``A`` is of use here.
* Each entry is the fourth-order central difference
  ``(8 (f(x+h) - f(x-h)) - (f(x+2h) - f(x-2h))) / (12 h)`` with a fixed absolute
  step ``h = 1e-4`` in every state's own unit. Each trial state is written to
  the initial-condition object and evaluated by ``Initialize`` plus runs with
  integration suspended (so at the FDM's sim time, normally 0), the derivatives
  read from JSBSim: ``Vt_dot = (u udot + v vdot + w wdot) / Vt``,
  ``alpha_dot = aero/alphadot-rad_sec``, ``theta_dot = velocities/thetadot``,
  ``q_dot = accelerations/qdot-rad_sec2``, ``h_dot``.
* Python API (``jsbsim`` 1.3.3): ``lin.system_matrix`` (A), ``input_matrix``
  (B), ``output_matrix`` (C), ``feedforward_matrix`` (D), ``state_space``
  (all four), ``x0``, ``u0``, ``y0`` (the linearization point, in the units
  above), ``x_names``, ``x_units``, ``u_names``, ``u_units``, ``y_names``,
  ``y_units`` (tuples of str), ``write_scicoslab(path)``.

Two things the P.1127 needs before it can be linearized this way:

* ``FGLinearization`` reads ``GetEngine(0)->GetThruster()`` unconditionally,
  so a model with no JSBSim engine crashes the process (segmentation fault).
  The P.1127's Pegasus is a ``<system>`` with external forces; the aircraft
  therefore carries a zero-power placeholder engine 0
  (``engine/placeholder-engine.xml``), which adds no force, moment or mass,
  and :func:`jsbsim_longitudinal_A` refuses an FDM without an engine instead
  of crashing.
* The P.1127's downwash-lag term (tail lift with ``alphadot``) reads
  ``aero/alphadot-ic-rad_sec`` (0) at sim time 0, where every linearization
  point is evaluated, so JSBSim's ``A`` is the quasi-static one, without
  ``Z_wdot`` and ``M_wdot``. ``downwash_lag=True`` adds them exactly (see
  :func:`jsbsim_longitudinal_A`).

One entry of JSBSim's A is not the FDM's derivative: d(alpha_dot)/dVt.
FGStateSpace evaluates each trial with two runs and takes ``alpha_dot`` from
FGAuxiliary, which computes it at the start of the second run from the first
run's accelerations; in the first run the systems (JSBSim runs them before
FGAuxiliary) still see the previous trial's ``velocities/vt-fps``, so the
Pegasus thrust's speed dependence is missing from that entry, which is 10 %
off at 100 kt (nozzle 60 deg), 0.6 % at 150 kt and 0.3 % at 200 kt. The
other 15 entries equal central differences of the FDM's accelerations to
1e-6 (``tests/test_fdm_fglinearization.py``). It moves the phugoid frequency by
-7 % at 100 kt and by less than 0.4 % at 150 and 200 kt.

The body-axis model of ``pyanalysis.stability`` has states (u, w, q, theta);
:func:`jsbsim_longitudinal_A` converts JSBSim's (Vt, alpha, theta, q) block to
them exactly: by the similarity transform at a trim point, and with the chain
rule's acceleration term (:func:`chain_term`) at the accelerating transition's
points, which are not equilibria.
"""

from __future__ import annotations

import concurrent.futures  # its ProcessPoolExecutor (concurrent.futures.process) loads on first use
import multiprocessing as mp
import os
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from ..errors import InputError, ModelError
from ..model import FlightState, apply_state, load_fdm
from .trim import RESIDUALS

__all__ = [
    "CrossCheck",
    "fglinearization_eigenvalues",
    "REFERENCE_NOZZLE_DEG",
    "LONGITUDINAL_STATES",
    "BODY_STATES",
    "JSBSIM_UNITS",
    "ALPHADOT_IC",
    "LinearizationInfo",
    "chain_term",
    "va_to_body_jacobian",
    "jsbsim_longitudinal_A",
]

REFERENCE_NOZZLE_DEG = {100.0: 60.0, 150.0: 0.0, 200.0: 0.0}
"""Nozzle angle [deg] of the reference level trims, by airspeed [kt] (flaps
50 deg, 500 ft). At 100 kt the P.1127 cannot fly level with the nozzles aft:
at 0 and 10 deg the only solutions have the wing stalled (alpha 40-80 deg,
no wing lift) or the stick far beyond its travel. With the airfoils flying a
level trim exists from a nozzle angle of 53.3 deg (alpha 11.97 deg, at the
stall) up; 60 deg, the first multiple of 10, gives alpha 9.39 deg (2.6 deg
from the stall) with the jets carrying about 57 % of the weight: a partly
jet-borne point, not a wing-borne one."""

LONGITUDINAL_STATES = ("Vt", "Alpha", "Theta", "Q")
"""FGLinearization's longitudinal states, in its order."""

BODY_STATES = ("u", "w", "q", "theta")
"""The body-axis states of ``pyanalysis.stability`` [ft/s, ft/s, rad/s, rad]."""

JSBSIM_UNITS = {"Vt": "ft/s", "Alpha": "rad", "Theta": "rad", "Q": "rad/s", "Alt": "ft"}
"""Units FGLinearization reports (``x_units``) for the states used here."""

ALPHADOT_IC = "aero/alphadot-ic-rad_sec"
"""The alphadot the downwash-lag term reads at sim time 0 (aircraft/P1127/P1127.xml)."""

# Properties that must be the same before and after FGLinearization (the
# controls it does not own, the state, and what the state produces).
_WATCH = (
    "fcs/rpm-cmd-pct", "fcs/stick-cmd-in", "fcs/stick-pos-in", "fcs/nozzle-cmd-deg",
    "fcs/nozzle-pos-deg", "fcs/flap-cmd-norm", "fcs/flap-pos-norm", "fcs/tail-incidence-rad",
    "aero/downwash-schedule", "ap/attitude-hold-engage", ALPHADOT_IC,
    "velocities/u-fps", "velocities/w-fps", "velocities/q-rad_sec", "attitude/theta-rad",
    "position/h-sl-ft", "simulation/sim-time-sec",
    "propulsion/pegasus/thrust-cold-lbf", "propulsion/pegasus/thrust-hot-lbf",
    "forces/fbx-total-lbs", "forces/fbz-total-lbs", "moments/m-total-lbsft",
    *RESIDUALS,
)

# ---------------------------------------------------------------------------
# FGLinearization's longitudinal block in body axes
# ---------------------------------------------------------------------------

def va_to_body_jacobian(Vt_fps: float, alpha_rad: float) -> np.ndarray:
    """Jacobian T of (u, w, q, theta) with respect to (Vt, alpha, theta, q).

    With ``u = Vt cos(alpha)``, ``w = Vt sin(alpha)``::

        [du    ]   [cos a  -Vt sin a  0  0] [dVt   ]
        [dw    ] = [sin a   Vt cos a  0  0] [dalpha]
        [dq    ]   [0       0         0  1] [dtheta]
        [dtheta]   [0       0         1  0] [dq    ]

    Parameters
    ----------
    Vt_fps : float
        True airspeed [ft/s].
    alpha_rad : float
        Angle of attack [rad].

    Returns
    -------
    numpy.ndarray
        (4, 4); u, w in ft/s, q in rad/s, theta in rad against Vt [ft/s],
        alpha, theta [rad], q [rad/s].
    """
    c, s = np.cos(alpha_rad), np.sin(alpha_rad)
    return np.array([
        [c, -Vt_fps * s, 0.0, 0.0],
        [s, Vt_fps * c, 0.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
        [0.0, 0.0, 1.0, 0.0],
    ])


def chain_term(Vt_fps: float, alpha_rad: float, Vt_dot: float, alpha_dot: float) -> np.ndarray:
    """The chain rule's second term of ``d(T x_va_dot)/d x_va``: ``C[:, k] = (dT/dx_k) x_va_dot``.

    With ``u_dot = cos(a) Vt_dot - Vt sin(a) a_dot`` and ``w_dot = sin(a) Vt_dot +
    Vt cos(a) a_dot``, the (u, w) rows differentiated with ``T``'s entries held
    are ``T A_va``; this is the rest, from ``T``'s dependence on Vt and alpha::

        C[:, Vt]    = (-sin a a_dot,                 cos a a_dot)
        C[:, alpha] = (-sin a Vt_dot - Vt cos a a_dot, cos a Vt_dot - Vt sin a a_dot)

    Parameters
    ----------
    Vt_fps : float
        True airspeed [ft/s].
    alpha_rad : float
        Angle of attack [rad].
    Vt_dot : float
        dVt/dt at the point [ft/s^2].
    alpha_dot : float
        d(alpha)/dt at the point [rad/s].

    Returns
    -------
    numpy.ndarray
        (4, 4), rows (u, w, q, theta), columns (Vt, alpha, theta, q); 0 at an equilibrium.
    """
    c, s = np.cos(alpha_rad), np.sin(alpha_rad)
    C = np.zeros((4, 4))
    C[0, 0], C[1, 0] = -s * alpha_dot, c * alpha_dot
    C[0, 1] = -s * Vt_dot - Vt_fps * c * alpha_dot
    C[1, 1] = c * Vt_dot - Vt_fps * s * alpha_dot
    return C


@dataclass
class LinearizationInfo:
    """What :func:`jsbsim_longitudinal_A` found besides the body-axis matrix.

    Attributes
    ----------
    A_va : numpy.ndarray
        (4, 4) FGLinearization's block in its states (Vt, alpha, theta, q)
        [ft/s, rad, rad, rad/s], altitude dropped (with ``downwash_lag``, the
        corrected block).
    A_va_static : numpy.ndarray
        (4, 4) the block as FGLinearization returned it.
    T : numpy.ndarray
        (4, 4) :func:`va_to_body_jacobian` at the linearization point.
    C : numpy.ndarray
        (4, 4) :func:`chain_term` at the point (0 at an equilibrium);
        ``A_uwqt = (T @ A_va + C) @ inv(T)``.
    eig : numpy.ndarray
        Eigenvalues of ``A_uwqt`` [1/s], sorted by ascending real part, then
        imaginary part.
    eig_va : numpy.ndarray
        Eigenvalues of ``A_va`` [1/s], sorted the same way.
    x0 : dict
        The linearization point as FGLinearization read it, name -> value, in ``x_units``.
    x_names, x_units, u_names, u_units : tuple of str
        FGLinearization's full state and input lists.
    A_full, B_full : numpy.ndarray
        FGLinearization's full A (12 x 12) and B (12 x 4).
    alt_column : numpy.ndarray
        (4,) d(Vt_dot, alpha_dot, theta_dot, q_dot)/d(Alt) [per ft]: the
        density-gradient coupling that is dropped.
    alt_row : numpy.ndarray
        (4,) d(h_dot)/d(Vt, alpha, theta, q): h_dot = Vt sin(theta - alpha).
    lateral_coupling : float
        Largest |A| entry from the lateral and position states (Beta ... Longitude)
        into the longitudinal rows (Earth rotation terms, ~1e-4 and below).
    alphadot_column : numpy.ndarray or None
        (4,) d(Vt_dot, alpha_dot, theta_dot, q_dot)/d(``aero/alphadot-ic-rad_sec``)
        if ``downwash_lag``, else None.
    changed : dict
        Watched properties FGLinearization left different, name -> (before,
        after); tolerances 1e-9 relative (empty if none).
    restored : bool
        The state was re-applied after FGLinearization and every watched
        property came back to its value before (always False without ``state``).
    downwash_lag : bool
        Whether Z_wdot and M_wdot are included.
    """

    A_va: np.ndarray
    A_va_static: np.ndarray
    T: np.ndarray
    C: np.ndarray
    eig: np.ndarray
    eig_va: np.ndarray
    x0: dict
    x_names: tuple
    x_units: tuple
    u_names: tuple
    u_units: tuple
    A_full: np.ndarray
    B_full: np.ndarray
    alt_column: np.ndarray
    alt_row: np.ndarray
    lateral_coupling: float
    alphadot_column: np.ndarray | None = None
    changed: dict = field(default_factory=dict)
    restored: bool = False
    downwash_lag: bool = False


def _sorted(ev: np.ndarray) -> np.ndarray:
    ev = np.asarray(ev, dtype=complex)
    return ev[np.lexsort((ev.imag, ev.real))]


def _snapshot(fdm) -> dict:
    return {name: float(fdm[name]) for name in _WATCH}


def _diff(a: dict, b: dict, rtol: float = 1e-9, atol: float = 1e-6) -> dict:
    return {k: (a[k], b[k]) for k in a if abs(a[k] - b[k]) > atol + rtol * abs(a[k])}


def _va_derivatives(fdm) -> np.ndarray:
    """(Vt_dot, alpha_dot, theta_dot, q_dot) of the evaluated state, as FGStateSpace forms them."""
    u, w = fdm["velocities/u-fps"], fdm["velocities/w-fps"]
    udot, wdot = fdm["accelerations/udot-ft_sec2"], fdm["accelerations/wdot-ft_sec2"]
    V2 = u * u + w * w
    return np.array([(u * udot + w * wdot) / np.sqrt(V2), (u * wdot - w * udot) / V2,
                     fdm["velocities/thetadot-rad_sec"], fdm["accelerations/qdot-rad_sec2"]])


def _alphadot_column(fdm, state: FlightState, h: float = 1e-3) -> np.ndarray:
    """d(Vt_dot, alpha_dot, theta_dot, q_dot)/d(alphadot fed to the downwash-lag term), central difference."""
    def at(adot):
        extra = dict(state.extra)
        extra[ALPHADOT_IC] = adot
        apply_state(fdm, replace(state, extra=extra))
        return _va_derivatives(fdm)

    a0 = float(state.extra.get(ALPHADOT_IC, 0.0))
    return (at(a0 + h) - at(a0 - h)) / (2.0 * h)


def jsbsim_longitudinal_A(fdm, state: FlightState | None = None, *, downwash_lag: bool = False):
    """JSBSim's own linearization, longitudinal block, in body states (u, w, q, theta).

    Calls ``jsbsim.FGLinearization(fdm)`` at the FDM's current state (``state``
    applied first, if given), takes the rows and columns of (Vt, alpha, theta,
    q) of its A [ft/s, rad, rad, rad/s; the units are checked against its
    ``x_units``], drops altitude (the density-gradient coupling
    ``d(...)/dAlt``, ~1e-4 per ft and below, is kept in ``info.alt_column``;
    the body-axis model of ``pyanalysis.stability`` has no altitude state) and
    the lateral states (decoupled in symmetric flight but for Earth-rotation
    terms, ``info.lateral_coupling``), and converts exactly to (u, w, q, theta)::

        x_uw = T x_va,   A_uwqt = (T A_va + C) T^-1,

    ``T`` = :func:`va_to_body_jacobian` at the linearization point and ``C`` the
    chain rule's other term, ``C[:, k] = (dT/dx_k) x_va_dot`` (:func:`chain_term`),
    from the FDM's accelerations at the point (read with the downwash-lag input at
    the state's value, not at the fixed point ``downwash_lag`` solves for: with
    ``|e b|`` of 0.001-0.002 that is 0.2 % of ``C``). ``C`` vanishes at an
    equilibrium, where the transform is the similarity ``T A_va T^-1`` and the
    roots are the same in both state sets. Along the accelerating transition
    (Vt_dot about 20 ft/s^2) it does not vanish: a point that is not an equilibrium
    has frozen-point roots that depend on the states chosen. In (Vt, alpha) the
    phugoid at 60-100 kt is unstable (+0.003 to +0.02 1/s); in (u, w, q, theta),
    the thesis's body axes and the project's, it is stable, and these are the roots
    the project reports.

    The block is JSBSim's as returned, with its one known error
    (d(alpha_dot)/dVt lacks the thrust's speed dependence; see the module
    docstring): it is a cross-check, not the project's linearization.

    FGLinearization writes its trial states into the FDM's initial conditions
    and leaves the FDM at its linearization point; the controls it does not
    own (RPM, stick, nozzle, flaps, downwash schedule) are properties it never
    writes, so every trial runs with the FDM's. Both are checked: the watched
    properties before and after are compared (``info.changed``) and, with
    ``state``, the state is re-applied (``info.restored``).

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded P.1127 (:func:`pyanalysis.model.load_fdm`); it must have a JSBSim
        engine 0, as the P.1127's placeholder is, or FGLinearization crashes.
    state : FlightState, optional
        The state to linearize at, normally a :func:`pyanalysis.fdm.trim.level_trim`; applied
        before and re-applied after. Without it the FDM is linearized where it
        stands (sim time should be 0, as after ``apply_state``: at a later time
        the downwash-lag term reads JSBSim's alphadot of the previous step).
    downwash_lag : bool
        JSBSim's A at sim time 0 is quasi-static: the tail's downwash-lag term
        reads ``aero/alphadot-ic-rad_sec``, held by FGLinearization's trials, so
        Z_wdot and M_wdot are absent. With ``downwash_lag=True`` (needs
        ``state``) they are added exactly: with ``b`` =
        d(x_va_dot)/d(alphadot-ic) (a central difference of the FDM's
        accelerations; linear, since the tail lift is linear in it) and ``e``
        the alpha row, ``x_dot = A x + b alpha_dot`` and ``alpha_dot = e x_dot``
        give ``A_va = A + b (e A) / (1 - e b)``.

    Returns
    -------
    A_uwqt : numpy.ndarray
        (4, 4) with ``d/dt [u, w, q, theta] = A_uwqt @ [u, w, q, theta]``; u, w
        in ft/s, q in rad/s, theta in rad.
    info : LinearizationInfo
        The (Vt, alpha, theta, q) block, the transform, the eigenvalues of both,
        FGLinearization's full matrices and names, and the checks.

    Raises
    ------
    pyanalysis.errors.ModelError
        If the FDM has no engine, or FGLinearization's states or units are not
        the expected ones.
    """
    import jsbsim

    if fdm.get_propulsion().get_num_engines() < 1:
        raise ModelError("jsbsim.FGLinearization needs an engine 0 (it calls GetEngine(0)->GetThruster() and "
                         "crashes without one); this FDM has none")
    if downwash_lag and state is None:
        raise InputError("downwash_lag=True needs the state (it is re-evaluated with alphadot perturbed)")
    if state is not None:
        apply_state(fdm, state)
    before = _snapshot(fdm)

    dt = fdm.get_delta_t()
    lin = jsbsim.FGLinearization(fdm)
    if dt > 0 and fdm.get_delta_t() == 0:
        # FGLinearization suspends integration (dt = 0) in nested calls and does
        # not restore it, so resume_integration() would not either: without this
        # the FDM would no longer advance in time.
        fdm.set_dt(dt)

    after = _snapshot(fdm)
    names, units = tuple(lin.x_names), tuple(lin.x_units)
    missing = [n for n in (*LONGITUDINAL_STATES, "Alt") if n not in names]
    if missing:
        raise InputError(f"FGLinearization has no state {missing}: its states are {names}")
    for n in (*LONGITUDINAL_STATES, "Alt"):
        if units[names.index(n)] != JSBSIM_UNITS[n]:
            raise ModelError(f"FGLinearization's {n} is in {units[names.index(n)]}, expected {JSBSIM_UNITS[n]}")
    A = np.array(lin.system_matrix, dtype=float)
    B = np.array(lin.input_matrix, dtype=float)
    ix = [names.index(n) for n in LONGITUDINAL_STATES]
    ialt = names.index("Alt")
    others = [i for i in range(len(names)) if i not in ix and i != ialt]
    A_static = A[np.ix_(ix, ix)]
    x0 = dict(zip(names, (float(v) for v in lin.x0)))

    A_va = A_static.copy()
    b = None
    if downwash_lag:
        b = _alphadot_column(fdm, state)
        e = np.array([0.0, 1.0, 0.0, 0.0])
        A_va = A_static + np.outer(b, e @ A_static) / (1.0 - e @ b)

    restored = False
    if state is not None:
        apply_state(fdm, state)
        restored = not _diff(before, _snapshot(fdm))

    T = va_to_body_jacobian(x0["Vt"], x0["Alpha"])
    C = chain_term(x0["Vt"], x0["Alpha"], *_va_derivatives(fdm)[:2])
    A_uw = (T @ A_va + C) @ np.linalg.inv(T)
    info = LinearizationInfo(
        A_va=A_va,
        A_va_static=A_static,
        T=T,
        C=C,
        eig=_sorted(np.linalg.eigvals(A_uw)),
        eig_va=_sorted(np.linalg.eigvals(A_va)),
        x0=x0,
        x_names=names,
        x_units=units,
        u_names=tuple(lin.u_names),
        u_units=tuple(lin.u_units),
        A_full=A,
        B_full=B,
        alt_column=A[ix, ialt].copy(),
        alt_row=A[ialt, ix].copy(),
        lateral_coupling=float(np.max(np.abs(A[np.ix_(ix, others)]))) if others else 0.0,
        alphadot_column=b,
        changed=_diff(before, after),
        restored=restored,
        downwash_lag=downwash_lag,
    )
    return A_uw, info


def fglinearization_eigenvalues(states: list, root: Path | str | None = None, dataset: str = "independent") -> list:
    """JSBSim's own linearizer at each state: the eigenvalues [1/s] of FGLinearization's
    longitudinal block in body axes, with the downwash lag added
    (:func:`pyanalysis.fdm.fglinearization.jsbsim_longitudinal_A`), in a fresh FDM.

    Parameters
    ----------
    states : list of FlightState
    root : path, optional
        JSBSim root; default the model shipped in the package.
    dataset : {"independent", "reconstructed", "reconstructed-fortran"}
        The data set (:func:`pyanalysis.model.load_fdm`).
    """
    fdm = load_fdm(root, dataset=dataset)
    out = []
    for state in states:
        A, _ = jsbsim_longitudinal_A(fdm, state, downwash_lag=True)
        out.append(np.sort_complex(np.linalg.eigvals(A)))
    return out


class CrossCheck:
    """FGLinearization at a transition's points above a speed, in the background.

    FGLinearization costs about 85 ms a point, 90 times the project's own
    linearization; on a machine with a second core it runs in a forked process
    while the caller writes tables and draws figures, and :meth:`attach` collects
    it (inline where ``fork`` is not available).

    Parameters
    ----------
    states : dict
        point id -> FlightState, the points to cross-check.
    root : path, optional
        JSBSim root; default the model shipped in the package.
    background : bool
        Run in forked processes if the platform has ``fork`` and more than one core.
    dataset : {"independent", "reconstructed", "reconstructed-fortran"}
        The data set (:func:`pyanalysis.model.load_fdm`).
    """

    def __init__(self, states: dict, root: Path | str | None = None, background: bool = True,
                 dataset: str = "independent"):
        self.ids = list(states)
        states = [states[i] for i in self.ids]
        self._pool = None
        cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
        if background and "fork" in mp.get_all_start_methods() and cores > 1 and states:
            # One worker per core but the caller's, the points dealt out in turn: the
            # caller's own work (tables, figures) keeps a core (on 2 cores, one worker
            # finished the main job 0.5 s sooner than two).
            n = min(cores - 1, len(states))
            self._pool = concurrent.futures.ProcessPoolExecutor(max_workers=n, mp_context=mp.get_context("fork"))
            self._futures = [self._pool.submit(fglinearization_eigenvalues, states[i::n], root, dataset)
                             for i in range(n)]
        else:
            self._eig = fglinearization_eigenvalues(states, root, dataset) if states else []

    @classmethod
    def of_points(cls, points: list, above_kts: float = 30.0, **kw) -> "CrossCheck":
        """The cross-check of the points faster than ``above_kts`` [kt] (FGLinearization is
        singular at V = 0 and its alpha is meaningless near it).

        Parameters
        ----------
        points : list of SamplePoint
        above_kts : float
        **kw
            ``root``, ``background``, ``dataset`` as for the class.
        """
        return cls({p.point_id: p.state for p in points if p.V_kts > above_kts}, **kw)

    def attach(self, points: list) -> list:
        """Wait for the cross-check and put its eigenvalues on the points (``fglin``).

        Parameters
        ----------
        points : list of SamplePoint
            The transition's points; those cross-checked get ``fglin``.
        """
        if self._pool is not None:
            try:
                parts = [f.result() for f in self._futures]
            finally:
                self._pool.shutdown()
                self._pool = None
            n = len(parts)
            self._eig = [parts[i % n][i // n] for i in range(sum(len(p) for p in parts))]
        by_id = dict(zip(self.ids, self._eig))
        for p in points:
            if p.point_id in by_id:
                p.fglin = by_id[p.point_id]
        return points
