"""The Hawker P.1127 in JSBSim and the closed form of AFIT thesis GAM/AE/68-11 (Winters, 1968).

Two pipelines, one model:

* :mod:`pyanalysis.thesis` -- the thesis's own method: the Section IV forces
  (``forces``), the closed-form derivatives (``closed_form``) in the derived,
  printed or Fortran form (``forms``), the transition
  programs of Appendices B and C (``transition_programs``), Hawker Siddeley's Table I
  (``hawker_siddeley``);
* :mod:`pyanalysis.fdm` -- the JSBSim flight-dynamics model: trim from hover to
  wing-borne flight (``trim``), linearization (``linearize``, and JSBSim's own
  ``fglinearization`` as a cross-check), the transitions flown and trimmed
  (``transition_flights``).

Shared by both: :mod:`pyanalysis.model` (the JSBSim model files, a flight
state, the aircraft's data), :mod:`pyanalysis.derivatives` (the one
:class:`Derivatives` type, its axis conversion and moment-reference shift),
:mod:`pyanalysis.stability` (the Section V quartic, roots and modes),
:mod:`pyanalysis.units`, :mod:`pyanalysis.errors`. :mod:`pyanalysis.handling` goes from
stability to control: python-control state-space models, the flying-qualities levels,
the pitch SAS. :mod:`pyanalysis.report`
writes tables, figures and the validation page; :mod:`pyanalysis.cli` holds
the command-line tools.

The public entry points import from here (lazily, so that ``import
pyanalysis`` is cheap)::

    import pyanalysis
    fdm = pyanalysis.load_fdm()                  # the P.1127 at a hover state
    d = pyanalysis.aircraft_data(fdm)
    t = pyanalysis.trim(fdm, pyanalysis.FlightState.from_airspeed(100, 5, theta_deg=5))
    pyanalysis.linearize(fdm, t.state, d)        # at the trim: an equilibrium

(linearizing at a state that is not trimmed gives the derivatives there, but no
equilibrium's roots; the README's "Load it from Python" goes on to a step response).

Imports
-------
Every module imports what it uses at its top, with three exceptions, kept lazy for
start-up time and listed here (``tests/test_package.py`` checks the rule):

* the command-line tools (:mod:`pyanalysis.cli`, and ``python -m pyanalysis``) import their pipelines inside ``main``,
  after the arguments are checked, so that ``--help`` and a bad argument answer before
  numpy, pandas or JSBSim load, and the main job imports while its flight flies in a
  forked process;
* the public names of the package and its subpackages (``__getattr__``), so that
  ``import pyanalysis`` is cheap;
* the libraries of :data:`LAZY_LIBRARIES`: each is slow to import and needed by only
  some calls of the modules that use it, which import it inside those calls.

matplotlib (about 1 s) is not among them: the figures live in modules of their own
(:mod:`pyanalysis.report.plots` and the ``*_figures`` modules, ``studies.figures``), which
import it at their top and which the tables' modules never import; the tools import them
only when they draw, so the tables and ``--no-figures`` run without it.
"""

from __future__ import annotations

import importlib

__version__ = "0.2.0"

_PUBLIC = {
    "jsbsim_root": "model", "load_fdm": "model", "apply_state": "model", "throttle_norm": "model", "aircraft_data": "model",
    "FlightState": "model", "AircraftData": "model",
    "Derivatives": "derivatives", "ControlDerivatives": "derivatives",
    "model_at": "handling.statespace", "longitudinal_model": "handling.statespace",
    "roots": "stability", "modes": "stability", "state_matrix": "stability",
    "ModelError": "errors", "TrimError": "errors",
    "trim": "fdm.trim", "linearize": "fdm.linearize", "control_derivatives": "fdm.linearize",
    "fly_accelerating": "comparison", "fly_steady": "comparison",
    "accelerating": "thesis.transition_programs", "nonaccelerating": "thesis.transition_programs", "in_form": "thesis.transition_programs",
    "FORMS": "thesis.forms",
    "closed_form_derivatives": ("thesis.closed_form", "derivatives"),
    "load_table1": "thesis.hawker_siddeley",
}

__all__ = sorted(_PUBLIC)

LAZY_LIBRARIES = {
    "control": "python-control, about 1.5 s; only the state-space models and responses need it",
    "scipy": "0.3-1 s a submodule (optimize, interpolate, io, stats); each is needed by a few functions",
    "pandas": "about 0.5 s; the model, the trims and the closed form work on numpy alone",
    "SALib": "only a Sobol' study samples and analyses with it",
    "distributed": "Dask, about 1 s; only a study run on a Dask scheduler needs it",
    "tqdm": "only a study's progress bar",
    "jsbsim": "so that `python -m pyanalysis root` and the closed form run without loading JSBSim",
}
"""The third-party libraries a module outside :mod:`pyanalysis.cli` may import inside a
function (see "Imports" above), with the reason each is kept lazy."""


def __getattr__(name):
    if name not in _PUBLIC:
        raise AttributeError(f"module 'pyanalysis' has no attribute {name!r}")
    where = _PUBLIC[name]
    module, attr = where if isinstance(where, tuple) else (where, name)
    value = getattr(importlib.import_module(f".{module}", __name__), attr)
    globals()[name] = value
    return value


def __dir__():
    return sorted(set(globals()) | set(__all__))
