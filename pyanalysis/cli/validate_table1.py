"""``validate_table1.py``: write docs/validation.md (the closed form against Table I, and its forms),
the figure of the FDM beside the forms, and the measured effects of the errata in docs/errata.md."""

from __future__ import annotations

from pathlib import Path

from . import OneLineParser, model_root, path_arg, root_option, run, writable_folder

PROG = "validate_table1.py"

ROOT_REFUSED = ("docs/validation.md is the record of the shipped model, beside its two reconstructions fitted to it; "
                "an edited copy's comparison with Table I is accel_transition.py --root DIR's table1_comparison.md")
"""Why ``--root`` is refused here (:func:`pyanalysis.cli.root_option`)."""


def main(argv=None, default_out: Path | None = None) -> int:
    """Run the command; returns the exit code.

    Parameters
    ----------
    argv : list of str, optional
        Arguments (default ``sys.argv[1:]``).
    default_out : Path
        The page written without ``--out``; None (an installed copy, no checkout): ``--out``
        must be given.
    """
    ap = OneLineParser(prog=PROG, description="Write docs/validation.md (closed form against Table I).")
    ap.add_argument("--out", type=path_arg("--out"), default=default_out,
                    help=f"page to write (default: {default_out or 'none outside a checkout: give it'})")
    root_option(ap, refused=ROOT_REFUSED)
    args = ap.parse_args(argv)
    model_root(ap, args.root, refused=ROOT_REFUSED)
    if args.out is None:
        ap.error("--out FILE is needed: this is not a checkout of the repository, so there is no "
                 "docs/validation.md to rewrite")
    if args.out.is_dir():
        ap.error(f"--out {args.out}: is a folder, not a file")
    writable_folder(ap, "--out", args.out.parent if str(args.out.parent) else Path("."), file=args.out)

    from ..comparison.validation_results import validation_results
    from ..model import aircraft_data, load_fdm
    from ..report.validation_page import errata_block, page, readme_forms_block

    d = aircraft_data(load_fdm())
    dd = args.out.parent.parent / "tests" / "data" / "datcom" / "datcom.out"
    results = validation_results(d, aircraft_data(load_fdm(dataset="reconstructed")),
                                 aircraft_data(load_fdm(dataset="reconstructed-fortran")),
                                 dd.read_text() if dd.is_file() else None)
    args.out.write_text(page(results))
    print(f"wrote {args.out}")
    figure = args.out.parent / "figures" / "forms_transitions.png"
    print(f"wrote {forms_transitions_figure(d, figure)}")
    errata = args.out.parent / "errata.md"
    if errata.is_file() and ERRATA_BEGIN in errata.read_text():
        head, rest = errata.read_text().split(ERRATA_BEGIN + "\n", 1)
        tail = rest.split(ERRATA_END, 1)[1]
        errata.write_text(f"{head}{ERRATA_BEGIN}\n{errata_block(results.form_effects, results.nonaccelerating_forms)}\n"
                           f"{ERRATA_END}{tail}")
        print(f"updated {errata}")
    readme = args.out.parent.parent / "README.md"
    if readme.is_file() and README_BEGIN in readme.read_text():
        head, rest = readme.read_text().split(README_BEGIN + "\n", 1)
        tail = rest.split(README_END, 1)[1]
        readme.write_text(f"{head}{README_BEGIN}\n{readme_forms_block(results.form_effects)}\n{README_END}{tail}")
        print(f"updated {readme}")
    return 0


README_BEGIN, README_END = "<!-- forms:begin -->", "<!-- forms:end -->"
"""Markers of the README's generated block on the forms."""


ERRATA_BEGIN, ERRATA_END = "<!-- form-effects:begin -->", "<!-- form-effects:end -->"
"""Markers of the generated block of docs/errata.md."""


def forms_transitions_figure(d, path: Path) -> Path:
    """The FDM (flown and trimmed in JSBSim) beside the closed form's three forms along the
    thesis programs' transitions: M_w about the CG and the largest real part of the roots.

    Parameters
    ----------
    d : AircraftData
        The independent data set.
    path : Path
        The PNG file.
    """
    import numpy as np

    from ..comparison import fly_accelerating, fly_steady
    from ..report.plots import forms_figure
    from ..thesis.forms import FORMS
    from ..thesis.transition_programs import accelerating, in_form, nonaccelerating

    def curve(points, Mw, roots):
        return (np.array([p.V_kts for p in points]), np.array([Mw(p) for p in points]),
                np.array([max(r.real for r in roots(p)) for p in points]))

    curves = {}
    for name, port, fly in (("accelerating", accelerating, lambda: fly_accelerating(fglin_above_kts=None)),
                            ("nonaccelerating", nonaccelerating, lambda: fly_steady(fglin_above_kts=1e9))):
        tr = fly()
        curves[name] = {"jsbsim": curve(tr.points, lambda p: p.derivs[("jsbsim", "body_cg")].Mw,
                                        lambda p: p.roots["jsbsim"])}
        pts = port(d)
        for form in FORMS:
            q = in_form(pts, d, form)
            curves[name][form] = curve(q, lambda p: p.body_cg.Mw, lambda p: p.roots)
    return forms_figure(curves, path, "P.1127 (independent data set): the FDM beside the three forms of "
                                      "the thesis's closed form")


def cli() -> int:
    """Console entry point."""
    from . import checkout_root
    root = checkout_root()
    return run(lambda: main(default_out=root / "docs" / "validation.md" if root else None), PROG)


if __name__ == "__main__":  # python -m pyanalysis.cli.NAME
    raise SystemExit(cli())
