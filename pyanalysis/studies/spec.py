"""Study files: reading and checking a TOML study description.

A study file (``studies/*.toml``) says which inputs vary and over what, how
they are sampled, which transition is evaluated and which outputs are kept::

    [study]
    name = "thesis_recommendation"
    transition = "thesis"      # the Appendix B port (default) or "jsbsim" (flown)
    sampling = "sobol"         # "grid", "lhs" (Latin hypercube) or "sobol" (Saltelli, SALib)
    samples = 256              # sobol: base N, N (D + 2) runs; lhs: runs; grid: points per input
    seed = 11
    dataset = "independent"    # or "reconstructed", "reconstructed-fortran"
    form = "derived"           # thesis transition only: the closed form's, or "printed", "fortran"
    nozzles = "hover_balance"  # or "fixed" (pyanalysis.studies.inputs)
    window_kts = [0.5, 250.0]  # where the worst instability is sought

    [inputs]
    cg_mac = { range = [0.095, 0.145] }
    intake_x_in = { estimate = true }          # the cited bounds of the estimate
    weight_lbf = { normal = [13000.0, 200.0] } # mean, standard deviation (lhs, sobol)
    intake_z_in = { values = [-20.0, 0.0, 20.0] }   # grid only

    [outputs]
    names = ["worst_t_double_s", "stable_from_kts"]
    derivatives = ["Mw", "Mq"]  # shorthand: <D>_<axes>@<V>kt for every axes and speed
    axes = ["ac"]
    at_kts = [50, 100, 150]
    roots_at_kts = [50, 100]    # max_re@<V>kt

    [map]                       # optional: a grid over two of the inputs, the rest nominal
    x = "cg_mac"
    y = "intake_x_in"
    points = 9
    output = "worst_t_double_s"

Every mistake is a :class:`StudyFileError` with one line naming the file and
the entry, raised before any sample runs.
"""

from __future__ import annotations

import hashlib
import json
import math
import sys
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - Python 3.10
    import tomli as tomllib

from ..fdm.envelope import MAXIMUM_SPEED_KTS
from .inputs import BY_NAME, NOZZLE_PLACEMENTS
from .outputs import parse_output

__all__ = ["StudyFileError", "InputSpec", "MapSpec", "Study", "load_study", "parse_study", "SAMPLINGS",
           "TRANSITIONS"]

SAMPLINGS = ("grid", "lhs", "sobol")
TRANSITIONS = ("thesis", "jsbsim")
DATASETS = ("independent", "reconstructed", "reconstructed-fortran")

FORMS = ("derived", "printed", "fortran")
"""The thesis closed form's forms (:data:`pyanalysis.thesis.forms.FORMS`, typed here so that
reading a study file imports no model)."""


class StudyFileError(ValueError):
    """A study file that cannot be run; the message is one line."""


@dataclass(frozen=True)
class InputSpec:
    """One varied input.

    Attributes
    ----------
    name : str
        A name of :data:`pyanalysis.studies.inputs.INPUTS`.
    lower, upper : float
        Range (uniform), in the input's unit; for a normal input, mean -+ 3 sd (the grid
        and the map's extent).
    distribution : {"uniform", "normal"}
    mean, sd : float
        For a normal input.
    values : tuple of float
        Explicit grid values (grid sampling only), else empty.
    """

    name: str
    lower: float
    upper: float
    distribution: str = "uniform"
    mean: float = float("nan")
    sd: float = float("nan")
    values: tuple = ()


@dataclass(frozen=True)
class MapSpec:
    """A design map: a ``points`` x ``points`` grid over inputs ``x`` and ``y``, the others
    at the data set's values, of one output.

    Attributes
    ----------
    x, y : str
    points : int
    output : str
    """

    x: str
    y: str
    points: int
    output: str


@dataclass(frozen=True)
class Study:
    """A checked study description (fields as in the module docstring)."""

    name: str
    description: str
    transition: str
    sampling: str
    samples: int
    seed: int
    dataset: str
    nozzles: str
    window_kts: tuple
    inputs: tuple
    outputs: tuple
    map: MapSpec | None = None
    source: str = field(default="", compare=False)
    form: str = "derived"

    @property
    def input_names(self) -> list:
        return [i.name for i in self.inputs]

    def fingerprint(self) -> str:
        """A hash of everything that decides the samples and their results (not the
        description): a results folder is resumed only by the same study."""
        d = asdict(self)
        d.pop("description"), d.pop("source")
        if d["form"] == "derived":  # the default, absent from studies written before forms: same hash
            d.pop("form")
        return hashlib.sha256(json.dumps(d, sort_keys=True, default=str).encode()).hexdigest()[:16]

    def with_samples(self, n: int) -> "Study":
        """The same study with another sample count (``--samples``).

        Parameters
        ----------
        n : int
        """
        return _check_samples(replace(self, samples=n), "--samples")


_STUDY_KEYS = {"name", "description", "transition", "sampling", "samples", "seed", "dataset", "nozzles",
               "window_kts", "form"}
_INPUT_KEYS = {"range", "estimate", "normal", "values"}
_OUTPUT_KEYS = {"names", "derivatives", "axes", "at_kts", "roots_at_kts"}
_MAP_KEYS = {"x", "y", "points", "output"}


def _number(where, v):
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise StudyFileError(f"{where}: expected a finite number, got {v!r}")
    return float(v)


def _unknown(where, got, known):
    bad = sorted(set(got) - known)
    if bad:
        raise StudyFileError(f"{where}: unknown key {bad[0]!r} (expected {', '.join(sorted(known))})")


def _speed_range():
    return (0.0, MAXIMUM_SPEED_KTS)


SPEED_RANGE_KTS = (0.0, 300.0)
"""Speeds a study may ask outputs at [kt]: up to :data:`pyanalysis.fdm.envelope.MAXIMUM_SPEED_KTS`,
the fastest the model is flown (its data are incompressible; the transitions end near
240 kt, and a speed no transition reaches gives NaN)."""


def _within_limits(where, name, lo, hi):
    inp = BY_NAME[name]
    a, b = inp.limits
    if lo < a or hi > b:
        raise StudyFileError(f"{where}: [{lo:g}, {hi:g}] {inp.unit} leaves the physical limits [{a:g}, {b:g}] "
                             f"({inp.limits_why})")


def _input(name, entry) -> InputSpec:
    where = f"[inputs] {name}"
    if name not in BY_NAME:
        raise StudyFileError(f"[inputs]: unknown input {name!r} (known: {', '.join(BY_NAME)})")
    if not isinstance(entry, dict):
        raise StudyFileError(f"{where}: expected a table such as {{ range = [lo, hi] }}, got {entry!r}")
    _unknown(where, entry, _INPUT_KEYS)
    given = [k for k in ("range", "estimate", "normal", "values") if k in entry]
    if len(given) != 1:
        raise StudyFileError(f"{where}: give exactly one of range, estimate, normal, values")
    kind = given[0]
    if kind == "estimate":
        inp = BY_NAME[name]
        if entry["estimate"] is not True or inp.bounds is None:
            raise StudyFileError(f"{where}: 'estimate = true' needs an estimated input with cited bounds "
                                 f"({', '.join(n for n, i in BY_NAME.items() if i.bounds)})")
        return InputSpec(name, *inp.bounds)
    pair = entry[kind]
    if kind == "values":
        if not isinstance(pair, list) or not pair:
            raise StudyFileError(f"{where}: values must be a non-empty list of numbers")
        vals = tuple(_number(where, v) for v in pair)
        if len(set(vals)) != len(vals):
            raise StudyFileError(f"{where}: values repeat")
        _within_limits(where, name, min(vals), max(vals))
        return InputSpec(name, min(vals), max(vals), values=vals)
    if not isinstance(pair, list) or len(pair) != 2:
        raise StudyFileError(f"{where}: {kind} must be a list of two numbers")
    a, b = (_number(where, v) for v in pair)
    if kind == "range":
        if not a < b:
            raise StudyFileError(f"{where}: empty range [{a:g}, {b:g}] (the lower end must be below the upper)")
        _within_limits(where, name, a, b)
        return InputSpec(name, a, b)
    if not b > 0:
        raise StudyFileError(f"{where}: normal = [mean, sd] needs sd > 0, got {b:g}")
    _within_limits(where, name, a - 3 * b, a + 3 * b)  # the sampled +-3 sd
    return InputSpec(name, a - 3 * b, a + 3 * b, distribution="normal", mean=a, sd=b)


def _outputs(where, o) -> tuple:
    if not isinstance(o, dict):
        raise StudyFileError(f"{where}: expected a table")
    _unknown(where, o, _OUTPUT_KEYS)

    def strings(key):
        v = o.get(key, [])
        if not isinstance(v, list) or not all(isinstance(x, str) for x in v):
            raise StudyFileError(f"{where} {key}: expected a list of strings")
        return v

    def speeds(key):
        v = o.get(key, [])
        if not isinstance(v, list):
            raise StudyFileError(f"{where} {key}: expected a list of speeds in kt")
        out = [_number(f"{where} {key}", x) for x in v]
        lo, hi = SPEED_RANGE_KTS
        if any(not lo <= x <= hi for x in out):
            raise StudyFileError(f"{where} {key}: speeds must lie within {lo:g}-{hi:g} kt, the model's data")
        return out

    names = list(strings("names"))
    derivs, axes, at = strings("derivatives"), strings("axes") or ["ac"], speeds("at_kts")
    if derivs and not at:
        raise StudyFileError(f"{where}: derivatives need at_kts")
    for a in axes:
        if a not in ("cg", "ac"):
            raise StudyFileError(f"{where} axes: unknown axes {a!r} (cg or ac)")
    names += [f"{d}_{a}@{v:g}kt" for d in derivs for a in axes for v in at]
    names += [f"max_re@{v:g}kt" for v in speeds("roots_at_kts")]
    if not names:
        raise StudyFileError(f"{where}: no outputs")
    for n in names:
        try:
            parse_output(n)
        except KeyError as e:
            raise StudyFileError(f"{where}: {e.args[0]}") from None
    if len(set(names)) != len(names):
        raise StudyFileError(f"{where}: an output is asked for twice")
    return tuple(names)


def _check_samples(s: Study, where: str) -> Study:
    n = s.samples
    if isinstance(n, bool) or not isinstance(n, int) or n < 1:
        raise StudyFileError(f"{where}: samples must be a positive integer, got {n!r}")
    if s.sampling == "sobol" and n & (n - 1):
        raise StudyFileError(f"{where}: Sobol' sampling needs a power of 2 for samples (the base N), got {n}")
    if s.sampling == "grid" and n < 2 and any(not i.values for i in s.inputs):
        raise StudyFileError(f"{where}: a grid needs at least 2 points per input, got {n}")
    return s


def parse_study(text: str, source: str = "<study>") -> Study:
    """Check a study description.

    Parameters
    ----------
    text : str
        TOML.
    source : str
        The file's name, for messages.

    Returns
    -------
    Study

    Raises
    ------
    StudyFileError
        With one line naming ``source`` and the entry at fault.
    """
    try:
        return _parse(text, source)
    except StudyFileError as e:
        raise StudyFileError(f"{source}: {e}") from None


def _parse(text, source) -> Study:
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise StudyFileError(f"not valid TOML: {e}") from None
    _unknown("top level", doc, {"study", "inputs", "outputs", "map"})
    st = doc.get("study", {})
    if not isinstance(st, dict):
        raise StudyFileError("[study]: expected a table")
    _unknown("[study]", st, _STUDY_KEYS)

    def choice(key, options, default):
        v = st.get(key, default)
        if v not in options:
            raise StudyFileError(f"[study] {key}: {v!r} is not one of {', '.join(options)}")
        return v

    transition = choice("transition", TRANSITIONS, "thesis")
    sampling = choice("sampling", SAMPLINGS, "lhs")
    dataset = choice("dataset", DATASETS, "independent")
    nozzles = choice("nozzles", NOZZLE_PLACEMENTS, "hover_balance")
    form = choice("form", FORMS, "derived")
    if form != "derived" and transition != "thesis":
        raise StudyFileError(f"[study] form: {form!r} is a form of the thesis's closed form; the flown "
                             "JSBSim transition has none (transition = 'thesis' takes it)")
    seed = st.get("seed", 0)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise StudyFileError(f"[study] seed: expected a non-negative integer, got {seed!r}")
    win = st.get("window_kts", [0.0, 1.0e9])
    if not isinstance(win, list) or len(win) != 2:
        raise StudyFileError("[study] window_kts: expected [lo, hi] in kt")
    win = tuple(_number("[study] window_kts", v) for v in win)
    if not win[0] < win[1]:
        raise StudyFileError(f"[study] window_kts: empty window [{win[0]:g}, {win[1]:g}]")
    if win[1] <= SPEED_RANGE_KTS[0]:
        raise StudyFileError(f"[study] window_kts: [{win[0]:g}, {win[1]:g}] kt holds no airspeed")
    name = st.get("name", Path(source).stem)
    if not isinstance(name, str) or not name:
        raise StudyFileError("[study] name: expected a non-empty string")
    if name in (".", "..") or Path(name).name != name or "\\" in name:
        raise StudyFileError(f"[study] name: {name!r} is a path; a study's name is a plain name (its results go to "
                             "a folder of that name under --out)")

    raw = doc.get("inputs")
    if not isinstance(raw, dict) or not raw:
        raise StudyFileError("[inputs]: no inputs (a table of name = { range = [lo, hi] })")
    inputs = tuple(_input(k, v) for k, v in raw.items())
    for i in inputs:
        if i.values and sampling != "grid":
            raise StudyFileError(f"[inputs] {i.name}: values are for grid sampling, not {sampling}")
        if i.distribution == "normal" and sampling == "grid":
            raise StudyFileError(f"[inputs] {i.name}: a normal input cannot be gridded; give a range or values")
    if transition == "jsbsim":
        for i in inputs:
            if not BY_NAME[i.name].jsbsim:
                ok = ", ".join(n for n, x in BY_NAME.items() if x.jsbsim)
                raise StudyFileError(f"[inputs] {i.name}: cannot be set on the JSBSim model through its property "
                                     f"tree (transition = 'jsbsim' takes {ok}); use transition = 'thesis'")
    outputs = _outputs("[outputs]", doc.get("outputs", {}))

    mp = None
    if "map" in doc:
        m = doc["map"]
        if not isinstance(m, dict):
            raise StudyFileError("[map]: expected a table")
        _unknown("[map]", m, _MAP_KEYS)
        names = [i.name for i in inputs]
        for k in ("x", "y"):
            if m.get(k) not in names:
                raise StudyFileError(f"[map] {k}: {m.get(k)!r} is not one of the study's inputs ({', '.join(names)})")
        if m["x"] == m["y"]:
            raise StudyFileError("[map]: x and y are the same input")
        pts = m.get("points", 9)
        if isinstance(pts, bool) or not isinstance(pts, int) or not 2 <= pts <= 101:
            raise StudyFileError(f"[map] points: expected an integer from 2 to 101, got {pts!r}")
        out = m.get("output", "worst_t_double_s")
        if out not in outputs:
            raise StudyFileError(f"[map] output: {out!r} is not one of the study's outputs")
        mp = MapSpec(m["x"], m["y"], pts, out)

    s = Study(name=name, description=str(st.get("description", "")), transition=transition, sampling=sampling,
              samples=st.get("samples", 64), seed=seed, dataset=dataset, nozzles=nozzles, window_kts=win,
              inputs=inputs, outputs=outputs, map=mp, source=source, form=form)
    return _check_samples(s, "[study]")


def load_study(path) -> Study:
    """Read and check a study file.

    Parameters
    ----------
    path : path-like

    Raises
    ------
    StudyFileError
        One line: a file that cannot be read, or a mistake in it.
    """
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as e:
        raise StudyFileError(f"{path}: {e.strerror or e}") from None
    except UnicodeDecodeError:
        raise StudyFileError(f"{path}: not a text file") from None
    return parse_study(text, str(path))

