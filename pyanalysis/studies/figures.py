"""A study's figures: Sobol' indices, bands along the transition with Table I, design maps.

* :func:`sobol_indices` / :func:`sobol_figure`: first-order and total indices
  (SALib ``analyze.sobol``) of each scalar output, with their bootstrap 95 %
  intervals. Saltelli's estimator needs every row of a base sample's block (its
  A, B and D mixed rows); a block with a failed sample (an untrimmable
  transition) is dropped whole, so the indices are those of the trimmable
  designs, and the figure says how many blocks were kept.
* :func:`bands_figure`: for each derivative asked for at several speeds (and
  the largest real root), the median, the 5-95 % band and the full range over
  the samples against airspeed, with Hawker Siddeley's Table I values (body
  axes about the wing-body a.c., M_q from its wind-axis column, equal in body
  axes) drawn on the a.c. panels: shown, never fitted. The bands are along each
  sample's own transition, whose angle of attack differs from Table I's.
* :func:`map_figure`: the design map, one output over the map's two inputs.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from ..derivatives import UNITS
from ..model import aircraft_data, load_fdm
from ..report.plots import save_figure
from ..thesis.hawker_siddeley import load_table1
from .inputs import BY_NAME, nominal_values
from .outputs import SCALARS, parse_output
from .runner import read_table
from .sampling import salib_problem
from .spec import Study

__all__ = ["sobol_indices", "sobol_warning", "sobol_warnings", "SOBOL_CONF_LIMIT", "sobol_figure", "bands_figure", "map_figure", "study_figures", "band_table",
           "table1_inside"]

_LABEL = {"worst_re_per_s": "largest real root (1/s)", "worst_t_double_s": "worst time to double (s)",
          "worst_V_kts": "speed of the worst instability (kt)", "stable_from_kts": "stable from (kt)",
          "end_V_kts": "end speed (kt)", "max_alpha_deg": "largest alpha (deg)"}



def sobol_indices(study: Study, table, output: str, seed: int | None = None) -> dict:
    """First-order and total Sobol' indices of one output.

    Parameters
    ----------
    study : Study
        A study with ``sampling = "sobol"``.
    table : pandas.DataFrame
        Its ``table.csv`` (:func:`pyanalysis.studies.runner.read_table`).
    output : str
    seed : int, optional
        Seed of the bootstrap intervals (default the study's).

    Returns
    -------
    dict
        ``S1``, ``S1_conf``, ``ST``, ``ST_conf`` (arrays in the order of the inputs),
        ``blocks`` kept and ``blocks_total``.
    """
    from SALib.analyze import sobol
    D = len(study.inputs)
    y = table.sort_values("sample")[output].to_numpy(dtype=float).reshape(-1, D + 2)
    keep = np.all(np.isfinite(y), axis=1)
    res = sobol.analyze(salib_problem(study), y[keep].ravel(), calc_second_order=False,
                        seed=study.seed if seed is None else seed)
    return {"S1": np.asarray(res["S1"]), "S1_conf": np.asarray(res["S1_conf"]), "ST": np.asarray(res["ST"]),
            "ST_conf": np.asarray(res["ST_conf"]), "blocks": int(keep.sum()), "blocks_total": len(y)}


SOBOL_CONF_LIMIT = 0.25
"""The widest 95 % half-interval [-] of a Sobol' index taken as resolved: to tell an input that
does not matter (index 0) from one that carries half the variance (0.5) the two intervals
must not overlap, so each half-width must be under 0.25."""


def sobol_warning(output: str, s: dict, names) -> str | None:
    """The warning for indices too few samples leave unresolved (a 95 % interval that misses
    [0, 1], where every index lies by definition, or a half-interval over
    :data:`SOBOL_CONF_LIMIT`), with their intervals; or None.

    Parameters
    ----------
    output : str
    s : dict
        From :func:`sobol_indices`.
    names : sequence of str
        The inputs, in the study's order.
    """
    bad = [f"{kind}({n}) = {s[kind][i]:.2f} +- {s[kind + '_conf'][i]:.2f}"
           for kind in ("S1", "ST") for i, n in enumerate(names)
           if s[kind][i] + s[kind + "_conf"][i] < 0.0 or s[kind][i] - s[kind + "_conf"][i] > 1.0
           or s[kind + "_conf"][i] > SOBOL_CONF_LIMIT]
    if not bad:
        return None
    return (f"{output}: the Sobol' indices from {s['blocks']} blocks are not resolved: {', '.join(bad)} (an index "
            f"lies in [0, 1]; a 95 % interval wider than +-{SOBOL_CONF_LIMIT:g} cannot tell 0 from 0.5): more samples")


def sobol_warnings(study: Study, out) -> list:
    """The :func:`sobol_warning` of each output :func:`study_figures` draws indices of.

    Parameters
    ----------
    study : Study
    out : path-like
        The study's store.
    """
    if study.sampling != "sobol":
        return []
    table = read_table(Path(out) / "table.csv")
    warnings = (sobol_warning(o, sobol_indices(study, table, o), study.input_names) for o in _sobol_picks(study, table))
    return [w for w in warnings if w]


def _sobol_picks(study: Study, table) -> list:
    """The outputs whose indices are drawn: the stability outputs first, finite ones only."""
    scalars = [o for o in study.outputs if o in SCALARS and o not in ("worst_t_double_s",)]
    # worst_t_double_s is inf for a stable design: its Sobol' indices are those of worst_re_per_s
    usable = [o for o in scalars if np.isfinite(table.loc[table.status == "ok", o]).all()]
    return [o for o in ("worst_re_per_s", "worst_V_kts", "stable_from_kts") if o in usable] or usable[:3]


def sobol_figure(study: Study, table, outputs, path) -> Path:
    """Bar charts of S1 and ST with their 95 % intervals, one panel per output.

    Parameters
    ----------
    study : Study
    table : pandas.DataFrame
    outputs : sequence of str
        Scalar outputs.
    path : path-like
    """
    outputs = list(outputs)
    fig, axes = plt.subplots(1, len(outputs), figsize=(4.2 * len(outputs), 3.8), squeeze=False)
    names = study.input_names
    x = np.arange(len(names))
    for ax, out in zip(axes[0], outputs):
        s = sobol_indices(study, table, out)
        ax.bar(x - 0.2, s["S1"], 0.4, yerr=s["S1_conf"], capsize=2, label="first order $S_1$")
        ax.bar(x + 0.2, s["ST"], 0.4, yerr=s["ST_conf"], capsize=2, label="total $S_T$")
        ax.set_xticks(x, names, rotation=35, ha="right", fontsize=8)
        ax.set_ylim(min(0.0, ax.get_ylim()[0]), max(1.0, ax.get_ylim()[1]))
        ax.axhline(0.0, color="k", lw=0.5)
        resolved = "" if sobol_warning(out, s, names) is None else "; NOT RESOLVED: too few samples"
        ax.set_title(f"{_LABEL.get(out, out)}\n{s['blocks']} of {s['blocks_total']} blocks trimmable{resolved}",
                     fontsize=9)
        ax.grid(axis="y", alpha=0.3)
    axes[0][0].set_ylabel("Sobol' index")
    axes[0][0].legend(fontsize=8)
    fig.suptitle(f"P.1127 ({study.dataset} data set), {study.name}: Sobol' indices, "
                 f"{study.transition} transition", fontsize=10)
    fig.tight_layout()
    return save_figure(fig, path, dpi=110)


def _series(study: Study):
    """derivative/axes (or 'max_re') -> [(V_kts, column)], for outputs asked at two or more speeds."""
    out = {}
    for name in study.outputs:
        k = parse_output(name)
        if k[0] == "derivative":
            out.setdefault((k[1], k[2]), []).append((k[3], name))
        elif k[0] == "root":
            out.setdefault(("max_re", "body_cg"), []).append((k[1], name))
    return {key: sorted(v) for key, v in out.items() if len(v) >= 2}


def band_table(study: Study, table):
    """The bands as numbers: per series and speed, the quantiles over the samples that
    reached it.

    Parameters
    ----------
    study : Study
    table : pandas.DataFrame

    Returns
    -------
    pandas.DataFrame
        ``quantity``, ``axes``, ``V_kts``, ``n``, ``min``, ``q05``, ``median``, ``q95``, ``max``.
    """
    import pandas as pd
    ok = table[table.status == "ok"]
    rows = []
    for (q, axes), cols in _series(study).items():
        for V, col in cols:
            v = ok[col].to_numpy(dtype=float)
            v = v[np.isfinite(v)]
            if len(v) == 0:
                continue
            rows.append({"quantity": q, "frame": axes, "V_kts": V, "n": len(v), "min": v.min(),
                         "q05": np.quantile(v, 0.05), "median": np.median(v), "q95": np.quantile(v, 0.95),
                         "max": v.max()})
    return pd.DataFrame(rows)


def table1_inside(study: Study, table):
    """Where Table I lies against the bands: per derivative and Table I speed, Hawker
    Siddeley's value and whether it is inside the samples' range and their 5-95 % band.

    Parameters
    ----------
    study : Study
    table : pandas.DataFrame
    """
    import pandas as pd

    t1 = load_table1()
    bands = band_table(study, table)
    rows = []
    for _, b in bands[bands["frame"] == "body_ac"].iterrows():
        col = "Mq_w" if b.quantity == "Mq" else f"{b.quantity}_b"
        hit = t1[np.isclose(t1.V_kts, b.V_kts)]
        if col not in t1 or hit.empty:
            continue
        hs = float(hit[col].iloc[0])
        rows.append({"quantity": b.quantity, "V_kts": b.V_kts, "HS": hs, "min": b["min"], "max": b["max"],
                     "q05": b.q05, "q95": b.q95, "in_range": b["min"] <= hs <= b["max"],
                     "in_90": b.q05 <= hs <= b.q95})
    return pd.DataFrame(rows)


def bands_figure(study: Study, table, path) -> Path:
    """The derivative and root bands along the transition, with Table I on the a.c. panels.

    Parameters
    ----------
    study : Study
    table : pandas.DataFrame
    path : path-like
    """
    bands = band_table(study, table)
    keys = list(_series(study))
    n = len(keys)
    cols = min(4, n)
    rows = int(np.ceil(n / cols))
    height = 2.9 * rows + 1.0  # the panels, and an inch for the title and the legend
    fig, axes = plt.subplots(rows, cols, figsize=(3.6 * cols, height), squeeze=False)
    t1 = load_table1()
    shown = False
    for ax, (q, axes_) in zip(axes.ravel(), keys):
        b = bands[(bands["quantity"] == q) & (bands["frame"] == axes_)]
        ax.fill_between(b.V_kts, b["min"], b["max"], color="C0", alpha=0.15, lw=0, label="range")
        ax.fill_between(b.V_kts, b.q05, b.q95, color="C0", alpha=0.35, lw=0, label="5-95 %")
        ax.plot(b.V_kts, b["median"], color="C0", lw=1.2, label="median")
        if axes_ == "body_ac" and q != "max_re":
            col = "Mq_w" if q == "Mq" else f"{q}_b"
            if col in t1:
                ax.plot(t1.V_kts, t1[col], "ks", ms=4, label="Hawker Siddeley (Table I)")
                shown = True
        unit = "1/s" if q == "max_re" else UNITS[q]
        title = "largest real root, about the CG" if q == "max_re" else \
            f"{q}, {'a.c.' if axes_ == 'body_ac' else 'CG'}"
        ax.set_title(f"{title} ({unit})", fontsize=9)
        ax.axhline(0.0, color="k", lw=0.4)
        ax.grid(alpha=0.3)
        ax.set_xlabel("Airspeed V (kt)", fontsize=8)
        ax.tick_params(labelsize=7)
    for ax in axes.ravel()[n:]:
        ax.axis("off")
    handles, labels = axes.ravel()[0].get_legend_handles_labels()
    if shown and "Hawker Siddeley (Table I)" not in labels:
        for ax in axes.ravel():
            h, lab = ax.get_legend_handles_labels()
            if "Hawker Siddeley (Table I)" in lab:
                handles, labels = h, lab
                break
    ok = int((table.status == "ok").sum())
    fig.suptitle(f"P.1127 ({study.dataset} data set), {study.name}:\n{ok} samples along the {study.transition} "
                 f"accelerating transition (body axes)", fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, 1 - 1.0 / height))
    fig.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, 1 - 0.55 / height), ncol=4,
               fontsize=8, frameon=False)
    return save_figure(fig, path, dpi=110)


def map_figure(study: Study, map_table, path, nominal: dict | None = None) -> Path:
    """The design map: ``study.map.output`` over ``study.map.x`` and ``study.map.y``.

    Parameters
    ----------
    study : Study
    map_table : pandas.DataFrame
        ``map.csv``.
    path : path-like
    nominal : dict, optional
        The data set's input values, marked on the map.
    """
    m = study.map
    t = map_table.sort_values([m.x, m.y])
    xs, ys = np.unique(t[m.x]), np.unique(t[m.y])
    Z = t[m.output].to_numpy(dtype=float).reshape(len(xs), len(ys)).T
    fig, ax = plt.subplots(figsize=(6.0, 4.6))
    pc = ax.pcolormesh(xs, ys, Z, shading="nearest", cmap="viridis")
    cs = ax.contour(xs, ys, Z, colors="w", linewidths=0.7)
    ax.clabel(cs, fontsize=7, fmt="%.2g")
    fig.colorbar(pc, ax=ax, label=f"{_LABEL.get(m.output, m.output)}")
    if nominal:
        ax.plot(nominal[m.x], nominal[m.y], "r*", ms=12, label="the data set's values")
        ax.legend(fontsize=8, loc="upper right")
    bad = t[t.status != "ok"]
    if len(bad):
        ax.plot(bad[m.x], bad[m.y], "rx", ms=6, label="untrimmable")
    ax.set_xlabel(f"{m.x} ({BY_NAME[m.x].unit})")
    ax.set_ylabel(f"{m.y} ({BY_NAME[m.y].unit})")
    others = [n for n in study.input_names if n not in (m.x, m.y)]
    ax.set_title(f"P.1127 ({study.dataset} data set), {study.name}, {study.transition} transition\n"
                 f"others at the data set's values: {', '.join(others)}", fontsize=8)
    fig.tight_layout()
    return save_figure(fig, path, dpi=110)


def _nominal(study: Study) -> dict:
    return nominal_values(aircraft_data(load_fdm(dataset=study.dataset)))


def study_figures(study: Study, out, fig_dir, prefix: str = "") -> list:
    """Every figure the study's results allow.

    Parameters
    ----------
    study : Study
    out : path-like
        The study's store (``table.csv``, ``map.csv``).
    fig_dir : path-like
    prefix : str
        Put before each file name.

    Returns
    -------
    list of Path
    """
    out, fig_dir = Path(out), Path(fig_dir)
    table = read_table(out / "table.csv")
    paths = []
    if study.sampling == "sobol":
        picks = _sobol_picks(study, table)
        if picks:
            paths.append(sobol_figure(study, table, picks, fig_dir / f"{prefix}sobol.png"))
    if _series(study):
        paths.append(bands_figure(study, table, fig_dir / f"{prefix}bands.png"))
    if study.map is not None and (out / "map.csv").exists():
        paths.append(map_figure(study, read_table(out / "map.csv"), fig_dir / f"{prefix}map.png", _nominal(study)))
    return paths

