"""Where the JSBSim model lives, and its XML read without loading JSBSim.

The model ships inside the package (``pyanalysis/model/jsbsim_root``, package
data found with :mod:`importlib.resources`), laid out as a JSBSim root:
``aircraft/P1127/``, ``engine/``, ``systems/``, ``scripts/``. In a checkout
those folders are the repository's own top-level ones (the package folder
links to them), so the XML is typed once and an installed copy carries it.

Every reader takes a ``root``: the package's model by default, or a user's edited
copy of ``aircraft/``, ``engine/`` and ``systems/`` (the tools' ``--root``); the
readers handed a loaded FDM read its root (:func:`root_of`). The scripts are always
the package's (:func:`script_path`).

Nothing here parses XML at import time: each reader parses on first use and
caches.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from functools import lru_cache
from importlib import resources
from pathlib import Path

import numpy as np

from ..errors import InputError, ModelFileError

__all__ = ["AIRCRAFT", "jsbsim_root", "root_of", "script_path", "xml_files", "xml_table", "declared", "clip_range",
           "nozzle_range_deg", "rpm_range_pct", "stick_range_in", "control_travel", "xml_table2d"]

AIRCRAFT = "P1127"


@lru_cache(maxsize=None)
def jsbsim_root() -> Path:
    """The JSBSim root directory of the model (holds ``aircraft/``, ``engine/``,
    ``systems/``, ``scripts/``); pass it to ``jsbsim --root``.

    Raises
    ------
    ModelError
        If the installed package lacks the model files.
    """
    root = Path(str(resources.files("pyanalysis.model") / "jsbsim_root")).resolve()
    if not (root / "aircraft" / AIRCRAFT / f"{AIRCRAFT}.xml").is_file():
        raise ModelFileError(f"the P.1127 model files are missing from {root}: reinstall the package")
    return root


def _root(root) -> Path:
    return jsbsim_root() if root is None else _resolved(root)


@lru_cache(maxsize=None)
def _resolved(root) -> Path:  # the readers below are called per table lookup: one resolve per root
    return Path(root).resolve()


def root_of(fdm) -> Path:
    """The JSBSim root a loaded FDM was loaded from, resolved: every reader of the XML that
    is handed an FDM (trim, linearization, :func:`~pyanalysis.model.apply_state`) reads the
    model it flies, the package's or a user's edited copy (``--root``).

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
    """
    return _resolved(fdm.get_root_dir())


def script_path(name: str) -> Path:
    """A JSBSim script of the package (``scripts/accel_transition.xml``, ``scripts/hover.xml``).

    The scripts are the package's whatever root flies them: JSBSim resolves the script's
    aircraft and its initialization file against the executive's root, so a user's root
    (``--root``) needs ``aircraft/``, ``engine/`` and ``systems/`` only.

    Parameters
    ----------
    name : str
        The script's file name.
    """
    return jsbsim_root() / "scripts" / name


def xml_files(root: Path | str | None = None) -> list[Path]:
    """The model's XML files that hold its data.

    Parameters
    ----------
    root : path, optional
        A JSBSim root; default :func:`jsbsim_root`.

    Returns
    -------
    list of Path
        The aircraft (the independent data set) and its aerodynamics and its systems (the
        Pegasus among them); not the zero-power placeholder engine and thruster
        (``engine/``).
    """
    root = _root(root)
    return sorted([root / "aircraft" / AIRCRAFT / f"{AIRCRAFT}.xml",
                   root / "aircraft" / AIRCRAFT / f"{AIRCRAFT}-aerodynamics.xml",
                   *(root / "systems").glob("*.xml")])


@lru_cache(maxsize=None)
def _parsed(root: Path) -> tuple:
    out = []
    for path in xml_files(root):
        try:
            out.append((path, ET.parse(path).getroot()))
        except ET.ParseError as e:  # one line naming the file and the line, as JSBSim's
            raise ModelFileError(f"the model file {path} does not parse: {e}") from None
        except OSError as e:  # a user's root (--root) without one of the model's files
            raise ModelFileError(f"the model file {path} cannot be read: {e.strerror or e}") from None
    return tuple(out)


@lru_cache(maxsize=None)
def _tables(root: Path) -> dict:
    tables = {}
    for _, tree in _parsed(root):
        for el in tree.iter():
            if el.tag not in ("function", "fcs_function"):
                continue
            name = el.get("name")
            table = el.find(".//table")
            if name is None or table is None:
                continue
            if len(table.findall("independentVar")) != 1:
                continue  # a two-dimensional table (the SAS's trim map): xml_table2d
            rows = np.array(table.findtext("tableData").split(), dtype=float).reshape(-1, 2)
            var = table.findtext("independentVar").strip()
            tables[name] = (var, rows[:, 0].copy(), rows[:, 1].copy())
    return tables


@lru_cache(maxsize=None)
def _tables2d(root: Path) -> dict:
    tables = {}
    for _, tree in _parsed(root):
        for el in tree.iter():
            if el.tag not in ("function", "fcs_function") or el.get("name") is None:
                continue
            table = el.find(".//table")
            if table is None or len(table.findall("independentVar")) != 2:
                continue
            lines = [ln.split() for ln in table.findtext("tableData").strip().splitlines() if ln.strip()]
            cols = np.array(lines[0], dtype=float)
            body = np.array(lines[1:], dtype=float)
            (row_var, col_var) = (v.text.strip() for v in table.findall("independentVar"))
            tables[el.get("name")] = (row_var, col_var, body[:, 0].copy(), cols, body[:, 1:].copy())
    return tables


def xml_table2d(name: str, root: Path | str | None = None) -> tuple:
    """A two-dimensional table of the model, by the name of its function.

    Parameters
    ----------
    name : str
        The ``<function name=...>`` or ``<fcs_function name=...>`` holding the table.
    root : path, optional
        JSBSim root; default the package's model.

    Returns
    -------
    tuple
        (row property, column property, row breakpoints, column breakpoints, values (rows, columns)).

    Raises
    ------
    KeyError
        If the model has no two-dimensional table of that name.
    """
    tables = _tables2d(_root(root))
    if name not in tables:
        raise KeyError(f"no two-dimensional table {name!r} in the model")
    return tables[name]


def xml_table(name: str, root: Path | str | None = None) -> tuple[str, np.ndarray, np.ndarray]:
    """A one-dimensional table of the model, by the name of its function.

    Parameters
    ----------
    name : str
        The ``<function name=...>`` or ``<fcs_function name=...>`` holding the table.
    root : path, optional
        A JSBSim root; default :func:`jsbsim_root`.

    Returns
    -------
    independent_var : str
        The property the table reads.
    x, y : ndarray
        Breakpoints and values. JSBSim interpolates linearly between them and
        holds the end values outside (``numpy.interp`` does the same).

    Raises
    ------
    ModelError
        If the model has no such table.
    """
    tables = _tables(_root(root))
    if name not in tables:
        raise InputError(f"no table named {name!r} in the model's XML")
    return tables[name]


def declared(name: str, root: Path | str | None = None) -> float:
    """The value of a property the model declares (``<property value="...">name``).

    Read from the XML without loading JSBSim (for checking arguments before a run).

    Parameters
    ----------
    name : str
        Property name, e.g. ``aero/a-t-per-rad``.
    root : path, optional
        A JSBSim root; default :func:`jsbsim_root`.

    Raises
    ------
    ModelError
        If the model declares no such property.
    """
    for _, tree in _parsed(_root(root)):
        for el in tree.iter("property"):
            if (el.text or "").strip() == name and el.get("value") is not None:
                return float(el.get("value"))
    raise InputError(f"the model declares no property {name!r}")


@lru_cache(maxsize=None)
def clip_range(component: str, root: Path | str | None = None) -> tuple[float, float]:
    """The ``<clipto>`` limits of a flight-control component of systems/P1127-fcs.xml.

    Parameters
    ----------
    component : str
        The component's name, e.g. ``fcs/nozzle-actuator``.
    root : path, optional
        A JSBSim root; default :func:`jsbsim_root`.
    """
    for path, tree in _parsed(_root(root)):
        for el in tree.iter():
            if el.get("name") == component and el.find("clipto") is not None:
                return float(el.findtext("clipto/min")), float(el.findtext("clipto/max"))
    raise InputError(f"no component {component!r} with clipto limits in the model's XML")


def nozzle_range_deg(root: Path | str | None = None) -> tuple[float, float]:
    """Nozzle actuator travel [deg] (systems/P1127-fcs.xml: 0 to 98.5).

    Parameters
    ----------
    root : path, optional
        A JSBSim root; default :func:`jsbsim_root`.

    Examples
    --------
    >>> nozzle_range_deg()
    (0.0, 98.5)
    """
    return clip_range("fcs/nozzle-actuator", root)


def rpm_range_pct(root: Path | str | None = None) -> tuple[float, float]:
    """Engine speed range [% of maximum] (systems/P1127-fcs.xml: 50 to 100).

    Parameters
    ----------
    root : path, optional
        A JSBSim root; default :func:`jsbsim_root`.
    """
    return clip_range("propulsion/pegasus/rpm-pct", root)


def stick_range_in(root: Path | str | None = None) -> tuple[float, float]:
    """Stick travel [in]: the ends of Fig. 10's gearing table, where the tailplane
    reaches its +12/-10 deg (systems/P1127-fcs.xml; beyond them JSBSim holds the ends).

    Parameters
    ----------
    root : path, optional
        A JSBSim root; default :func:`jsbsim_root`.
    """
    _, x, _ = xml_table("fcs/tail-incidence-rad", root)
    return float(x[0]), float(x[-1])


def control_travel(root: Path | str | None = None) -> dict:
    """Travel of each longitudinal control, read from systems/P1127-fcs.xml: ``stick_in``
    [in], ``nozzle_deg`` [deg], ``rpm_pct`` [%] -> (min, max).

    Parameters
    ----------
    root : path, optional
        A JSBSim root; default :func:`jsbsim_root`.
    """
    return {"stick_in": stick_range_in(root), "nozzle_deg": nozzle_range_deg(root), "rpm_pct": rpm_range_pct(root)}


def hover_nozzle_deg(theta_deg: float, engine_offset_deg: float | None = None,
                     root: Path | str | None = None) -> float:
    """Nozzle angle [deg] that points the thrust straight down: 90 - theta - theta_0T, the
    one place the rule is written (the FDM's hover, the thesis port's start).

    Parameters
    ----------
    theta_deg : float
        Pitch attitude [deg].
    engine_offset_deg : float, optional
        The engine's offset theta_0T [deg]; default the one declared in ``systems/Pegasus.xml``
        (a data set's own, ``AircraftData.prop("propulsion/pegasus/engine-offset-deg")``, if given).
    root : path, optional
        The JSBSim root whose ``systems/Pegasus.xml`` declares the offset; default :func:`jsbsim_root`.

    Examples
    --------
    At the transition's 6 deg attitude, with the model's engine offset of 0 deg:

    >>> hover_nozzle_deg(6.0)
    84.0
    """
    offset = declared("propulsion/pegasus/engine-offset-deg", root) if engine_offset_deg is None else engine_offset_deg
    return 90.0 - theta_deg - offset
