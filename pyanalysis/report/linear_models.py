"""The linear models of a transition as files: A, B, C, D at every point, longitudinal and
lateral, with the state and input names and units, as ``.npz`` (numpy), ``.mat`` (MATLAB,
``scipy.io.savemat``) and CSV (one row per matrix element). Formats only: the models are
:func:`pyanalysis.handling.statespace.model_at` and :func:`~pyanalysis.handling.statespace.lateral_model_at`.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..fdm.lateral_linearize import LATERAL_CONTROLS, lateral_matrix
from ..handling.statespace import LATERAL_STATE_UNITS, LATERAL_STATES, STATE_UNITS, STATES, input_matrix
from ..stability import state_matrix
from ..units import G_FPS2

__all__ = ["INPUT_UNITS", "linear_models", "write_linear_models"]

INPUT_UNITS = {"stick_in": "in", "nozzle_deg": "deg", "rpm_pct": "%", "aileron_norm": "-", "rudder_norm": "-"}
"""The inputs' units: stick inches (positive forward), nozzle angle, engine speed, and the
normalized lateral stick and pedals (JSBSim's fcs/aileron-cmd-norm, fcs/rudder-cmd-norm)."""


def linear_models(points) -> dict:
    """The arrays, stacked by point.

    Parameters
    ----------
    points : list of pyanalysis.fdm.transition_flights.SamplePoint
        JSBSim's points (with control derivatives and the lateral linearization).

    Returns
    -------
    dict
        ``V_kts`` (n,), ``point`` (n,); per plane (``long_``, ``lat_``): ``A`` (n, 4, 4),
        ``B`` (n, 4, m), ``C``, ``D``, and the names ``states``, ``inputs``, ``state_units``,
        ``input_units`` (arrays of str).
    """
    # the matrices of model_at's and lateral_model_at's StateSpace, without building them (a
    # python-control object costs more than the rest of a point)
    out = {"V_kts": np.array([p.V_kts for p in points]), "point": np.array([p.point_id for p in points])}
    long_A, long_B, lat_A, lat_B = [], [], [], []
    for p in points:
        s, th = p.state, np.radians(p.state.theta_deg)
        d = p.derivs[("jsbsim", "body_cg")]
        long_A.append(state_matrix(d, s.u_fps, s.w_fps, th, G_FPS2))
        long_B.append(input_matrix(d, p.controls["jsbsim"]))
        ld, _ = p.lateral["jsbsim"]
        lat_A.append(lateral_matrix(ld, s.u_fps, s.w_fps, th, p.gravity_fps2))
        lat_B.append(p.lateral_controls["jsbsim"])
    inputs = {"long": list(points[0].controls["jsbsim"].inputs), "lat": list(LATERAL_CONTROLS)}
    for prefix, A, B, states, units in (("long", long_A, long_B, STATES, STATE_UNITS),
                                        ("lat", lat_A, lat_B, LATERAL_STATES, LATERAL_STATE_UNITS)):
        A, B = np.array(A), np.array(B)
        n, m = A.shape[0], B.shape[2]
        out[f"{prefix}_A"], out[f"{prefix}_B"] = A, B
        out[f"{prefix}_C"] = np.broadcast_to(np.eye(4), (n, 4, 4)).copy()
        out[f"{prefix}_D"] = np.zeros((n, 4, m))
        out[f"{prefix}_states"] = np.array(states)
        out[f"{prefix}_inputs"] = np.array(inputs[prefix])
        out[f"{prefix}_state_units"] = np.array([units[x] for x in states])
        out[f"{prefix}_input_units"] = np.array([INPUT_UNITS[x] for x in inputs[prefix]])
    return out


def write_linear_models(points, out: Path | str, title: str) -> list:
    """Write ``linear_models.npz``, ``linear_models.mat`` and ``linear_models.csv`` into ``out``.

    Parameters
    ----------
    points : list of SamplePoint
    out : path
        The output folder.
    title : str
        The CSV's header line.

    Returns
    -------
    list of pathlib.Path
    """
    from scipy.io import savemat
    out = Path(out)
    d = linear_models(points)
    npz, mat, csv = out / "linear_models.npz", out / "linear_models.mat", out / "linear_models.csv"
    np.savez(npz, **d)
    savemat(mat, {k: (v.astype(object) if v.dtype.kind == "U" else v) for k, v in d.items()}, do_compression=True)
    _fixed_mat_header(mat, title)
    lines = [f"# {title}: the linear models at each point, x_dot = A x + B u, y = C x + D u "
             "(body axes about the CG; states and inputs in the units of their names)",
             "point,V_kts,plane,matrix,row,column,value"]
    for plane in ("long", "lat"):
        states, inputs = list(d[f"{plane}_states"]), list(d[f"{plane}_inputs"])
        cols = {"A": states, "B": inputs, "C": states, "D": inputs}
        for i, (pid, V) in enumerate(zip(d["point"], d["V_kts"])):
            for m, col_names in cols.items():
                M = d[f"{plane}_{m}"][i]
                for r, rn in enumerate(states):
                    for c, cn in enumerate(col_names):
                        lines.append(f"{pid},{V:.6g},{plane},{m},{rn},{cn},{M[r, c]:.10g}")
    csv.write_text("\n".join(lines) + "\n")
    return [npz, mat, csv]


def _fixed_mat_header(path: Path, title: str) -> None:
    """Replace the MAT-file's 116-byte descriptive header, where scipy writes the time of
    writing, with a fixed text: the same run writes the same bytes (a run's folder is compared
    by hash in its manifest). The header is free text in the MAT-file 5 format."""
    text = f"MATLAB 5.0 MAT-file, written by pyanalysis: {title}".encode("ascii", "replace")[:116]
    with open(path, "r+b") as f:
        f.write(text.ljust(116, b" "))

