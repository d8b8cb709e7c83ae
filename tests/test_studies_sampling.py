"""pyanalysis.studies.sampling: a study's samples (grid, Latin hypercube, Saltelli).

Each design is checked against the property that defines it, verified here independently:

* Latin hypercube: in every input, each of the n equal strata of its range (of its probability,
  through scipy.stats.norm.cdf, for a normal input) holds exactly one sample; so every sample lies
  inside the bounds and each column's mean lies within (hi - lo)/(2n) of the range's middle; the
  seed fixes the design;
* grid: every combination of the inputs' points, the ends of each range included, or the values
  given;
* Saltelli's design for first-order and total Sobol' indices (Saltelli 2002/2010, as SALib lays it
  out with second order off): N blocks of D + 2 rows, A, then A with its i-th column from B for
  each i, then B;
* the counts (``sample_count``) and the design map's grid.

No bad-input test here: ``design`` takes a checked :class:`~pyanalysis.studies.spec.Study`, and a
study file's mistakes are refused by :func:`~pyanalysis.studies.spec.parse_study`
(tests/test_studies_spec.py, tests/test_cli_design_study.py).
"""

from __future__ import annotations

import numpy as np
from scipy import stats

from pyanalysis.studies import sampling as S
from pyanalysis.studies.spec import parse_study

OUTPUTS = '[outputs]\nnames = ["worst_t_double_s"]\n'


def _study(sampling, samples, inputs, seed=3, extra=""):
    return parse_study(f'[study]\nname = "t"\nsampling = "{sampling}"\nsamples = {samples}\nseed = {seed}\n'
                       f"[inputs]\n{inputs}\n{OUTPUTS}{extra}")


UNIFORM = 'cg_mac = { range = [0.095, 0.145] }\nintake_z_in = { range = [-20.0, 20.0] }\n'
NORMAL = 'weight_lbf = { normal = [13000.0, 200.0] }\n'


def _strata(u, n):
    """The stratum (0..n-1) of each value u in [0, 1]."""
    return np.minimum((u * n).astype(int), n - 1)


def test_latin_hypercube_has_one_sample_in_each_stratum_of_each_input():
    """64 samples of two uniform inputs and a normal one: in each input the strata of its range
    (or of its probability, Phi((x - mean)/sd)) are each hit exactly once; every uniform sample is
    inside its bounds; each uniform column's mean lies within (hi - lo)/(2n) of the middle (one
    point per stratum: the mean of the cells' points is within half a cell of the mean of their
    centres)."""
    n = 64
    st = _study("lhs", n, UNIFORM + NORMAL)
    x = S.design(st)
    assert x.shape == (n, 3) == (S.sample_count(st), len(st.inputs))
    for k, i in enumerate(st.inputs):
        if i.distribution == "normal":
            u = stats.norm.cdf(x[:, k], loc=i.mean, scale=i.sd)
        else:
            assert ((x[:, k] >= i.lower) & (x[:, k] <= i.upper)).all(), i.name
            u = (x[:, k] - i.lower) / (i.upper - i.lower)
            assert abs(x[:, k].mean() - 0.5 * (i.lower + i.upper)) <= (i.upper - i.lower) / (2 * n), i.name
        assert sorted(_strata(u, n)) == list(range(n)), i.name


def test_the_seed_fixes_the_design():
    """The same study gives the same samples (a sample's id names one computation on any worker);
    another seed gives others, still a Latin hypercube."""
    a, b = S.design(_study("lhs", 16, UNIFORM)), S.design(_study("lhs", 16, UNIFORM))
    assert np.array_equal(a, b)
    c = S.design(_study("lhs", 16, UNIFORM, seed=4))
    assert not np.allclose(a, c)
    assert sorted(_strata((c[:, 0] - 0.095) / 0.05, 16)) == list(range(16))


def test_the_grid_is_every_combination():
    """A grid of 3 points over the CG range and the given intake heights (-20, 0, 20): the 9
    combinations, the range's ends and middle included, the first input varying slowest."""
    st = _study("grid", 3, 'cg_mac = { range = [0.095, 0.145] }\nintake_z_in = { values = [-20.0, 0.0, 20.0] }\n')
    x = S.design(st)
    want = [(c, z) for c in (0.095, 0.12, 0.145) for z in (-20.0, 0.0, 20.0)]
    assert x.shape == (9, 2) and S.sample_count(st) == 9
    assert np.allclose(x, want, rtol=1e-12)


def test_saltelli_design_is_blocks_of_a_b_and_their_mixes():
    """Saltelli's design with N = 8, D = 3 (second order off): 8 (3 + 2) = 40 rows, in blocks of
    D + 2: A, then for each input i the row A with its i-th column taken from B, then B; every
    uniform value inside its bounds; the problem SALib is given names each input with its bounds
    ([mean, sd] and ``norm`` for a normal one)."""
    st = _study("sobol", 8, UNIFORM + NORMAL)
    D = len(st.inputs)
    x = S.design(st)
    assert x.shape == (8 * (D + 2), D) and S.sample_count(st) == 8 * (D + 2)
    for blk in x.reshape(8, D + 2, D):
        A, B = blk[0], blk[-1]
        assert not np.allclose(A, B)
        for i in range(D):
            want = A.copy()
            want[i] = B[i]
            assert np.array_equal(blk[1 + i], want)
    for k, i in enumerate(st.inputs[:2]):
        assert ((x[:, k] >= i.lower) & (x[:, k] <= i.upper)).all()
    p = S.salib_problem(st)
    assert p["num_vars"] == D and p["names"] == ["cg_mac", "intake_z_in", "weight_lbf"]
    assert p["bounds"] == [[0.095, 0.145], [-20.0, 20.0], [13000.0, 200.0]]
    assert p["dists"] == ["unif", "unif", "norm"]


def test_the_design_map_is_its_two_inputs_grid():
    """The map: points x points rows over the ``x`` and ``y`` inputs' ranges, ends included, ``x``
    varying slowest."""
    st = _study("lhs", 8, UNIFORM, extra='[map]\nx = "cg_mac"\ny = "intake_z_in"\npoints = 3\n')
    m = S.map_design(st)
    want = [(c, z) for c in (0.095, 0.12, 0.145) for z in (-20.0, 0.0, 20.0)]
    assert np.allclose(m, want, rtol=1e-12)
