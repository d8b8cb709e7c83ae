"""docs/validation.md: the closed-form derivatives against Hawker Siddeley's Table I, formatted.

Every number of the page is computed by :func:`pyanalysis.comparison.validation_results.validation_results`
from the model and the transcribed table; :func:`page` writes it (with the generated blocks
of docs/errata.md and the README); ``python scripts/validate_table1.py`` runs both and a
test keeps the page current.
"""

from __future__ import annotations

import numpy as np

from ..thesis.forms import ERRATA
from ..thesis.hawker_siddeley import load_table1
from ..units import IN_PER_FT
from ..comparison.section_vi import EFFECT_COLUMNS
from .lateral_validation import lateral_section
from .validation_tables import (form_effects_table, nonaccelerating_form_effects, report, section_vi_forms,
                         section_vi_roots)

__all__ = ["page", "errata_block", "readme_forms_block", "datcom_section"]


def datcom_section(rows) -> str:
    """The model beside Digital Datcom's output for its deck, every derivative it prints, as markdown.

    Parameters
    ----------
    rows : list of DatcomRow
        :func:`pyanalysis.comparison.digital_datcom.datcom_table`.
    """
    def table(selected):
        out = ["| derivative, per rad (Datcom) | M | alpha deg | model | Digital Datcom | difference | within 10 % or 0.01 |",
               "|---|---|---|---|---|---|---|"]
        for r in selected:
            out.append(f"| {r.term} ({r.sections}) | {r.mach:.1f} | {r.alpha_deg:g} | {r.model:+.4f} | "
                       f"{r.datcom:+.4f} | {r.model - r.datcom:+.4f} | {'yes' if r.within_band else '**no**'} |")
        return "\n".join(out)

    def causes(selected):
        terms = list(dict.fromkeys(r.term for r in selected))
        return "\n".join(f"- **{t}**: {next(r for r in selected if r.term == t).cause.rstrip('.')}." for t in terms)

    lat = [r for r in rows if r.lateral]
    lon = [r for r in rows if not r.lateral]
    n_out = sum(not r.within_band for r in lat)
    return f"""
## Against Digital Datcom

Digital Datcom (the USAF's automated Datcom, Rev. Jan 96) run on a deck written from the
model's XML (`python -m pyanalysis datcom-deck`, `pyanalysis.datcom.digital`; the deck and the
output in `tests/data/datcom/`). Every derivative it prints for the whole aircraft
(WING-BODY-VERTICAL TAIL-HORIZONTAL TAIL; the ailerons from the second case, per rad of each
aileron's deflection), at M 0.2 and 0.3 and alpha 0 and 4 deg, 500 ft, flaps up, nozzles aft,
per rad, about the CG, in its stability axes. The model's lateral-directional derivatives are
JSBSim's at that flight condition (`pyanalysis.datcom.digital.model_coefficients`), without the
intake's momentum drag and the puffers, which Datcom does not have; its longitudinal ones the
thesis's App. A and Sec. IV as the model has them. `tests/test_source_digital_datcom.py` holds
each lateral-directional derivative to 10 % or 0.01 per rad and the methods, fed Digital
Datcom's own section and lift where it prints them, to what the two evaluations still do
differently.

### Lateral-directional: Datcom's methods, as the model flies them

{table(lat)}

{n_out} of {len(lat)} outside the band. Why the model's and Digital Datcom's differ (the model takes App. A's
section lift slope, lift, drag polar and wing a.c., which govern; Digital Datcom its own):

{causes(lat)}

### Longitudinal: App. A governs, the differences named

{table(lon)}

{causes(lon)}

### Datcom's methods: where Digital Datcom's evaluation is followed

- The wing's rate charts (Figs. 7.1.2.1-9, 7.1.2.2-20, 7.1.2.3, 7.1.3.3-6) take the exposed
  panel's taper ratio, Fig. 7.1.3.2-10 the exposed panel's aspect ratio and taper, x-bar the
  exposed panel's MAC; the sideslip charts (5.1.2.1) and the ailerons' (6.2.1.1, 6.2.2.1) the
  planform's taper.
- The wing-body's body-induced dihedral, Delta C_l_beta/Gamma = -0.0005 sqrt(A) (d/b)^2 as
  coded (a reading of Datcom's equation with A would make it 1.7 times larger); the body's
  width at the wing d = 2 (SSPN - SSPNE), and the fin's 2 r_1 = 2 (SSPN - SSPNE) of its panel,
  from the planforms, which the model's one geometry makes the depth profile's there.
- K_Rl (Fig. 5.2.3.1-9) is Digital Datcom's fit of the chart, 1 + ln(Re_l/10^6)/4.86, held at
  1 below the chart's 10^6 (the fit alone falls without bound at the hover's Re_l -> 0).
- The fin's rate terms in Digital Datcom's sidewash, p_s (z_s - z_p), nil at zero incidence.
- Departures: the wing's 5.1.3.1 C_n_beta is the equation's (Digital Datcom evaluates it with
  the wing alone's C_m/C_N over c-bar in ft and the exposed area, and leaves it out of the
  total); the section's lift correction of the flap charts is App. A's ratio (6.50 measured
  on the NACA 65-009 over its 6.60), not Digital Datcom's reading of Fig. 4.1.1.2-8a, which
  enters the chart's Reynolds number in millions with its logarithm and takes the deck's
  trailing-edge angle as 0 unless given. The rudder, which Digital Datcom has no method for,
  is Datcom 6.1.5.1 with the same section, Fig. 6.1.4.1-14 and the model's strip integral for
  Fig. 6.1.5.1-15 (not digitized here).
"""


def readme_forms_block(eff) -> str:
    """The README's block on the forms: the accelerating transition's stability statements in
    the three forms (independent data set) and which erratum moves each most.

    Parameters
    ----------
    eff : pandas.DataFrame
        :func:`pyanalysis.comparison.section_vi.form_effects` of the independent data set.
    """
    table = form_effects_table(eff).split("\n")
    return "\n".join(table[:6]) + "\n\n" + _decides(eff)


def errata_block(eff, nonaccelerating_rows) -> str:
    """The generated block of docs/errata.md: each difference between the forms, measured.

    Parameters
    ----------
    eff : pandas.DataFrame
        :func:`pyanalysis.comparison.section_vi.form_effects` of the independent data set.
    nonaccelerating_rows : list
        :func:`pyanalysis.comparison.section_vi.nonaccelerating_form_rows` of it.
    """
    lines = ["| erratum | term | Sec. IV printed | App. B Fortran |", "|---|---|---|---|"]
    lines += [f"| {e.id} | {e.term} | {e.printed} | {e.fortran} |" for e in ERRATA]
    return ("*Generated by `python scripts/validate_table1.py`; do not edit by hand.*\n\n"
            + "\n".join(lines) + "\n\nMeasured on the independent data set, accelerating transition (Appendix B "
            "port, roots about the CG): each row takes the Fortran form with one erratum's term derived.\n\n"
            + form_effects_table(eff) + "\n\nThe nonaccelerating transition (Appendix C port):\n\n"
            + nonaccelerating_form_effects(nonaccelerating_rows))


def page(r) -> str:
    """docs/validation.md from :func:`pyanalysis.comparison.validation_results.validation_results`.

    Parameters
    ----------
    r : pyanalysis.comparison.validation_results.ValidationResults
        Every number of the page, computed from the model and Table I.
    """
    d, t, cf, s, miss, b = r.d, r.table1, r.cf, r.sensitivity, r.misses, r.xu_breakdown
    main, others, wind, sens = report(t, cf, s)
    ratio_mq = float(np.median(cf.Mq_b[1:] / t.Mq_w[1:]))
    xu_ratio = float(np.median(cf.Xu_b / t.Xu_b))
    mw110, mw110_aft, mw110_fortran = r.mw110, r.mw110_aft, r.mw110_fortran
    eff = r.form_effects
    fx = {row.variant: row for _, row in eff.iterrows()}
    t2_key = "worst oscillation near 110 kt, time to double"
    forms_text = _forms_section(r)
    cg_mac = (d.x_cg_in - d.mac_leading_edge_x_in) / (d.c_bar_ft * IN_PER_FT)
    cg_ahead_in = d.x_ac_in - d.x_cg_in
    ky = d.pitch_radius_of_gyration_ratio
    thrust = b["cold nozzles"] + b["hot nozzles"]

    def fmt_miss(k):
        return ", ".join(f"{v} kt ({e:+.0%})" for v, e in miss[k]) or "none"

    return f"""# Validation: closed-form derivatives against Hawker Siddeley's Table I

*Generated by `python scripts/validate_table1.py` from the model and
`pyanalysis/thesis/data/table1_hawker_siddeley.csv`; do not edit by hand.*

Table I of GAM/AE/68-11 gives Hawker Siddeley's derivatives of the P.1127's
accelerating transition at 50-200 kt, in wind axes and (converted by the
thesis) in body axes, both about the wing-body aerodynamic centre. Here the
closed form (`pyanalysis.thesis.closed_form`, Section IV derived exactly) is evaluated
at each row's speed and angle of attack, with the nozzle angle the
accelerating transition (Appendix B port, 95 % RPM, 6 deg attitude, 3.5 deg/s)
reaches at that speed, the stick that balances the moment there, flaps 50,
ISA at 500 ft, and the aircraft data of the JSBSim model, none of which was
fitted to Table I. `tests/test_source_table1.py` asserts the same comparison.

## What the thesis says of its own agreement (Section VI)

- X_u: "very good agreement until the end of the transition ... The error of
  16% at 200 kts is greatest".
- X_w: "good from 50 kts to 125 kts. However after 125 kts, the two values
  diverge and the agreement is very poor".
- Z_u: greatest difference around 100 kt; Z_w: "very good".
- M_u: positive throughout; the given maximum greater than the calculated.
- M_w: "The calculated M_w is less than or equal to that given for all speeds".
- M_wdot: "not very good"; "stabilizing or neutral in all cases".
- M_q: "very good".

## X_u, Z_w, M_q against the 20 % target (body axes at the a.c.)

{main}

Misses of the 20 % target: X_u at {fmt_miss("Xu")}; Z_w at {fmt_miss("Zw")};
M_q at {fmt_miss("Mq")}.

## The other derivatives (body axes at the a.c.)

{others}

## Wind axes at the a.c. (Hawker Siddeley's own axes)

{wind}

## What the estimated inputs cost

Largest change of each derivative over the Table I rows when one estimate of
`docs/data-provenance.md` moves to an end of its plausible range, relative to
the derivative's largest magnitude over the rows. (The weight also moves the
nozzle angle the transition has at each speed; the nozzle spacing and the
intake station only move moments.)

{sens}

## Causes of the misses

**X_u.** The closed form's X_u is {xu_ratio:.2f} of Hawker Siddeley's (median
over the rows). At 100 kt it is the sum of the intake momentum drag
({b["intake"]:+.4f} 1/s), the wing-body lift and drag ({b["wing-body"]:+.4f}), the
tail ({b["tail"]:+.4f}) and the gain of gross thrust with speed ({thrust:+.4f}, of
which the hot stream's estimated slope C5 gives {b["hot nozzles"]:+.4f}). The
thrust-speed slope is the likeliest cause: with C5 = 0 X_u changes by up to
{s.loc["hot thrust slope C5 = 0", "Xu"]:.0%}, and the weight estimate moves it
by up to {max(s.loc["weight -500 lb", "Xu"], s.loc["weight +500 lb", "Xu"]):.0%} for +-500 lb.
The thesis's 16 % came with Hawker Siddeley's own thrust curves (Fig. 9, lost
with its data cards); this model's hot-stream slope is inferred from the
thesis's RPM law (Sec. III), which describes the total at constant thrust, not
the split between the streams. Not fixed: no independent figure for the hot
stream's slope is available, and fitting it to Table I is not allowed.

**M_q.** The closed form's M_q is {ratio_mq:.2f} times Hawker Siddeley's
(median, 75-200 kt; the 50 kt entry -0.96 is taken as an OCR error, since it
breaks the trend of the other rows). M_q = -(rho V/2) S_T a_T l_t l_t,ac / I_yy
is the thesis's formula and the thesis found it "very good" with its data, so
the formula is not the cause; the inputs are. Every one of them here is an
estimate or derived: I_yy from a radius of gyration, S_T from the tail's
aspect ratio and chords, the tail arm from the downwash geometry of Appendix A.
Their plausible ranges move M_q by at most
{max(s.loc[[i for i in s.index if "I_yy" in i or "tail" in i], "Mq"]):.0%} each, far
from a factor of {ratio_mq:.1f}: the product S_T a_T l_t^2 / I_yy of the real
aircraft is about {1 / ratio_mq:.2f} of this model's. A hypothesis, not a
finding: I_yy is the likeliest single cause (a radius of gyration well above a
fighter's typical {ky:.2f} L/2 would do it), but nothing independent pins it; the
figure is recorded, not tuned.

**Z_w** meets the target at every row: it is dominated by the wing-body lift
slope and the intake momentum drag, which come from the thesis's Datcom and
engine data directly.

## Stability roots against Section VI

The thesis's statements on the roots of its transitions, beside the roots of
the same programs (Appendices B and C, ported) run on this model's data,
about the CG. `tests/test_thesis_transition_programs.py` asserts the structure and the
periods, and marks the two misses of severity as strict xfails.

{section_vi_roots(r.section_vi)}

These are the derived form's roots (the closed form the FDM matches). The shape
agrees: the hover's three roots, an unstable oscillation near 110 kt with about
the thesis's period, stability from about 125-135 kt, classical modes at the
end. The severity does not: the oscillation near 110 kt doubles in several
seconds, not 2.5 s, and the nonaccelerating transition is not unstable at
90-125 kt. Both are M_w about the CG, the derivative the thesis calls "the most
important" (Sec. VI), and **the first cause is the form, not the data**: in the
form the thesis's program computed (App. B's Fortran, next section) M_w about the
CG near 110 kt is {mw110_fortran:+.4f} 1/(ft s) against the derived form's
{mw110:+.4f}, and the same data's worst oscillation doubles in
{fx["fortran"][t2_key]:.2f} s, not {fx["derived"][t2_key]:.2f} s (30-135 kt); the one
difference that does it is erratum E24, the wing-body's height terms (with E24
alone taken derived the Fortran form gives {fx["fortran, E24 derived"][t2_key]:.2f} s).
What is left is data: the CG lies {cg_ahead_in:.2g} in ahead of the wing-body a.c.
(CG estimate, {cg_mac:.2f} MAC) and the M_w at the a.c. is below Hawker Siddeley's
(above); with the CG at the aft end of the thesis's range (0.145 MAC) the derived
M_w would be {mw110_aft:+.4f}. The CG is not moved for that: nothing
independent places it.

{forms_text}

## The other derivatives against Section VI

- X_u, Z_u, Z_w and M_q are negative and grow in magnitude with speed at every
  row, as Hawker Siddeley's do.
- M_u is positive at every row (at the a.c.), as Section VI says.
- M_w is positive (statically unstable) at 75-125 kt and negative at 175-200
  kt, the pattern of Table I; it is below Hawker Siddeley's from 50 to 100 kt
  and at 175-200 kt, as the thesis found for its own ("less than or equal").
- M_wdot is negative (stabilizing) at every row.
- X_w is positive at 50-125 kt where Hawker Siddeley's is near zero or
  negative: without the jet-induced lift loss (which the thesis also omits)
  the lift term outweighs the drag-slope and tail terms. Section VI: X_w
  "cannot be considered very accurate but the affect on the stability is
  slight".
""" + ("" if r.reconstructed is None else _reconstructed_section(*r.reconstructed)) + \
        lateral_section(r.lateral) + ("" if r.datcom is None else datcom_section(r.datcom))


def _forms_section(r) -> str:
    """The section on the three forms of the closed form and what each decides."""
    eff = r.form_effects
    return f"""## The form of the closed form: derived, printed, Fortran

The thesis's derivative module exists in three forms that differ
(`pyanalysis.thesis.forms`, `export_derivatives.py --form`):

- **derived**: Section IV's force equations differentiated exactly, every force at
  its station, every height term kept (`docs/errata.md` E15-E26 decided "from the
  derivation"). The default, and the one the FDM matches.
- **printed**: the final expressions Section IV prints, which drop every height
  term of the moments "for consistency" and make small-angle steps.
- **Fortran**: what the Appendix B program computed (`XU = ...`, `MUP = ...`):
  the printed expressions with its own variants, keeping the wing's height times
  the drag derivatives only (`CDMXU`, `CDMXW`), and the quartic at theta_0 = 0.

**The FDM cannot drop a term.** JSBSim puts every force at its station (the
wing-body lift and drag at the AERORP, 20 in above the FDL; the tail at its
a.c.), so its moments carry the height terms in any form, and its
linearization is the derived form's to round-off at the same state. The
figure (`docs/figures/forms_transitions.png`, written by
`scripts/validate_table1.py`) shows the FDM flown and trimmed in JSBSim beside the
three forms along the thesis programs' transitions (independent data set): where
the three forms part, it is form. Where the FDM leaves the derived form, it is the
transition, not the form: JSBSim flies it continuously under its attitude hold and
the port takes the thesis's 1 s Euler steps, so their states differ (along the
nonaccelerating transition, trimmed at the same speeds, the two lie on each
other); at one state the FDM and the derived form agree to round-off
(`tests/test_comparison_sources.py`). What the data set decides is in the last table
below: the same forms on the three data sets.

![The FDM beside the forms of the closed form](figures/forms_transitions.png)

### What each difference decides (accelerating transition, independent data set)

The accelerating transition's stability statements of Section VI (as the
reconstruction's targets read them) in each form, and in the Fortran form with
one erratum's term alone taken derived ("=": as the Fortran form). The trim is the
same in every row: a form changes the derivatives and roots at each point, not the
flight conditions. Measured, by `pyanalysis.comparison.section_vi.form_effects`.

{form_effects_table(eff)}

{_decides(eff)}

### The nonaccelerating transition in each form (independent data set)

Held out of every fit.

{nonaccelerating_form_effects(r.nonaccelerating_forms)}

### Section VI in each form and data set

{section_vi_forms(*r.section_vi_forms)}
"""


def _decides(eff) -> str:
    """Which erratum moves each statement most, from :func:`form_effects` (the Fortran form
    with one erratum derived, against the Fortran form)."""
    e = eff.set_index("variant")
    f = e.loc["fortran"]
    one = e[e.index.str.startswith("fortran, ")]
    out = []
    for name, heading, _ in EFFECT_COLUMNS:
        if heading.startswith(("at ", "half", "period")):
            continue
        delta = (one[name] - f[name]).abs()
        if not np.isfinite(delta).any() or delta.max() <= 5e-4 * max(1.0, abs(f[name])):
            continue
        k = delta.idxmax()
        rest = float(delta.drop(k).sum())
        out.append(f"{heading.split(',')[0]}: {k.split(', ')[1].split()[0]} ({f[name]:.3g} -> {one.loc[k, name]:.3g}; "
                   f"every other erratum together {rest:.2g})")
    return "The erratum that moves each statement most, from the Fortran form: " + "; ".join(out) + "."


def _reconstructed_section(cf, rows) -> str:
    """The reconstructed data set's Table I comparison and Section VI roots."""
    main, others, _, _ = report(load_table1(), cf, sens=_no_sensitivity())
    roots = section_vi_roots(rows)
    return f"""
## The reconstructed data set

The same comparisons with the reconstructed data set (`docs/reconstruction.md`:
the lost inputs identified from the thesis's accelerating transition; Table I
and the nonaccelerating transition held out of that fit).

### X_u, Z_w, M_q against the 20 % target (body axes at the a.c.)

{main}

### The other derivatives (body axes at the a.c.)

{others}

### Stability roots against Section VI

{roots}
"""


def _no_sensitivity():
    import pandas as pd
    return pd.DataFrame({"Xu": [0.0]}, index=["(not computed)"])
