"""The outputs a study may ask for, computed from one transition's points.

Scalars (:data:`SCALARS`) describe the transition's stability as the thesis's
Section VI does: the worst time to double amplitude and where, where every root
turns stable, where the transition ends. Derivative outputs ``<D>_<cg|ac>@<V>kt``
(``Mw_cg@100kt``: M_w in body axes about the CG at 100 kt) and root outputs
``max_re@<V>kt`` (the largest real part of the quartic's roots about the CG,
1/s) are interpolated linearly in airspeed between the transition's points, and
NaN beyond the speeds it reaches.

The worst instability is :func:`pyanalysis.comparison.section_vi.worst_root`'s, the
rule of the validation page's Section VI table; "stable from" is that table's
rule too: the first point faster than the last point with an unstable root.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np

from ..derivatives import DERIVATIVES, UNITS
from ..comparison.section_vi import worst_root
from ..stability import modes as _modes

__all__ = ["SCALARS", "parse_output", "output_unit", "Track", "track_of", "evaluate_outputs"]

SCALARS = {
    "worst_t_double_s": ("s", "shortest time to double amplitude of any unstable root (inf: none)"),
    "worst_re_per_s": ("1/s", "largest real part of any root (ln 2 / worst_t_double_s when unstable): finite "
                              "where worst_t_double_s is inf, so it takes Sobol' indices"),
    "worst_V_kts": ("kt", "airspeed of the worst instability (NaN: none)"),
    "worst_period_s": ("s", "period of the worst instability (NaN: real root, or none)"),
    "stable_from_kts": ("kt", "every root stable from this airspeed on (NaN: never)"),
    "end_V_kts": ("kt", "airspeed at the end of the transition (nozzles at 0 deg)"),
    "max_alpha_deg": ("deg", "largest angle of attack along the transition"),
}
"""Scalar outputs: name -> (unit, meaning)."""

_AXES = {"cg": "body_cg", "ac": "body_ac"}
_DERIV = re.compile(r"^(?P<d>[A-Za-z]+)_(?P<axes>cg|ac)@(?P<V>\d+(\.\d+)?)kt$")
_ROOT = re.compile(r"^max_re@(?P<V>\d+(\.\d+)?)kt$")


def parse_output(name: str):
    """What an output name asks for.

    Parameters
    ----------
    name : str

    Returns
    -------
    tuple
        ``("scalar", name)``, ``("derivative", D, axes, V_kts)`` or ``("root", V_kts)``.

    Raises
    ------
    KeyError
        For a name that is none of these, with the accepted forms.
    """
    if name in SCALARS:
        return ("scalar", name)
    m = _DERIV.match(name)
    if m and m["d"] in DERIVATIVES:
        return ("derivative", m["d"], _AXES[m["axes"]], float(m["V"]))
    m = _ROOT.match(name)
    if m:
        return ("root", float(m["V"]))
    raise KeyError(f"unknown output {name!r}: expected one of {', '.join(SCALARS)}, "
                   f"<derivative>_<cg|ac>@<V>kt (derivative one of {', '.join(DERIVATIVES)}) or max_re@<V>kt")


def output_unit(name: str) -> str:
    """The unit of an output.

    Parameters
    ----------
    name : str
    """
    kind = parse_output(name)
    if kind[0] == "scalar":
        return SCALARS[name][0]
    if kind[0] == "derivative":
        return UNITS[kind[1]]
    return "1/s"


@dataclass
class Track:
    """One transition point as the outputs read it (from either pipeline).

    Attributes
    ----------
    V_kts, alpha_deg : float
    derivs : dict
        axes (``body_cg``, ``body_ac``) -> Derivatives.
    roots : ndarray
        Roots about the CG [1/s].
    modes : list of Mode
    """

    V_kts: float
    alpha_deg: float
    derivs: dict
    roots: np.ndarray
    modes: list


def track_of(points, source: str) -> list:
    """The points of a transition (thesis :class:`~pyanalysis.thesis.transition_programs.TransitionPoint`
    or FDM :class:`~pyanalysis.fdm.transition_flights.SamplePoint`) as :class:`Track`.

    Parameters
    ----------
    points : list
    source : {"closed_form", "jsbsim"}
        Whose derivatives and roots.
    """
    out = []
    for p in points:
        r = p.root_sets()[source]
        out.append(Track(V_kts=p.V_kts, alpha_deg=p.alpha_deg,
                         derivs={axes: p.derivs[(source, axes)] for axes in _AXES.values()},
                         roots=r, modes=_modes(r)))
    return out


def _interp(V, y, at):
    order = np.argsort(V, kind="stable")
    V, y = V[order], np.asarray(y, dtype=float)[order]
    if len(V) == 0 or at < V[0] - 1e-9 or at > V[-1] + 1e-9:
        return float("nan")
    return float(np.interp(at, V, y))


def evaluate_outputs(track: list, names, window_kts=(0.0, float("inf"))) -> dict:
    """The outputs ``names`` of one transition.

    Parameters
    ----------
    track : list of Track
        In order of increasing airspeed (both transitions accelerate monotonically).
    names : sequence of str
        Output names (:func:`parse_output`).
    window_kts : (float, float)
        Speeds [kt] over which the worst instability is sought.

    Returns
    -------
    dict
        name -> float.
    """
    V = np.array([p.V_kts for p in track])
    worst = worst_root(track, *window_kts)
    unstable = [p.V_kts for p in track if any(m.re > 0 for m in p.modes)]
    later = [p.V_kts for p in track if not unstable or p.V_kts > max(unstable)]
    scal = {
        "worst_t_double_s": worst[0] if worst else float("inf"),
        "worst_re_per_s": float(max(np.max(np.real(p.roots)) for p in track)),
        "worst_V_kts": worst[1] if worst else float("nan"),
        "worst_period_s": (worst[3] if worst and worst[3] else float("nan")),
        "stable_from_kts": min(later) if later else float("nan"),
        "end_V_kts": float(V[-1]),
        "max_alpha_deg": float(max(p.alpha_deg for p in track)),
    }
    out = {}
    for name in names:
        kind = parse_output(name)
        if kind[0] == "scalar":
            out[name] = float(scal[name])
        elif kind[0] == "derivative":
            _, dname, axes, at = kind
            out[name] = _interp(V, [getattr(p.derivs[axes], dname) for p in track], at)
        else:
            out[name] = _interp(V, [float(np.max(np.real(p.roots))) for p in track], kind[1])
    return out
