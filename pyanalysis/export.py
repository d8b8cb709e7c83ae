"""Tables of derivatives and roots along a transition, in the project's CSV contract.

``derivatives.csv``: one row per (point, source, axes); ``roots.csv``: one row
per root. Units are documented in :data:`UNITS` and written as ``#`` comment
lines above the header (``pandas.read_csv(path, comment="#")`` reads them).
"""

from __future__ import annotations

from dataclasses import asdict
from pathlib import Path

import numpy as np
import pandas as pd

from .axes import DERIVATIVES, body_to_wind
from .transitions import TransitionPoint

__all__ = ["UNITS", "ROOT_UNITS", "derivative_table", "root_table", "mode_rows", "write_csv", "hawker_siddeley_table",
           "table1_markdown"]

UNITS = {
    "V_kts": "kt", "alpha_deg": "deg", "theta_deg": "deg", "nozzle_deg": "deg",
    "source": "jsbsim | closed_form | hawker_siddeley",
    "axes": "body_cg (body axes, moments about the CG) | body_ac (body axes about the wing-body a.c.) | "
            "wind_ac (wind axes about the a.c.)",
    "Xu": "1/s", "Xw": "1/s", "Zu": "1/s", "Zw": "1/s", "Zwdot": "dimensionless", "Zq": "ft/s per rad/s",
    "Mu": "1/(ft s)", "Mw": "1/(ft s)", "Mwdot": "1/ft", "Mq": "1/s",
}
"""Column units of derivatives.csv (thesis Sec. IV dimensional derivatives)."""

ROOT_UNITS = {
    "V_kts": "kt", "source": "jsbsim | closed_form", "re": "1/s", "im": "rad/s",
    "t_double_s": "s, time to double amplitude (unstable roots)",
    "t_half_s": "s, time to half amplitude (stable roots)", "period_s": "s (oscillatory roots)",
    "mode": "short period | phugoid | plain description",
}


def derivative_table(points: list[TransitionPoint], source: str = "closed_form") -> pd.DataFrame:
    """Rows (point x axes) of the closed-form derivatives of a transition."""
    rows = []
    for p in points:
        ac = asdict(p.body_ac)
        wind = body_to_wind(ac, np.radians(p.alpha_deg))
        for axes, values in (("body_cg", asdict(p.body_cg)), ("body_ac", ac), ("wind_ac", wind)):
            rows.append({"V_kts": p.V_kts, "alpha_deg": p.alpha_deg, "theta_deg": p.theta_deg,
                         "nozzle_deg": p.nozzle_deg, "source": source, "axes": axes,
                         **{k: float(values[k]) for k in DERIVATIVES}})
    return pd.DataFrame(rows, columns=list(UNITS))


def mode_rows(V_kts: float, source: str, mode_list) -> list[dict]:
    """roots.csv rows of one point's modes: a complex pair is one mode, both roots listed."""
    return [{"V_kts": V_kts, "source": source, "re": m.re, "im": im, "t_double_s": m.t_double_s,
             "t_half_s": m.t_half_s, "period_s": m.period_s, "mode": m.label}
            for m in mode_list for im in ((m.im, -m.im) if m.im else (0.0,))]


def root_table(points: list[TransitionPoint], source: str = "closed_form") -> pd.DataFrame:
    """Rows (point x root) of the stability roots about the CG of a thesis transition."""
    rows = [row for p in points for row in mode_rows(p.V_kts, source, p.modes)]
    return pd.DataFrame(rows, columns=list(ROOT_UNITS))


def write_csv(df: pd.DataFrame, path: Path | str, units: dict, title: str) -> Path:
    """Write ``df`` with ``#`` lines giving the title and each column's unit."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w") as f:
        f.write(f"# {title}\n")
        for col, unit in units.items():
            f.write(f"# {col}: {unit}\n")
        df.to_csv(f, index=False, float_format="%.6g")
    return path


def hawker_siddeley_table() -> pd.DataFrame:
    """Table I in the derivatives.csv contract: source hawker_siddeley, axes wind_ac
    (Hawker Siddeley's own) and body_ac (the thesis's conversion); M_q = M'_q in both.
    Derivatives Table I does not give are NaN."""
    from .validation import load_table1
    t = load_table1()
    rows = []
    for _, r in t.iterrows():
        base = {"V_kts": r.V_kts, "alpha_deg": r.alpha_deg, "theta_deg": np.nan, "nozzle_deg": np.nan,
                "source": "hawker_siddeley"}
        for axes, suffix in (("wind_ac", "_w"), ("body_ac", "_b")):
            vals = {k: float(r[k + suffix]) if k + suffix in t.columns else np.nan for k in DERIVATIVES}
            vals["Mq"] = float(r.Mq_w)
            rows.append({**base, "axes": axes, **vals})
    return pd.DataFrame(rows, columns=list(UNITS))


def table1_markdown(derivs: pd.DataFrame, names=("Xu", "Zw", "Mq", "Mu", "Mw")) -> str:
    """A Markdown table: JSBSim and Hawker Siddeley, body axes at the a.c., at the Table I
    speeds, from a derivatives.csv frame (JSBSim's point nearest each speed)."""
    hs = derivs[(derivs["source"] == "hawker_siddeley") & (derivs["axes"] == "body_ac")]
    js = derivs[(derivs["source"] == "jsbsim") & (derivs["axes"] == "body_ac")]
    head = "| V kt | alpha deg JSBSim / HS | " + " | ".join(f"{k} JSBSim / HS" for k in names) + " |"
    lines = [head, "|---" * (2 + len(names)) + "|"]
    for _, h in hs.iterrows():
        j = js.iloc[int(np.argmin(np.abs(js.V_kts.to_numpy() - h.V_kts)))]
        cells = [f"{j[k]:.3g} / {h[k]:.3g}" for k in names]
        lines.append(f"| {h.V_kts:.0f} | {j.alpha_deg:.1f} / {h.alpha_deg:g} | " + " | ".join(cells) + " |")
    return "\n".join(lines)
