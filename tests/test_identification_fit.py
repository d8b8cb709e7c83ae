"""pyanalysis.identification.fit: the reconstruction's objective.

The fit itself is a command (scripts/reconstruct.py, minutes); here: that the objective
reads nothing held out, a synthetic round trip (targets made from a known data set are
recovered), the analytic check of the inverse, and that each stored fit still has the
cost it recorded.
"""

from pathlib import Path

import pytest

from pyanalysis.identification import fit as fitmod
from pyanalysis.identification.parameters import PARAMETERS, independent_values


def test_the_fit_reads_nothing_held_out():
    """Static: no module of the identification (the fit, its targets and parameters) imports
    Table I or the Appendix C port, or names them, so no held-out number can reach the
    objective through the code; the targets' numbers are their quotes' (next test)."""
    import ast
    pkg = Path(fitmod.__file__).parent
    banned_modules = {"hawker_siddeley", "closed_form_at_table1", "pyanalysis.thesis.hawker_siddeley"}
    banned_names = {"load_table1", "nonaccelerating", "hawker_siddeley", "table1_hawker_siddeley"}
    for path in sorted(pkg.glob("*.py")):
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if isinstance(node, (ast.Import, ast.ImportFrom)):
                mods = [a.name for a in node.names] + ([node.module] if isinstance(node, ast.ImportFrom) else [])
                assert not any(m and m.split(".")[-1] in banned_modules for m in mods), (path.name, ast.dump(node))
                assert not any(a.name in banned_names for a in node.names), (path.name, ast.dump(node))
            if isinstance(node, ast.Name):
                assert node.id not in banned_names, (path.name, node.id)
            if isinstance(node, ast.Constant) and isinstance(node.value, str):
                assert "table1_hawker_siddeley" not in node.value, path.name


def test_synthetic_round_trip_recovers_a_known_data_set(data):
    """Targets made by the port from a known data set (weight 13,300 lb, CG 0.13 MAC) are met by
    the fit from the independent set, which recovers both: within 0.1 % of each bound's width,
    well inside what the targets' tolerances allow (the residuals here are exact functions of
    the two parameters, so only the solver's tolerance is left)."""
    from scipy.optimize import least_squares

    names = [p.name for p in PARAMETERS]
    x_true = independent_values(data)
    x_true[names.index("weight_lbf")] = 13300.0
    x_true[names.index("cg_mac")] = 0.13
    truth = fitmod.Problem(data, free=("weight_lbf", "cg_mac"))
    from pyanalysis.identification.parameters import to_unit
    z_true = to_unit(x_true)[[0, 2]]
    values = tuple(truth.quantities(z_true))
    problem = fitmod.Problem(data, free=("weight_lbf", "cg_mac"), values=values)
    sol = least_squares(problem.residuals, problem.z0(), bounds=(0.0, 1.0), diff_step=1e-3, xtol=1e-10)
    assert sol.x == pytest.approx(z_true, abs=1e-3), (sol.x, z_true)


@pytest.mark.parametrize("dataset,form", [("reconstructed", "derived"), ("reconstructed-fortran", "fortran")])
def test_stored_fit_is_current(data, dataset, form):
    """Bookkeeping: each stored reconstruction (scripts/reconstruct.py [--form fortran]) still has
    the cost it recorded under the current model, targets and form (else rerun the fit), and
    improves on the independent data set's."""
    from pyanalysis.identification.parameters import to_unit
    from pyanalysis.identification.stored import load_fit
    stored = load_fit(dataset)
    assert stored["parameters"] == [p.name for p in PARAMETERS]
    assert stored["settings"].get("form", "derived") == form
    for reading, r in stored["readings"].items():
        problem = fitmod.Problem(data, end=reading, form=form)
        assert problem.cost(to_unit(r["x"])) == pytest.approx(r["cost"], rel=1e-9), reading
        assert problem.cost(problem.z0()) == pytest.approx(r["independent_cost"], rel=1e-9), reading
        assert r["cost"] < r["independent_cost"]
