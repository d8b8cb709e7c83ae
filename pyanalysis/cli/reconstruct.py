"""``reconstruct.py``: identify the lost inputs from the thesis's accelerating transition.

Fits the free parameters of :mod:`pyanalysis.identification.parameters` to the
targets of :mod:`pyanalysis.identification.targets` through the Appendix B
port, under both readings of the end of the transition (docs/errata.md E31),
stores the fit in the package (``identification/data/reconstructed.json``) and
writes docs/reconstruction.md and its figure. ``--page-only`` rewrites the page
from the stored fit.
"""

from __future__ import annotations

import time
from pathlib import Path

from . import OneLineParser, count, form_option, model_root, path_arg, root_option, run, seed, writable_folder

PROG = "reconstruct.py"

ROOT_REFUSED = ("it fits the shipped model and writes the package's stored fit, the reconstructed aircraft beside the "
                "shipped one and docs/reconstruction.md")
"""Why ``--root`` is refused here (:func:`pyanalysis.cli.root_option`)."""


def main(argv=None, default_docs: Path | None = None) -> int:
    """Run the command; returns the exit code.

    Parameters
    ----------
    argv : list of str, optional
        Arguments (default ``sys.argv[1:]``).
    default_docs : Path
        The docs folder written without ``--docs``; None (an installed copy, no checkout):
        ``--docs`` must be given.
    """
    ap = OneLineParser(prog=PROG, description="Reconstruct the thesis's lost data card from its reported "
                                              "accelerating transition, and write docs/reconstruction.md.")
    ap.add_argument("--docs", type=path_arg("--docs"), default=default_docs, help=f"docs folder (default: {default_docs or 'none outside a checkout: give it'})")
    ap.add_argument("--seeds", type=seed("--seeds"), nargs="+", default=[1, 2, 3], help="seeds of the global search (1 2 3)")
    ap.add_argument("--popsize", type=count("--popsize"), default=6, help="population per parameter (6)")
    ap.add_argument("--maxiter", type=count("--maxiter"), default=25, help="generations (25)")
    ap.add_argument("--workers", type=count("--workers"), default=2, help="processes for the global search (2)")
    from ..model.datasets import FIT_FORMS
    form_option(ap, forms=sorted(set(FIT_FORMS.values())),
                help="the closed form the fit evaluates the roots in: derived exactly (default; the data set "
                     "'reconstructed') or as the thesis's Appendix B program computed it ('reconstructed-fortran')")
    ap.add_argument("--page-only", action="store_true", help="rewrite the page from the stored fits")
    root_option(ap, refused=ROOT_REFUSED)
    args = ap.parse_args(argv)
    model_root(ap, args.root, refused=ROOT_REFUSED)
    if args.page_only:
        given = [o for o, v, default in (("--seeds", args.seeds, [1, 2, 3]), ("--popsize", args.popsize, 6),
                                          ("--maxiter", args.maxiter, 25), ("--workers", args.workers, 2),
                                          ("--form", args.form, "derived")) if v != default]
        if given:
            ap.error(f"{', '.join(given)} would be ignored with --page-only, which rewrites the page from the stored fits")
    for name in ("popsize", "maxiter", "workers"):
        if getattr(args, name) < 1:
            ap.error(f"--{name} must be at least 1, got {getattr(args, name)}")
    if args.docs is None:
        ap.error("--docs DIR is needed: this is not a checkout of the repository, so there is no docs/ to rewrite")
    docs = writable_folder(ap, "--docs", args.docs)

    from ..identification.dataset import DATASET_OF_FORM
    from ..identification.fit import Problem, fit
    from ..model import aircraft_data, load_fdm
    from ..identification.stored import load_fit, save_fit
    from ..report.reconstruction_page import page, slices_figure

    d = aircraft_data(load_fdm())
    form = args.form
    dataset = DATASET_OF_FORM[form]
    if not args.page_only:
        settings = {"seeds": args.seeds, "popsize": args.popsize, "maxiter": args.maxiter}
        results = {}
        for reading in ("fortran", "nozzles_zero"):
            t0 = time.perf_counter()
            results[reading] = r = fit(Problem(d, end=reading, form=form), seeds=args.seeds, popsize=args.popsize,
                                       maxiter=args.maxiter, workers=args.workers)
            print(f"{reading}: cost {r.independent_cost:.4g} -> {r.cost:.4g} "
                  f"(seeds {', '.join(f'{c:.6g}' for c in r.costs)}), {r.evaluations} evaluations, "
                  f"{time.perf_counter() - t0:.0f} s")
        # The targets' local information pins some parameters only jointly: refit with the
        # individually pinned ones free and the rest at their independent values, to show
        # what the others carry.
        from ..identification.fit import identifiability
        from ..identification.parameters import PARAMETERS
        main_fit = results["fortran"]
        ident = identifiability(main_fit.problem, main_fit.x)
        pinned = tuple(p.name for p, f in zip(PARAMETERS, ident["pinned"]) if f)
        t0 = time.perf_counter()
        restricted = fit(Problem(d, end="fortran", free=pinned, form=form), seeds=args.seeds[:1], popsize=args.popsize,
                         maxiter=args.maxiter, workers=args.workers)
        print(f"pinned only ({', '.join(pinned)}): cost {restricted.cost:.4g}, {time.perf_counter() - t0:.0f} s")
        settings["pinned_only"] = {"free": list(pinned), "x": [float(v) for v in restricted.x],
                                   "cost": float(restricted.cost)}
        from ..identification.fit import cost_profiles, refine
        t0 = time.perf_counter()
        profiles = cost_profiles(main_fit.problem, main_fit.x)
        # A profile that finds a lower cost than the optimum means the global search stopped
        # short: polish all parameters from the best profile point, and profile again.
        for _ in range(2):
            better = refine(main_fit, profiles)
            if better is None:
                break
            results["fortran"] = main_fit = better
            print(f"refined from a profile point: cost {main_fit.cost:.4g}")
            profiles = cost_profiles(main_fit.problem, main_fit.x)
        settings["profiles"] = {k: [[float(v) for v in vals], [float(c) for c in costs]]
                                for k, (vals, costs) in profiles.items()}
        print(f"cost profiles: {time.perf_counter() - t0:.0f} s")
        settings["form"] = form
        print(f"wrote {save_fit(results, settings, dataset=dataset)}")
    aircraft = docs.parent / "aircraft" / "P1127" / "P1127.xml"
    if aircraft.is_file():  # a checkout: write the reconstructed aircraft beside the independent one
        from ..identification.dataset import FIT_FORMS, write_reconstructed
        for name in FIT_FORMS:
            print(f"wrote {write_reconstructed(docs.parent, d, load_fit(name)['readings']['fortran']['x'], name)}")
    from ..comparison.reconstruction import cost_slices_at, reconstruction_results
    from ..identification.parameters import independent_values
    stored, stored_f = load_fit(), load_fit("reconstructed-fortran")
    for fitted, form_of_fit, name in ((stored, "derived", "reconstruction_slices.png"),
                                      (stored_f, "fortran", "reconstruction_fortran_slices.png")):
        slices_figure(cost_slices_at(d, fitted, form_of_fit), fitted["readings"]["fortran"]["x"], independent_values(d),
                      docs / "figures" / name, fitted["settings"].get("profiles"))
    text = page(d, reconstruction_results(d, stored, stored_f))
    (docs / "reconstruction.md").write_text(text)
    readme = docs.parent / "README.md"
    if readme.is_file() and "<!-- reconstruction:begin -->" in readme.read_text():
        from ..report.reconstruction_page import readme_block
        head, rest = readme.read_text().split("<!-- reconstruction:begin -->\n", 1)
        tail = rest.split("<!-- reconstruction:end -->", 1)[1]
        readme.write_text(f"{head}<!-- reconstruction:begin -->\n{readme_block(stored, text)}\n"
                          f"<!-- reconstruction:end -->{tail}")
        print(f"updated {readme}")
    print(f"wrote {docs / 'reconstruction.md'} and {docs / 'figures' / 'reconstruction_slices.png'}")
    return 0


def cli() -> int:
    """Console entry point."""
    from . import checkout_root
    root = checkout_root()
    return run(lambda: main(default_docs=root / "docs" if root else None), PROG)


if __name__ == "__main__":  # python -m pyanalysis.cli.NAME
    raise SystemExit(cli())
