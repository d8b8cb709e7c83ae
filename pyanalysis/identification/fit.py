"""The reconstruction as bounded weighted least squares, and what the targets can tell.

Residual i is (the port's quantity - the thesis's number) / the target's
tolerance (:mod:`~pyanalysis.identification.targets`), so a residual of 1 is a
miss of one tolerance. The objective is not smooth (1 s Euler steps, table
breakpoints, roots that change from real to oscillatory), so a seeded global
stage (``scipy.optimize.differential_evolution``) comes first, from several
seeds, and bounded least squares (``scipy.optimize.least_squares``) polishes
each optimum. Identifiability at the optimum: the singular values of the
weighted Jacobian, the parameter correlations and 1-sigma intervals from
(J^T J)^-1 (the residuals are in tolerance units, so sigma = 1), and slices of
the cost across each parameter's bounds.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..model import AircraftData
from ..thesis.forms import check_form
from ..thesis.transition_programs import accelerating
from .parameters import PARAMETERS, apply, from_unit, independent_values, to_unit
from .targets import TARGETS, evaluate_targets
from ..errors import InputError

__all__ = ["MISSING_PENALTY", "Problem", "FitResult", "fit", "refine", "identifiability", "cost_slices", "cost_profiles",
           "bound_conflicts", "opposing_targets"]

MISSING_PENALTY = 30.0
"""The residual [tolerances] of a target the port does not have at all (no unstable
oscillation near 110 kt, say): larger than any miss a nearby set produces, so the
search is pushed back to where the thing exists, but finite, so it can get there."""


@dataclass
class Problem:
    """The reconstruction's objective.

    Parameters
    ----------
    d : AircraftData
        The independent data set.
    end : {"fortran", "nozzles_zero"}
        The reading of "the completion of the transition" (targets module).
    free : sequence of str, optional
        Names of :data:`PARAMETERS` to free; the others keep their independent
        values. Default all.
    values : sequence of float, optional
        The targets' values, default the thesis's (:data:`TARGETS`); other values
        serve a synthetic round trip (targets made from a known data set).
    form : {"derived", "printed", "fortran"}
        The form of the closed form the port evaluates the roots in
        (:mod:`pyanalysis.thesis.forms`); the trim is the same in every form.
    """

    d: AircraftData
    end: str = "fortran"
    free: tuple = field(default_factory=lambda: tuple(p.name for p in PARAMETERS))
    values: tuple | None = None
    form: str = "derived"

    def __post_init__(self):
        names = [p.name for p in PARAMETERS]
        unknown = [n for n in self.free if n not in names]
        if unknown:
            raise InputError(f"unknown parameters {unknown}; choose from {names}")
        check_form(self.form)
        self.free = tuple(self.free)
        self._index = [names.index(n) for n in self.free]
        self.x0 = independent_values(self.d)

    def full(self, z) -> np.ndarray:
        """All parameter values [their units] from the free ones in [0, 1].

        Parameters
        ----------
        z : array_like
            The free parameters, each in [0, 1] over its bounds.
        """
        u = to_unit(self.x0)
        u[self._index] = z
        return from_unit(u)

    def z0(self) -> np.ndarray:
        """The independent data set's free parameters in [0, 1] (clipped to the bounds)."""
        return np.clip(to_unit(self.x0)[self._index], 0.0, 1.0)

    def quantities(self, z) -> np.ndarray:
        """The targets' quantities from the Appendix B port with the free parameters ``z``.

        Parameters
        ----------
        z : array_like
            Free parameters in [0, 1].
        """
        return evaluate_targets(accelerating(apply(self.d, self.full(z)), form=self.form), self.end)

    def residuals(self, z) -> np.ndarray:
        """(quantity - target) / tolerance, :data:`MISSING_PENALTY` where the port lacks it.

        Parameters
        ----------
        z : array_like
            Free parameters in [0, 1].
        """
        return self.residuals_of(self.quantities(z))

    def residuals_of(self, q) -> np.ndarray:
        """The residuals of already computed quantities (:meth:`quantities`).

        Parameters
        ----------
        q : array_like
            The targets' quantities, :data:`TARGETS` order.
        """
        values = [t.value for t in TARGETS] if self.values is None else self.values
        r = np.array([(v - value) / t.tolerance for v, value, t in zip(q, values, TARGETS)])
        return np.where(np.isfinite(r), r, MISSING_PENALTY)

    def cost(self, z) -> float:
        """Half the sum of squared residuals.

        Parameters
        ----------
        z : array_like
            Free parameters in [0, 1].
        """
        r = self.residuals(z)
        return 0.5 * float(r @ r)


@dataclass
class FitResult:
    """A reconstruction: the optimum of each seed, the best, and its residuals.

    Attributes
    ----------
    problem : Problem
    seeds : list of int
    optima : list of numpy.ndarray
        Each seed's polished optimum, all parameters in their units.
    costs : list of float
    x : numpy.ndarray
        The best optimum, all parameters in their units.
    cost : float
    residuals : numpy.ndarray
        In tolerance units, :data:`~pyanalysis.identification.targets.TARGETS` order.
    quantities : numpy.ndarray
    independent_cost : float
        The cost of the independent data set.
    evaluations : int
    """

    problem: Problem
    seeds: list
    optima: list
    costs: list
    x: np.ndarray
    cost: float
    residuals: np.ndarray
    quantities: np.ndarray
    independent_cost: float
    evaluations: int


def fit(problem: Problem, seeds=(1, 2, 3), popsize: int = 6, maxiter: int = 25, workers: int = 1,
        polish: bool = True) -> FitResult:
    """Reconstruct the free parameters: seeded differential evolution, then least squares.

    Parameters
    ----------
    problem : Problem
    seeds : sequence of int
        One global search per seed (deterministic for a seed).
    popsize, maxiter : int
        ``differential_evolution``'s population multiplier and generations.
    workers : int
        Processes for the global stage (``differential_evolution``'s ``workers``).
    polish : bool
        Polish each optimum by ``least_squares`` (bounded, trust region reflective,
        finite-difference steps of 1e-2 of the bounds to step over the Euler steps'
        and the tables' corners).

    Returns
    -------
    FitResult
    """
    from scipy.optimize import differential_evolution, least_squares

    n = len(problem.free)
    optima, costs, evaluations = [], [], 0
    for seed in seeds:
        de = differential_evolution(problem.cost, [(0.0, 1.0)] * n, seed=seed, popsize=popsize, maxiter=maxiter,
                                    tol=1e-8, polish=False, init="sobol", workers=workers,
                                    updating="deferred" if workers != 1 else "immediate")
        z, evaluations = de.x, evaluations + de.nfev
        if polish:
            ls = least_squares(problem.residuals, z, bounds=(0.0, 1.0), diff_step=1e-2, method="trf",
                               x_scale=1.0, max_nfev=40 * n)
            evaluations += ls.nfev
            if problem.cost(ls.x) < problem.cost(z):
                z = ls.x
        optima.append(problem.full(z))
        costs.append(problem.cost(z))
    best = int(np.argmin(costs))
    zb = to_unit(optima[best])[problem._index]
    qb = problem.quantities(zb)
    return FitResult(problem=problem, seeds=list(seeds), optima=optima, costs=costs, x=optima[best],
                     cost=costs[best], residuals=problem.residuals_of(qb), quantities=qb,
                     independent_cost=problem.cost(problem.z0()), evaluations=evaluations)


def identifiability(problem: Problem, x, step: float = 0.02) -> dict:
    """What the targets pin at ``x``: the weighted Jacobian's singular values, the
    correlations and 1-sigma intervals of the free parameters.

    Parameters
    ----------
    problem : Problem
    x : array_like
        All parameters, in their units (e.g. :attr:`FitResult.x`).
    step : float
        Central-difference step, as a fraction of each parameter's bounds (wide
        enough to step over the port's 1 s Euler steps).

    Returns
    -------
    dict
        ``jacobian`` (targets x free parameters, tolerance units per unit of each
        parameter), ``singular_values`` (of the Jacobian in [0, 1]-scaled parameters),
        ``sigma`` (1-sigma [parameter units], inf where the information matrix is
        singular), ``correlation`` (matrix), ``pinned`` (sigma below a quarter of the
        bound width).
    """
    x = np.asarray(x, dtype=float)
    z = to_unit(x)[problem._index]
    lo = np.array([PARAMETERS[i].lower for i in problem._index])
    hi = np.array([PARAMETERS[i].upper for i in problem._index])
    cols = []
    for k in range(len(z)):
        up, dn = z.copy(), z.copy()
        up[k] = min(1.0, z[k] + step)
        dn[k] = max(0.0, z[k] - step)
        cols.append((problem.residuals(up) - problem.residuals(dn)) / (up[k] - dn[k]))
    Jz = np.column_stack(cols)              # per unit of the [0, 1] scale
    J = Jz / (hi - lo)                      # per unit of each parameter
    sv = np.linalg.svd(Jz, compute_uv=False)
    info = J.T @ J
    try:
        cov = np.linalg.inv(info)
        sigma = np.sqrt(np.clip(np.diag(cov), 0.0, None))
        corr = cov / np.outer(sigma, sigma)
    except np.linalg.LinAlgError:
        sigma = np.full(len(z), math.inf)
        corr = np.full((len(z), len(z)), math.nan)
    return {"jacobian": J, "singular_values": sv, "sigma": sigma, "correlation": corr,
            "pinned": sigma < 0.25 * (hi - lo)}


def cost_slices(problem: Problem, x, n: int = 9) -> dict:
    """The cost across each free parameter's bounds, the others held at ``x``.

    Slices, not profiles: the other parameters are not re-optimized at each point
    (:func:`cost_profiles` does that).

    Parameters
    ----------
    problem : Problem
    x : array_like
        All parameters, in their units.
    n : int
        Points across each parameter's bounds.

    Returns
    -------
    dict
        name -> (values [parameter units], costs).
    """
    return cost_profiles(problem, x, n, max_nfev=0)


def bound_conflicts(problem: Problem, x, ident: dict | None = None, top: int = 3, near: float = 1e-3) -> dict:
    """For each free parameter at a bound, the targets that pull it past the bound.

    A target pulls a parameter outward when its residual would shrink if the parameter
    went past the bound: r_i J_ik s < 0, with s = +1 at the upper bound, -1 at the
    lower (J from :func:`identifiability`).

    Parameters
    ----------
    problem : Problem
    x : array_like
        All parameters, in their units.
    ident : dict, optional
        :func:`identifiability` at ``x`` (computed if not given).
    top : int
        How many targets to name per parameter, the strongest pull first.
    near : float
        A parameter within this fraction of its bounds' width from a bound is at it.

    Returns
    -------
    dict
        parameter name -> ("lower" or "upper", [target names]).
    """
    x = np.asarray(x, dtype=float)
    ident = identifiability(problem, x) if ident is None else ident
    z = to_unit(x)[problem._index]
    r = problem.residuals(z)
    out = {}
    for k, name in enumerate(problem.free):
        if near < z[k] < 1.0 - near:
            continue
        side, s = ("upper", 1.0) if z[k] >= 0.5 else ("lower", -1.0)
        pull = r * ident["jacobian"][:, k] * s
        order = [i for i in np.argsort(pull) if pull[i] < 0][:top]
        out[name] = (side, [TARGETS[i].name for i in order])
    return out


def cost_profiles(problem: Problem, x, n: int = 9, max_nfev: int = 60) -> dict:
    """The cost across each free parameter's bounds, the others re-optimized at each point.

    Each point is a bounded least-squares polish (``scipy.optimize.least_squares``) of
    the other free parameters from the optimum, the parameter held; a local profile,
    since the objective is not smooth.

    Parameters
    ----------
    problem : Problem
    x : array_like
        The optimum, all parameters in their units.
    n : int
        Points across each parameter's bounds.
    max_nfev : int
        Evaluations allowed per point; 0 holds the others (:func:`cost_slices`).

    Returns
    -------
    dict
        name -> (values [parameter units], costs).
    """
    from scipy.optimize import least_squares

    z = to_unit(np.asarray(x, dtype=float))[problem._index]
    out = {}
    for k, name in enumerate(problem.free):
        others = [i for i in range(len(z)) if i != k]
        grid = np.linspace(0.0, 1.0, n)
        costs = []
        for g in grid:
            def res(zo, g=g):
                zz = z.copy()
                zz[k] = g
                zz[others] = zo
                return problem.residuals(zz)
            r0 = res(z[others])
            held = 0.5 * float(r0 @ r0)
            if max_nfev == 0 or not others:
                costs.append(held)
                continue
            sol = least_squares(res, z[others], bounds=(0.0, 1.0), diff_step=1e-2, max_nfev=max_nfev)
            costs.append(min(float(sol.cost), held))
        p = PARAMETERS[problem._index[k]]
        out[name] = (p.lower + grid * (p.upper - p.lower), np.array(costs))
    return out


def opposing_targets(problem: Problem, x, ident: dict | None = None, top: int = 2) -> dict:
    """For each target not met at ``x``, the targets that pull the parameters against it.

    At an interior optimum the pulls of the residuals balance (J^T r = 0): target i's
    pull on the parameters is g_i = r_i J_i (its row of the weighted Jacobian); the
    targets j whose g_j points most against g_i are why i cannot be met together with them.

    Parameters
    ----------
    problem : Problem
    x : array_like
        All parameters, in their units.
    ident : dict, optional
        :func:`identifiability` at ``x`` (computed if not given).
    top : int
        How many opposing targets to name.

    Returns
    -------
    dict
        target name -> [opposing target names], for the targets missed by more than
        their tolerance.
    """
    x = np.asarray(x, dtype=float)
    ident = identifiability(problem, x) if ident is None else ident
    r = problem.residuals(to_unit(x)[problem._index])
    J = ident["jacobian"] * np.array([PARAMETERS[i].upper - PARAMETERS[i].lower for i in problem._index])
    g = r[:, None] * J
    out = {}
    for i, t in enumerate(TARGETS):
        if abs(r[i]) <= 1.0 or not np.any(g[i]):
            continue
        dots = g @ g[i]
        order = [j for j in np.argsort(dots) if dots[j] < 0 and j != i][:top]
        out[t.name] = [TARGETS[j].name for j in order]
    return out


def refine(result: FitResult, profiles: dict, max_nfev: int = 400) -> FitResult | None:
    """Polish all free parameters from the lowest point of the cost profiles, if it is below
    the optimum: the global search stopped short there.

    Parameters
    ----------
    result : FitResult
    profiles : dict
        :func:`cost_profiles` at ``result.x``.
    max_nfev : int
        Evaluations allowed the polish.

    Returns
    -------
    FitResult or None
        The refined result (the seeds' optima kept, the refined one added as the best), or
        None if no profile point is below the optimum or the polish does not improve on it.
    """
    from scipy.optimize import least_squares

    problem = result.problem
    best = min(((name, vals[int(np.argmin(c))], float(np.min(c))) for name, (vals, c) in profiles.items()),
               key=lambda t: t[2])
    if best[2] >= result.cost * (1 - 1e-6):
        return None
    name, value, _ = best
    k = problem.free.index(name)
    z = to_unit(result.x)[problem._index]
    lo, hi = PARAMETERS[problem._index[k]].lower, PARAMETERS[problem._index[k]].upper
    z[k] = (value - lo) / (hi - lo)
    others = [i for i in range(len(z)) if i != k]

    def res(zo):
        zz = z.copy()
        zz[others] = zo
        return problem.residuals(zz)

    z[others] = least_squares(res, z[others], bounds=(0.0, 1.0), diff_step=1e-2, max_nfev=60).x
    sol = least_squares(problem.residuals, z, bounds=(0.0, 1.0), diff_step=1e-2, max_nfev=max_nfev)
    zb = sol.x if problem.cost(sol.x) < problem.cost(z) else z
    cost = problem.cost(zb)
    if cost >= result.cost:
        return None
    x = problem.full(zb)
    qb = problem.quantities(zb)
    return FitResult(problem=problem, seeds=result.seeds + ["refined"], optima=result.optima + [x],
                     costs=result.costs + [cost], x=x, cost=cost, residuals=problem.residuals_of(qb),
                     quantities=qb, independent_cost=result.independent_cost,
                     evaluations=result.evaluations + int(sol.nfev))
