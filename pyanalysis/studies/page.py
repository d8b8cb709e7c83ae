"""``docs/studies.md``: the two example studies, their figures and what they say.

:func:`write_page` runs (or resumes) ``study_files/thesis_recommendation.toml`` and
``study_files/estimated_inputs_uncertainty.toml`` into ``out/studies/``, draws their
figures into ``docs/figures/`` and writes the page. Every number on the page
is read from the studies' tables; the paragraph on the thesis's
recommendation states claims that :func:`_claims` checks against those
numbers, and the page says so if a claim no longer holds.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from ..model import aircraft_data, load_fdm
from ..thesis.hawker_siddeley import load_table1
from ..thesis.transition_programs import accelerating
from .figures import sobol_indices, sobol_warning, study_figures, table1_inside
from .inputs import BY_NAME, nominal_values
from .runner import read_table, run_study
from .spec import load_study

__all__ = ["write_page", "EXAMPLES"]

EXAMPLES = ("thesis_recommendation", "estimated_inputs_uncertainty")
"""The example studies of ``study_files/``, in the page's order."""

_SOBOL_OUTPUTS = {"worst_re_per_s": "largest real root (worst instability)", "stable_from_kts": "stable-from speed",
                  "worst_V_kts": "speed of the worst instability"}


def _g(x, d=3):
    return f"{x:.{d}g}"


def _inputs_table(study) -> str:
    lines = ["| input | unit | range | what |", "|---|---|---|---|"]
    for i in study.inputs:
        rng = (f"normal, mean {_g(i.mean)}, sd {_g(i.sd)}" if i.distribution == "normal"
               else f"{_g(i.lower, 4)} to {_g(i.upper, 4)}")
        lines.append(f"| `{i.name}` | {BY_NAME[i.name].unit} | {rng} | {BY_NAME[i.name].description} |")
    return "\n".join(lines)


def _sobol_table(study, table) -> tuple[str, dict]:
    res = {o: sobol_indices(study, table, o) for o in _SOBOL_OUTPUTS if o in study.outputs}
    head = "| input | " + " | ".join(f"{_SOBOL_OUTPUTS[o]}: S1 / ST" for o in res) + " |"
    lines = [head, "|---" * (1 + len(res)) + "|"]
    for k, name in enumerate(study.input_names):
        cells = [f"{r['S1'][k]:.2f} ± {r['S1_conf'][k]:.2f} / {r['ST'][k]:.2f} ± {r['ST_conf'][k]:.2f}"
                 for r in res.values()]
        lines.append(f"| `{name}` | " + " | ".join(cells) + " |")
    warnings = [w for w in (sobol_warning(o, r, study.input_names) for o, r in res.items()) if w]
    lines += [""] + [f"**Warning**: {w}." for w in warnings] if warnings else []
    return "\n".join(lines), res


def _map_numbers(study, m) -> dict:
    nom = nominal_values(aircraft_data(load_fdm(dataset=study.dataset)))
    mp = study.map
    ok = m[m.status == "ok"]
    xs, ys = np.unique(m[mp.x]), np.unique(m[mp.y])
    nx = xs[np.argmin(abs(xs - nom[mp.x]))]
    ny = ys[np.argmin(abs(ys - nom[mp.y]))]
    along_x = ok[np.isclose(ok[mp.y], ny)][mp.output]
    along_y = ok[np.isclose(ok[mp.x], nx)][mp.output]
    best, worst = ok.loc[ok[mp.output].idxmax()], ok.loc[ok[mp.output].idxmin()]
    at_nom = ok[np.isclose(ok[mp.x], nx) & np.isclose(ok[mp.y], ny)][mp.output]
    return {"nx": nx, "ny": ny, "nominal": float(at_nom.iloc[0]) if len(at_nom) else float("nan"),
            "along_x": (along_x.min(), along_x.max()), "along_y": (along_y.min(), along_y.max()),
            "best": best, "worst": worst, "failed": int((m.status != "ok").sum()), "n": len(m)}


def _quartile_medians(ok, column, output="worst_t_double_s") -> list:
    import pandas as pd
    return ok.groupby(pd.qcut(ok[column], 4), observed=True)[output].median().tolist()


def _claims(ok, failed, sob: dict, mapn: dict, unc_ok) -> list:
    """The paragraph's claims, each (holds, text), from the two studies' numbers."""
    names = sob["worst_re_per_s"]["names"]
    st_re = dict(zip(names, sob["worst_re_per_s"]["ST"]))
    st_sf = dict(zip(names, sob["stable_from_kts"]["ST"]))
    top2_sf = sorted(st_sf, key=st_sf.get, reverse=True)[:2]
    span_x = mapn["along_x"][1] - mapn["along_x"][0]
    span_y = mapn["along_y"][1] - mapn["along_y"][0]
    q_zi, q_xi, q_off = (_quartile_medians(ok, c) for c in ("intake_z_in", "intake_x_in", "engine_x_offset_in"))
    w_design = ok.worst_t_double_s.max() - ok.worst_t_double_s.min()
    w_unc = unc_ok.worst_t_double_s.max() - unc_ok.worst_t_double_s.min()
    return [
        (ok.worst_V_kts.max() < 60.0, "every design's worst instability lies below 60 kt"),
        (st_re["cg_mac"] < 0.05, "S_T(cg_mac) < 0.05 for the largest real root"),
        (max(st_re, key=st_re.get) == "engine_x_offset_in", "engine_x_offset_in has the largest S_T for the "
                                                             "largest real root"),
        (sorted(st_re, key=st_re.get)[-2] == "intake_z_in", "intake_z_in has the second largest"),
        (set(top2_sf) == {"cg_mac", "intake_x_in"}, "cg_mac and intake_x_in have the two largest S_T for the "
                                                    "stable-from speed"),
        (all(np.diff(q_zi) > 0) and all(np.diff(q_xi) > 0), "the median worst time to double grows from each "
                                                            "quartile of intake_z_in and of intake_x_in to the next"),
        (0 < int(np.argmax(q_off)) < 3 and q_off[3] < q_off[0],
         "the median worst time to double over engine_x_offset_in is longest in a middle quartile, and shorter "
         "in the aft quartile than in the forward one"),
        (failed.engine_x_offset_in.median() > 0 and failed.engine_z_in.median() > 0,
         "the untrimmable designs' median engine offset and height are both positive (aft, high)"),
        (span_y > 5 * span_x, "on the map, the intake station moves the worst time to double more than five times "
                              "as much as the CG"),
        (0.5 < w_unc / w_design < 2.0, "the estimated inputs spread the worst time to double over a range between "
                                       "half and twice the design inputs' range"),
    ]


def _recommendation(study, out: Path, fig: Path, rel) -> list:
    table = read_table(out / "table.csv")
    m = read_table(out / "map.csv")
    sob_md, sob = _sobol_table(study, table)
    for r in sob.values():
        r["names"] = study.input_names
    mapn = _map_numbers(study, m)
    ok = table[table.status == "ok"]
    t2 = ok.worst_t_double_s
    fails = int((table.status != "ok").sum())
    mp = study.map
    unc = read_table(out.parent / EXAMPLES[1] / "table.csv")
    claims = _claims(ok, table[table.status != "ok"], sob, mapn, unc[unc.status == "ok"])
    blk = sob["worst_re_per_s"]
    b, w = mapn["best"], mapn["worst"]
    lines = [
        "## The thesis's recommendation: intake, CG and engine position",
        "",
        f"`study_files/{study.name}.toml`: the accelerating transition of Appendix B (the thesis's program, "
        f"ported; {study.dataset} data set), Saltelli's design for Sobol' indices with N = {study.samples} "
        f"(N (D + 2) = {len(table)} transitions), seed {study.seed}, and an {mp.points} x {mp.points} design map "
        f"over `{mp.x}` and `{mp.y}`. The nozzles follow the CG and the intake by the hover moment balance (the "
        f"design keeps a hover the puffers need not hold); `engine_x_offset_in` moves them off it.",
        "",
        _inputs_table(study),
        "",
        f"{fails} of {len(table)} transitions ({fails / len(table):.1%}) cannot be trimmed in pitch somewhere "
        f"along the way (the stick at a stop); they are stored as failed, and the Sobol' indices are those of the "
        f"{blk['blocks']} of {blk['blocks_total']} Saltelli blocks without one. Over the trimmable ones the worst "
        f"time to double amplitude runs from {t2.min():.2f} s to {t2.max():.2f} s (median {t2.median():.2f} s), "
        f"at {ok.worst_V_kts.min():.0f}-{ok.worst_V_kts.max():.0f} kt (median {ok.worst_V_kts.median():.0f} kt); "
        f"every root is stable from {ok.stable_from_kts.min():.0f}-{ok.stable_from_kts.max():.0f} kt "
        f"(median {ok.stable_from_kts.median():.0f} kt).",
        "",
        "Sobol' indices (first order S1 and total ST, with SALib's bootstrap 95 % half-widths):",
        "",
        sob_md,
        "",
        f"![Sobol' indices]({rel}/{study.name}_sobol.png)",
        "",
        f"The design map: the worst time to double over `{mp.x}` and `{mp.y}`, the other inputs at the data "
        f"set's values ({mapn['failed']} of {mapn['n']} cells untrimmable). At the data set's point "
        f"({mp.x} = {mapn['nx']:.3g}, {mp.y} = {mapn['ny']:.3g}) it is {mapn['nominal']:.2f} s; over the CG "
        f"range at that intake station it runs {mapn['along_x'][0]:.2f}-{mapn['along_x'][1]:.2f} s, over the "
        f"intake range at that CG {mapn['along_y'][0]:.2f}-{mapn['along_y'][1]:.2f} s. The least unstable cell "
        f"is {b[mp.x]:.3g}, {b[mp.y]:.3g} ({b[mp.output]:.2f} s, at {b.worst_V_kts:.0f} kt), the most unstable "
        f"{w[mp.x]:.3g}, {w[mp.y]:.3g} ({w[mp.output]:.2f} s, at {w.worst_V_kts:.0f} kt).",
        "",
        f"![Design map]({rel}/{study.name}_map.png)",
        "",
        "### What this says about the recommendation",
        "",
        _PARAGRAPH.format(vlo=ok.worst_V_kts.min(), vhi=ok.worst_V_kts.max(), vmed=ok.worst_V_kts.median(),
                          cg_span=mapn["along_x"][1] - mapn["along_x"][0],
                          intake_span=mapn["along_y"][1] - mapn["along_y"][0]),
        "",
        "The derivatives about the CG over the same designs (no Table I here: it is about the a.c.):",
        "",
        f"![Design bands]({rel}/{study.name}_bands.png)",
        "",
    ]
    broken = [text for ok_, text in claims if not ok_]
    lines += ["Checked against the numbers above when this page was generated: " +
              ("every claim holds (" + "; ".join(t for _, t in claims) + ")." if not broken else
               "**these claims of the paragraph no longer hold: " + "; ".join(broken) + ".**"), ""]
    return lines


_PARAGRAPH = (
    "On the thesis's own program and this model's data, the intake and the engine position change the "
    "transition's worst instability strongly, and the CG hardly at all. Every design's worst instability lies "
    "at low speed ({vlo:.0f}-{vhi:.0f} kt here, median {vmed:.0f} kt), about the 30 kt below which, in Sec. VI, "
    "\"the airfoils are ineffective\": there the jets' and the intake's forces dominate, so the inputs that "
    "move where those forces act move it. The engine's fore-and-aft position has the largest total index, and the "
    "hover-balanced position is the best of its range: offsetting the nozzle pair either way, aft most of all, "
    "shortens the time to double, and the untrimmable designs are mostly those with the engine aft and high. "
    "The intake height comes next: raising the intake lengthens the time to double, as moving it aft does (the "
    "map's light band). The engine height acts mostly through interactions (first-order index near zero, total "
    "about a quarter). The CG, moved with the nozzles re-placed so that the hover stays balanced, hardly changes "
    "the worst instability (the map's CG row spans {cg_span:.2f} s against the intake column's "
    "{intake_span:.2f} s); it matters instead, with the intake station, for where the transition turns stable, "
    "through the moment-reference shift of M_w once the wing lifts (tests/test_studies_runner.py checks that M_w about "
    "the CG moves by -(m/I_yy) Z_w dx). Moving the CG without moving the engine is another design, one the "
    "puffers must hold in the hover (a study with nozzles = \"fixed\"). The speed of the worst instability "
    "jumps between roots at different speeds, so its indices (S_T above 1 is the estimator's sign of such a "
    "jump) say only that the engine offset decides which root is worst. And the estimated inputs (the second "
    "study) spread the worst time to double about as widely as the design inputs do: until the lost data card "
    "is known, a ranking of designs from this model is a ranking of directions, not of margins."
)


def _alpha_below_table1(study):
    """Table I's angle of attack less the port's on the data set's transition, at Table I's speeds [deg]."""
    pts = accelerating(aircraft_data(load_fdm(dataset=study.dataset)))
    t1 = load_table1()
    return (t1.alpha_deg - np.interp(t1.V_kts, [p.V_kts for p in pts], [p.alpha_deg for p in pts])).to_numpy()


def _uncertainty(study, out: Path, rel) -> list:
    table = read_table(out / "table.csv")
    ok = table[table.status == "ok"]
    ins = table1_inside(study, table)
    da = _alpha_below_table1(study)
    lines = [
        "## The estimated inputs' uncertainty, with Table I",
        "",
        f"`study_files/{study.name}.toml`: the eight estimated inputs of docs/data-provenance.md, each uniform over "
        f"the bounds `pyanalysis.identification.parameters` cites (the reconstructed data set stores no "
        f"intervals: six of its eight values sit on a bound), a Latin hypercube of {len(table)} samples (seed "
        f"{study.seed}), the accelerating transition of Appendix B on each.",
        "",
        _inputs_table(study),
        "",
        f"{int((table.status != 'ok').sum())} samples failed. The worst time to double runs from "
        f"{ok.worst_t_double_s.min():.2f} s to {ok.worst_t_double_s.max():.2f} s (median "
        f"{ok.worst_t_double_s.median():.2f} s); stable from {ok.stable_from_kts.min():.0f}-"
        f"{ok.stable_from_kts.max():.0f} kt (median {ok.stable_from_kts.median():.0f} kt); the transition ends at "
        f"{ok.end_V_kts.min():.0f}-{ok.end_V_kts.max():.0f} kt.",
        "",
        f"![Derivative and root bands with Table I]({rel}/{study.name}_bands.png)",
        "",
        "The bands are the derivatives along each sample's own transition (body axes about the wing-body a.c., "
        f"at that transition's angle of attack: on the data set's transition {da.min():.1f}-{da.max():.1f} deg "
        "below Table I's); Hawker Siddeley's values are drawn on "
        "them, never fitted (Table I's M_q = -0.96 at 50 kt is taken as an OCR error, docs/errata.md E29). Where "
        "Table I lies:",
        "",
        "| derivative | Table I speeds inside the samples' range | inside their 5-95 % band | outside the range at |",
        "|---|---|---|---|",
    ]
    for q, g in ins.groupby("quantity", sort=False):
        outside = ", ".join(f"{v:.0f}" for v in g.V_kts[~g.in_range]) or "none"
        lines.append(f"| {q} | {int(g.in_range.sum())} of {len(g)} | {int(g.in_90.sum())} of {len(g)} | "
                     f"{outside} kt |" if outside != "none" else
                     f"| {q} | {int(g.in_range.sum())} of {len(g)} | {int(g.in_90.sum())} of {len(g)} | none |")
    n_in = int(ins.in_range.sum())
    lines += ["", f"In all, {n_in} of {len(ins)} (derivative, speed) pairs of Table I lie inside the spread the "
                  f"estimated inputs allow: the estimates alone do not explain the distance to Hawker Siddeley's "
                  f"derivatives, as docs/validation.md and docs/reconstruction.md found one input at a time.", ""]
    return lines


def write_page(root, scheduler: str | None = None, workers: int | None = None, progress: bool = True) -> list:
    """Run (or resume) the example studies and write ``docs/studies.md`` with its figures.

    Parameters
    ----------
    root : path-like
        The repository (``study_files/``, ``docs/``, ``out/``).
    scheduler : str, optional
        A Dask scheduler address (default the local pool).
    workers : int, optional
        Local pool size.
    progress : bool
        Progress bars.

    Returns
    -------
    list of str
        What was done, a line each.
    """
    root = Path(root)
    fig = root / "docs" / "figures"
    said, parts = [], {}
    for name in EXAMPLES:
        study = load_study(root / "study_files" / f"{name}.toml")
        out = root / "out" / "studies" / name
        t0 = time.perf_counter()
        for r in run_study(study, out, scheduler=scheduler, workers=workers, progress=progress):
            said.append(f"{name} {r.stage}: {r.total} samples, {r.stored_before} already stored, {r.evaluated} "
                        f"evaluated in {r.seconds:.1f} s on {r.workers} worker(s)")
        for p in study_figures(study, out, fig, prefix=f"{name}_"):
            said.append(f"wrote {p.relative_to(root)}")
        parts[name] = (study, out, time.perf_counter() - t0)
    rel = "figures"
    lines = [
        "# Design and uncertainty studies",
        "",
        "<!-- Generated by `python scripts/design_study.py --page`; do not edit. -->",
        "",
        "The thesis closes: \"The programs of Appendices B and C with slight modifications could be used to "
        "obtain optimum design configurations for a vectored thrust VTOL. The variation of such parameters as "
        "the intake height, center of mass position, and engine position should provide very interesting "
        "changes in the stability\" (Sec. VI, Recommendations). `python scripts/design_study.py STUDY.toml` "
        "runs such a study (`pyanalysis.studies`): the inputs, their ranges and the sampling (grid, Latin "
        "hypercube, Saltelli/Sobol'), the transition (the thesis's port, or flown in JSBSim) and the outputs "
        "are in a TOML file; the samples run on a local process pool on every core, or on a Dask cluster with "
        "`--scheduler tcp://HOST:PORT` (or `P1127_DASK_SCHEDULER`); the table (`table.csv`, units in its `#` "
        "lines) is written as samples finish, and a rerun resumes. Below, the two example studies of "
        "`study_files/`; every number is read from their tables.",
        "",
    ]
    lines += _recommendation(*parts[EXAMPLES[0]][:2], fig, rel)
    lines += _uncertainty(*parts[EXAMPLES[1]][:2], rel)
    page = root / "docs" / "studies.md"
    page.write_text("\n".join(lines).rstrip() + "\n")
    said.append(f"wrote {page.relative_to(root)}")
    return said
