"""docs/reconstruction.md, formatted: the reconstructed data set, how well it meets the
thesis, what the targets pin, and the held-out comparison.

Every number of the page is computed by
:func:`pyanalysis.comparison.reconstruction.reconstruction_results` from the stored fits
(:mod:`pyanalysis.identification.stored`, written by ``python scripts/reconstruct.py``) and
the model; this module writes the page, its README block and the cost-slice figure.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from ..comparison.reconstruction import NEAR_BOUND, TABLE1_COMPARED
from ..identification.parameters import PARAMETERS
from ..identification.targets import TARGETS
from .plots import save_figure

__all__ = ["page", "readme_block", "slices_figure"]


def _fmt(v, digits=4):
    return "n/a" if not np.isfinite(v) else f"{v:.{digits}g}"


def slices_figure(sl: dict, x, x_ind, path: Path, profiles: dict | None = None) -> Path:
    """The cost across each parameter's bounds: the others held at the optimum (slices) and,
    if given, the others re-optimized (profiles) (a PNG).

    Parameters
    ----------
    sl : dict
        name -> (values, costs): :func:`pyanalysis.comparison.reconstruction.cost_slices_at`.
    x, x_ind : array_like
        The optimum and the independent values, all parameters in their units.
    path : Path
    profiles : dict, optional
        name -> (values, costs), as stored by the reconstruct command.
    """
    n = len(sl)
    cols = 4
    rows = -(-n // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(3.2 * cols, 2.6 * rows), squeeze=False)
    names = [p.name for p in PARAMETERS]
    for ax, (name, (values, costs)) in zip(axes.flat, sl.items()):
        p = PARAMETERS[names.index(name)]
        ax.semilogy(values, costs, "o--", ms=3, lw=0.8, color="0.5", label="slice (others held)")
        if profiles and name in profiles:
            ax.semilogy(*profiles[name], "o-", ms=3, color="C0", label="profile (others re-optimized)")
        ax.axvline(x[names.index(name)], color="C3", lw=0.8, label="optimum")
        ax.axvline(x_ind[names.index(name)], color="0.5", lw=0.8, ls="--",
                   label="independent")
        ax.set_title(name, fontsize="small")
        ax.set_xlabel(p.unit, fontsize="x-small")
        ax.tick_params(labelsize="x-small")
        ax.grid(True, alpha=0.3)
    for ax in list(axes.flat)[n:]:
        ax.set_visible(False)
    axes.flat[0].legend(fontsize="x-small")
    axes.flat[0].set_ylabel("cost (tolerance units)", fontsize="x-small")
    fig.suptitle("Reconstruction: cost across each parameter's bounds, the others held at the optimum "
                 "(slices) or re-optimized (profiles)", fontsize="small")
    fig.subplots_adjust(left=0.07, right=0.98, bottom=0.12, top=0.86, wspace=0.35, hspace=0.6)
    return save_figure(fig, path, dpi=100)


def readme_block(stored: dict, text: str) -> str:
    """The README's summary of the held-out comparison (between its reconstruction markers).

    Parameters
    ----------
    stored : dict
        :func:`pyanalysis.identification.stored.load_fit` of the derived-form reconstruction.
    text : str
        :func:`page` made from the same fit.
    """
    held = text.split("## Held out: Hawker Siddeley's Table I")[1]
    rms = held.split("RMS relative error, independent -> reconstructed: ")[1].split("\n(M_q")[0]
    non = held.split("## Held out: the nonaccelerating transition (Appendix C port)\n\n")[1].split("\n\n## ")[0]
    main = stored["readings"]["fortran"]
    compare = text.split("## The three data sets side by side\n\n")[1].split("\n\n## ")[0]
    return (f"Cost against the thesis's accelerating-transition results: {main['independent_cost']:.4g} "
            f"(independent) -> {main['cost']:.4g} (reconstructed). Held out, Table I (closed form, RMS "
            f"relative error, independent -> reconstructed): {rms.strip()}. Held out, the nonaccelerating "
            f"transition:\n\n{non.strip()}\n\nRefitted through the Fortran form (the data set "
            f"`reconstructed-fortran`), and every data set in both forms:\n\n{compare.strip()}")


def _fit_text(d, stored: dict, ev: dict, form: str, h: str) -> tuple:
    """The report of one stored fit (``ev``: :func:`pyanalysis.comparison.reconstruction.fit_evaluation`):
    (its intro settings text, its sections), headings at level ``h``."""
    readings = stored["readings"]
    main = readings["fortran"]
    x_rec, x_ind, ident = ev["x_rec"], ev["x_ind"], ev["ident"]
    q_ind, q_rec, r_ind, r_rec = ev["q_ind"], ev["q_rec"], ev["r_ind"], ev["r_rec"]

    t_rows = ["| target (thesis line) | thesis | tolerance | independent | reconstructed | residual (tolerances) |",
              "|---|---|---|---|---|---|"]
    for t, qi, qr, rr in zip(TARGETS, q_ind, q_rec, r_rec):
        flag = "" if abs(rr) <= 1.0 else " **not met**"
        t_rows.append(f"| {t.name} ({t.line}) | {t.value:g} {t.unit} | {t.tolerance:g} | {_fmt(qi)} | {_fmt(qr)} | "
                      f"{rr:+.1f}{flag} |")

    labels = [f"seed {s}" if not isinstance(s, str) else s for s in main["seeds"]]
    p_rows = ["| parameter | bounds | independent | reconstructed | 1-sigma | pinned | optima (" + ", ".join(labels)
              + ") |", "|---|---|---|---|---|---|---|"]
    names = [p.name for p in PARAMETERS]
    for k, p in enumerate(PARAMETERS):
        at_bound = (abs(x_rec[k] - p.lower) < NEAR_BOUND * (p.upper - p.lower) or
                    abs(x_rec[k] - p.upper) < NEAR_BOUND * (p.upper - p.lower))
        seeds = ", ".join(_fmt(o[k]) for o in main["optima"])
        p_rows.append(f"| {p.name} [{p.unit}] | {p.lower:g} to {p.upper:g} | {_fmt(x_ind[k])} | {_fmt(x_rec[k])}"
                      f"{' (at a bound)' if at_bound else ''} | {_fmt(ident['sigma'][k], 2)} | "
                      f"{'yes' if ident['pinned'][k] else '**no**'} | {seeds} |")
    b_rows = [f"- **{p.name}**: {p.bounds_source}." for p in PARAMETERS]

    corr = ident["correlation"]
    strong = [(names[i], names[j], corr[i, j]) for i in range(len(names)) for j in range(i + 1, len(names))
              if np.isfinite(corr[i, j]) and abs(corr[i, j]) > 0.8]
    strong_txt = "; ".join(f"{a} and {b} {c:+.2f}" for a, b, c in strong) or "none above 0.8"
    sv = ", ".join(f"{v:.3g}" for v in ident["singular_values"])

    # The other reading of the end (E31)
    other = readings.get("nozzles_zero")
    other_txt = ""
    if other is not None:
        rz = ev["rz"]
        other_txt = ("| parameter | reconstructed, end at the Fortran's last point | reconstructed, end at 0 deg |\n"
                     "|---|---|---|\n" + "\n".join(
                         f"| {p.name} | {_fmt(x_rec[k])} | {_fmt(other['x'][k])} |" for k, p in enumerate(PARAMETERS))
                     + f"\n\nCost {main['cost']:.4g} (Fortran reading) and {other['cost']:.4g} (0 deg reading); "
                       f"targets not met under the 0 deg reading: "
                     + (", ".join(t.name for t, r in zip(TARGETS, rz) if abs(r) > 1.0) or "none") + ".")

    # Held out: Table I, closed form at its rows
    t1, cf_ind, cf_rec = ev["t1"], ev["cf_ind"], ev["cf_rec"]
    h_rows = ["| V kt | " + " | ".join(f"{k} HS / ind. / rec." for k in ("Xu", "Zw", "Mq", "Mu", "Mw")) + " |",
              "|---" * 6 + "|"]
    for i, r in t1.iterrows():
        cells = []
        for k, col in (("Xu", "Xu_b"), ("Zw", "Zw_b"), ("Mq", "Mq_w"), ("Mu", "Mu_b"), ("Mw", "Mw_b")):
            cells.append(f"{r[col]:.3g} / {cf_ind[f'{k}_b'].iloc[i]:.3g} / {cf_rec[f'{k}_b'].iloc[i]:.3g}")
        h_rows.append(f"| {r.V_kts:.0f} | " + " | ".join(cells) + " |")

    summary = ", ".join(f"{k} {ev['rms_ind'][k]:.0%} -> {ev['rms_rec'][k]:.0%}" for k, _ in TABLE1_COMPARED)
    non_ind, non_rec, thesis_non = ev["non_ind"], ev["non_rec"], ev["thesis_non"]
    n_rows = ["| where | thesis (Sec. VI) | independent | reconstructed |", "|---|---|---|---|"]
    n_rows += [f"| {a} | {thesis_non[a]} | {non_ind[a]} | {non_rec[a]} |" for a in thesis_non]

    not_met = [t.name for t, r in zip(TARGETS, r_rec) if abs(r) > 1.0]
    conflicts = ev["conflicts"]
    met_ind, met_rec = int(np.sum(np.abs(r_ind) <= 1.0)), int(np.sum(np.abs(r_rec) <= 1.0))

    def top(r, n=3):
        share = r**2 / float(r @ r)
        return ", ".join(f"{TARGETS[i].name} ({share[i]:.0%})" for i in np.argsort(-share)[:n])

    top_ind, top_rec = top(r_ind), top(r_rec)
    opposed = ev["opposed"]
    o_rows = [f"- **{name}** against {', '.join(others) or 'no single target'}." for name, others in opposed.items()]
    c_rows = [f"- **{name}** at its {side} bound, pulled past it by: {', '.join(ts) or 'none'}."
              for name, (side, ts) in conflicts.items()]
    prof = stored["settings"].get("profiles") or {}
    lower = [(name, vals[int(np.argmin(costs))], min(costs)) for name, (vals, costs) in prof.items()
             if min(costs) < main["cost"] * (1 - 1e-6)]
    prof_txt = ("The profiles stay at or above the optimum's cost: no lower cost was found along them."
                if not lower else
                "The profiles find lower costs than the stored optimum's " + f"{main['cost']:.4g}: "
                + "; ".join(f"{c:.4g} at {name} = {v:.4g}" for name, v, c in lower)
                + ". The global search stopped short of the best set (its seeds end apart as well): the "
                "reconstruction is an improvement on the independent set, not yet a converged optimum.")
    po = stored["settings"].get("pinned_only")
    po_txt = "" if po is None else (
        f"Refitted with only the individually pinned parameters free ({', '.join(po['free'])}), the others at "
        f"their independent values, the cost is {po['cost']:.4g} against {main['cost']:.4g}: the parameters "
        "the local analysis does not pin one by one carry information jointly (their correlations above), "
        "so the reconstructed data set keeps them at the optimum, flagged.")
    settings = stored["settings"]
    slices = "figures/reconstruction_slices.png" if form == "derived" else "figures/reconstruction_fortran_slices.png"
    search = (f"differential evolution from seeds {settings['seeds']} (population {settings['popsize']} x "
              f"{len(PARAMETERS)}, {settings['maxiter']} generations)")
    return search, f"""{h} The targets

Cost (half the sum of squared residuals): independent {0.5 * float(r_ind @ r_ind):.4g},
reconstructed {main['cost']:.4g}.

{chr(10).join(t_rows)}

Met within their tolerance: {met_ind} of {len(TARGETS)} by the independent set, {met_rec} by the
reconstructed one. The largest terms of the independent set's cost:
{top_ind}; of the reconstructed set's: {top_rec}.

Not met within their tolerance together: {", ".join(not_met) or "none"}.

{h} The parameters

{chr(10).join(p_rows)}

Bounds:

{chr(10).join(b_rows)}

{h} What the targets pin

Singular values of the weighted Jacobian (residuals in tolerances per unit of
each parameter's bounds): {sv}. Correlations beyond 0.8: {strong_txt}. A
parameter is flagged not pinned when its marginal 1-sigma (from (J^T J)^-1, the
residuals in tolerances) exceeds a quarter of its bounds' width: the targets
then trade it against the parameters it is correlated with, and do not fix it on
their own. At a bound the local Jacobian is one-sided, so the figure matters
more there: the cost across each parameter's bounds, with the others held at
the optimum (slices, grey) and re-optimized by a local least-squares polish at
each point (profiles, blue). Where a profile has cliffs (the weight's: the 30 kt
root jumps as a 1 s sample crosses 30 kt) the local 1-sigma measures the cliff,
not an uncertainty.

![cost slices]({slices})

{prof_txt}

{po_txt}

{h} Targets that conflict with the bounds

The optimum sits on these bounds; the targets that would be met better past
them (the strongest first) say where the thesis's aircraft, or the thesis's
model of it, differs from what the bounds allow:

{chr(10).join(c_rows) or "None: the optimum is inside every bound."}

{h} Why the targets not met cannot be met together

At the optimum the targets' pulls on the parameters balance. For each target
missed by more than its tolerance, the targets that pull the parameters most
against it (the residuals' gradients pointing most opposite) are:

{chr(10).join(o_rows) or "Every target is met."}

{h} The other reading of the end of the transition (E31)

{other_txt}

{h} Held out: Hawker Siddeley's Table I

The closed form at each Table I row (body axes at the wing-body a.c.; the
nozzle angle of the Appendix B port at that speed), Hawker Siddeley / independent
/ reconstructed. RMS relative error, independent -> reconstructed: {summary}
(M_q over 75-200 kt; 50 kt's -0.96 is an OCR error. M_w over every row: its
150 kt entry, -0.0007, is near zero, and the reconstruction has its sign
reversed there, which weighs heavily in a relative error).

{chr(10).join(h_rows)}

{h} Held out: the nonaccelerating transition (Appendix C port)

{chr(10).join(n_rows)}
"""


def _compare(recs) -> str:
    """Markdown of :func:`pyanalysis.comparison.reconstruction.compare_records`, with which
    (data set, form) does best at each."""
    rows = ["| data set | form | cost | targets met | Table I RMS rel. error: " +
            ", ".join(k for k, _ in TABLE1_COMPARED) + " | nonaccelerating 90-125 kt (thesis 1.5 s at 125 kt) | "
            "nonaccelerating stable from (thesis 160 kt) |", "|---|---|---|---|---|---|---|"]
    for r in recs:
        rows.append(f"| {r['dataset']} | {r['form']} | {r['cost']:.4g} | {r['met']} of {len(TARGETS)} | "
                    + ", ".join(f"{v:.0%}" for v in r["table1"].values())
                    + f" | {r['non']['nonaccelerating, 90-125 kt']} | {r['non']['nonaccelerating, stable from']} |")

    def who(r):
        return f"{r['dataset']} in the {r['form']} form"

    best = min(recs, key=lambda r: r["cost"])
    t1_best = {k: min(recs, key=lambda r: r["table1"][k]) for k, _ in TABLE1_COMPARED}
    non_best = min(recs, key=lambda r: abs(r["non_t2"] - 1.5))
    verdict = (f"As measured: the thesis's accelerating transition (the fit's targets) is reproduced best by "
               f"{who(best)} (cost {best['cost']:.4g}, {best['met']} of {len(TARGETS)} targets). Held out, "
               "Table I is reproduced best, derivative by derivative, by "
               + "; ".join(f"{k}: {who(r)} ({r['table1'][k]:.0%})" for k, r in t1_best.items())
               + ". Held out, the nonaccelerating transition's 90-125 kt instability comes closest to the thesis's "
               f"1.5 s with {who(non_best)} ({non_best['non']['nonaccelerating, 90-125 kt']}).")
    return ("The fit's cost and targets (the accelerating transition's results, the fit's only input) and the "
            "held-out comparisons, for each data set evaluated in each form. A data set fitted through one "
            "form is scored in both: the other row shows what the form alone does to it.\n\n"
            + "\n".join(rows) + "\n\n" + verdict)


def page(d, r: dict) -> str:
    """docs/reconstruction.md from the stored fits, evaluated.

    Parameters
    ----------
    d : AircraftData
        The independent data set.
    r : dict
        :func:`pyanalysis.comparison.reconstruction.reconstruction_results`.
    """
    search, derived = _fit_text(d, r["stored"], r["derived"], "derived", "##")
    _, fortran = _fit_text(d, r["stored_fortran"], r["fortran"], "fortran", "###")
    compare = _compare(r["records"])
    return f"""# Reconstruction of the lost data card

*Generated by `python scripts/reconstruct.py` from the stored fits
(`pyanalysis/identification/data/reconstructed.json`, `reconstructed-fortran.json`); do not edit by hand.*

The thesis's Fig. 2 and its Fortran data cards are lost; the model's missing
inputs were first estimated one at a time (`docs/data-provenance.md`, the
**independent** data set). Here they are identified as an inverse problem from
the thesis's own reported results of the accelerating transition (Sec. III and
VI), through the port of its Appendix B program (1 s Euler steps, as the
thesis): `pyanalysis.identification`. Each residual is the port's quantity less
the thesis's number, over a tolerance that reflects how the thesis states it
(half a unit of the last printed digit; one unit for "about"). The search:
{search}, each optimum polished by bounded least
squares; where a cost profile then finds a lower cost, a refinement polishes all
parameters from that point (the optima marked "refined": the best comes from
one, not from the global search). "The completion of the transition" is read as the Fortran's last
printed point (nozzles at 7 deg, 22 s; `docs/errata.md` E31); the other reading
is reported below.

**Held out**, never read by the fit (`tests/test_identification_fit.py` checks it):
Hawker Siddeley's Table I and the nonaccelerating transition (Appendix C).

{derived}
## Refitted in the Fortran form: the data set `reconstructed-fortran`

The same fit, with the same targets, bounds, seeds and rules, through the
closed form as the thesis's Appendix B program computed it (`--form fortran`;
`pyanalysis.thesis.forms`, `docs/errata.md`: the height terms E24 above all)
instead of the derived form. Stored in
`pyanalysis/identification/data/reconstructed-fortran.json`, selectable as the
data set `reconstructed-fortran`. Its held-out comparisons are in the Fortran
form too: the form it was fitted through.

{fortran}
## The three data sets side by side

{compare}

## As a JSBSim data set

`scripts/reconstruct.py` also writes the aircraft `P1127-reconstructed`
(`aircraft/P1127-reconstructed/`, generated from the independent aircraft file
with these numbers; the aerodynamics are the independent file's, loaded by
reference) and `scripts/accel_transition_reconstructed.xml`. Select it with
`load_fdm(dataset="reconstructed")` or `--dataset reconstructed`; the
Fortran-form refit likewise as `P1127-reconstructed-fortran`,
`scripts/accel_transition_reconstructed_fortran.xml`, `dataset="reconstructed-fortran"`. The
comparisons above are the thesis's programs' (the closed form and the ports);
the flown transitions of both data sets are the scripts' outputs.
"""
