"""Every thesis-given input of the JSBSim model, pinned to the number the thesis prints.

Why: most physics tests compare two copies of the same physics fed the same numbers, so
changing an XML number (the tail area, I_yy, Delta C_Dmin ...) by a few per cent went
unnoticed. Here each number is read straight from the XML (xml.etree, no JSBSim, no
pyanalysis) and compared with a value typed independently in this file:

* thesis rows: the number as AFIT GAM/AE/68-11 (Winters, 1968) prints it, with the line of
  ../shared/thesis/GAM-AE-68-11-winters-1968.txt and a short quote that must be on that
  line (test_thesis_quotes_are_on_their_lines);
* provenance rows: the estimates (and other non-thesis numbers) against the value cell of
  their row in docs/data-provenance.md, so that the page and the XML cannot drift apart;
* derivation rows: derived values recomputed from thesis numbers with their formula.

Tolerance of a row: half a unit of the last digit printed (by the thesis, or by the page for
provenance rows, or the rounding the model states for derivation rows), relative, because that
is all the printed number says. Capped at 1 % of the value: a short printed number such as
"approximately 10 deg" carries +-5 %, but the model types the printed number and has no licence
to move inside that band, and a 3 % change of any pinned value must fail
(test_a_3_percent_change_of_any_pinned_value_fails checks this for every row). A printed zero
is exact (C_Di = 0 at alpha_w = 0, EPI=0.0): absolute tolerance 1e-12.

Where the XML genuinely disagrees with a number the thesis prints (a decision recorded in
docs/errata.md, or another source preferred in docs/data-provenance.md), the row is a strict
xfail with the reason: it must keep failing, so neither side can change silently.

Units: the XML's `unit` attributes are converted (IN/FT/M, FT2/IN2/M2, SLUG*FT2/KG*M2,
LBS/KG, DEG/RAD); the Pegasus T1 table holds increments over the static 6450 lbf (the thesis
prints absolute segment values); Table A-1 prints C_D0 x 10^3; the downwash tables and the
nozzle actuator are in degrees where the Fortran uses radians; the RPM properties are in per
cent where the thesis uses fractions (.95).
"""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Callable

import pytest

ROOT = Path(__file__).resolve().parents[1]
XML_FILES = {
    "aircraft": ROOT / "aircraft" / "P1127" / "P1127.xml",
    "aerodynamics": ROOT / "aircraft" / "P1127" / "P1127-aerodynamics.xml",
    "engine": ROOT / "systems" / "Pegasus.xml",
    "fcs": ROOT / "systems" / "P1127-fcs.xml",
    "rcs": ROOT / "systems" / "P1127-rcs.xml",
    "attitude-hold": ROOT / "systems" / "P1127-attitude-hold.xml",
    "sas": ROOT / "systems" / "P1127-sas.xml",
    "lateral-fcs": ROOT / "systems" / "P1127-lateral-fcs.xml",
    "lateral-rcs": ROOT / "systems" / "P1127-lateral-rcs.xml",
    "lateral-hold": ROOT / "systems" / "P1127-lateral-hold.xml",
}
PROVENANCE = ROOT / "docs" / "data-provenance.md"
from conftest import THESIS_NAME, thesis_path  # noqa: E402  (the one finder of the thesis's text)


# --- Reading the XML ----------------------------------------------------------------------

# Unit conversion: factor to the base unit of each dimension.
_UNITS = {
    "IN": ("length", 1.0), "FT": ("length", 12.0), "M": ("length", 39.37007874015748),
    "FT2": ("area", 1.0), "IN2": ("area", 1.0 / 144.0), "M2": ("area", 10.763910416709722),
    "SLUG*FT2": ("inertia", 1.0), "KG*M2": ("inertia", 0.7375621492772656),
    "LBS": ("weight", 1.0), "KG": ("weight", 2.2046226218487757),
    "DEG": ("angle", 1.0), "RAD": ("angle", 180.0 / math.pi),
}


def convert(value: float, unit_from: str, unit_to: str) -> float:
    dim_from, f_from = _UNITS[unit_from.upper()]
    dim_to, f_to = _UNITS[unit_to.upper()]
    if dim_from != dim_to:
        raise ValueError(f"cannot convert {unit_from} to {unit_to}")
    return value * f_from / f_to


class Model:
    """The five XML files, parsed once, with lookups that fail loudly (LookupError)."""

    def __init__(self, files: dict[str, Path] = XML_FILES):
        self.roots = {k: ET.parse(p).getroot() for k, p in files.items()}
        self.aircraft = self.roots["aircraft"]

    # <property value="...">name</property>
    def property(self, name: str) -> float:
        hits = [e for r in self.roots.values() for e in r.iter("property")
                if "value" in e.attrib and (e.text or "").strip() == name]
        if len(hits) != 1:
            raise LookupError(f"<property value=...>{name}</property> declared {len(hits)} times")
        return float(hits[0].attrib["value"])

    def declared_properties(self) -> list[str]:
        return [(e.text or "").strip() for r in self.roots.values() for e in r.iter("property")
                if "value" in e.attrib]

    @staticmethod
    def _number(el: ET.Element | None, what: str, unit: str | None) -> float:
        if el is None or el.text is None:
            raise LookupError(f"{what} not found")
        value = float(el.text.strip())
        if unit is None:
            return value
        if "unit" not in el.attrib:
            raise LookupError(f"{what} has no unit attribute")
        return convert(value, el.attrib["unit"], unit)

    def metric(self, tag: str, unit: str) -> float:
        return self._number(self.aircraft.find(f"metrics/{tag}"), f"<metrics><{tag}>", unit)

    def _location(self, loc: ET.Element | None, axis: str, unit: str, what: str) -> float:
        if loc is None:
            raise LookupError(f"{what} not found")
        el = loc.find(axis)
        if el is None or el.text is None:
            raise LookupError(f"{what}/{axis} not found")
        return convert(float(el.text.strip()), loc.attrib.get("unit", "IN"), unit)

    def metric_location(self, name: str, axis: str, unit: str = "IN") -> float:
        loc = self.aircraft.find(f"metrics/location[@name='{name}']")
        return self._location(loc, axis, unit, f"<metrics><location name={name!r}>")

    def mass(self, tag: str, unit: str) -> float:
        return self._number(self.aircraft.find(f"mass_balance/{tag}"), f"<mass_balance><{tag}>", unit)

    def cg(self, axis: str, unit: str = "IN") -> float:
        loc = self.aircraft.find("mass_balance/location[@name='CG']")
        return self._location(loc, axis, unit, "<mass_balance><location name='CG'>")

    def pointmass(self, name: str) -> ET.Element:
        pm = self.aircraft.find(f"mass_balance/pointmass[@name='{name}']")
        if pm is None:
            raise LookupError(f"<pointmass name={name!r}> not found")
        return pm

    def force_location(self, force: str, axis: str, unit: str = "IN") -> float:
        f = self.aircraft.find(f"external_reactions/force[@name='{force}']")
        if f is None:
            raise LookupError(f"<force name={force!r}> not found")
        return self._location(f.find("location"), axis, unit, f"<force name={force!r}><location>")

    def force_names(self) -> list[str]:
        return [f.attrib["name"] for f in self.aircraft.findall("external_reactions/force")]

    def table(self, name: str) -> tuple[list[float], list[float]]:
        """Breakpoints and values of the one 1-D table of <function>/<fcs_function name=...>."""
        owners = [e for r in self.roots.values() for e in r.iter()
                  if e.tag in ("function", "fcs_function") and e.attrib.get("name") == name]
        if len(owners) != 1:
            raise LookupError(f"function {name!r} declared {len(owners)} times")
        tables = list(owners[0].iter("table"))
        if len(tables) != 1:
            raise LookupError(f"function {name!r} has {len(tables)} tables, expected 1")
        t = tables[0]
        if len(t.findall("independentVar")) != 1:
            raise LookupError(f"table of {name!r} is not 1-D")
        nums = [float(x) for x in (t.findtext("tableData") or "").split()]
        if not nums or len(nums) % 2:
            raise LookupError(f"table of {name!r}: {len(nums)} numbers, not pairs")
        return nums[0::2], nums[1::2]

    def table_var(self, name: str) -> str:
        owner = next(e for r in self.roots.values() for e in r.iter()
                     if e.tag in ("function", "fcs_function") and e.attrib.get("name") == name)
        return (next(owner.iter("independentVar")).text or "").strip()

    def lookup(self, name: str, x: float) -> float:
        """JSBSim's 1-D table lookup: linear between breakpoints, held beyond the ends."""
        xs, ys = self.table(name)
        if x <= xs[0]:
            return ys[0]
        if x >= xs[-1]:
            return ys[-1]
        for i in range(1, len(xs)):
            if x <= xs[i]:
                f = (x - xs[i - 1]) / (xs[i] - xs[i - 1])
                return ys[i - 1] + f * (ys[i] - ys[i - 1])
        raise AssertionError("unreachable")

    def at_breakpoint(self, name: str, x: float, tol: float) -> float:
        """The table's value at its breakpoint x (the breakpoint must be there, within tol)."""
        xs, ys = self.table(name)
        hits = [y for xi, y in zip(xs, ys) if abs(xi - x) <= tol]
        if len(hits) != 1:
            raise LookupError(f"table {name!r} has {len(hits)} breakpoints at {x} +- {tol}: {xs}")
        return hits[0]

    def clipto(self, component: str, bound: str) -> float:
        comp = [e for r in self.roots.values() for e in r.iter() if e.attrib.get("name") == component]
        if len(comp) != 1 or comp[0].find(f"clipto/{bound}") is None:
            raise LookupError(f"<clipto><{bound}> of {component!r} not found")
        return float(comp[0].findtext(f"clipto/{bound}").strip())


@lru_cache(maxsize=None)
def model() -> Model:
    return Model()


# --- Reading docs/data-provenance.md -------------------------------------------------------

NUMBER = re.compile(r"(?<![\w.^])[-+]?(?:\d{1,3}(?:,\d{3})+|\d+)(?:\.\d+)?")


@lru_cache(maxsize=None)
def provenance_rows() -> dict[str, tuple[str, str, int]]:
    """quantity -> (value cell, source cell, line number) of the page's | quantity | value | source | rows."""
    rows: dict[str, tuple[str, str, int]] = {}
    for n, line in enumerate(PROVENANCE.read_text().splitlines(), start=1):
        if not line.startswith("|") or line.startswith("|---"):
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) < 3 or cells[0] == "quantity":
            continue
        if cells[0] in rows:
            raise LookupError(f"docs/data-provenance.md: quantity {cells[0]!r} twice (lines {rows[cells[0]][2]}, {n})")
        rows[cells[0]] = (cells[1], cells[2], n)
    return rows


def provenance_number(quantity: str, index: int = 0) -> tuple[str, int]:
    """The index-th number printed in the value cell of the page's row `quantity`, as printed."""
    rows = provenance_rows()
    if quantity not in rows:
        raise LookupError(f"docs/data-provenance.md has no row {quantity!r}")
    value, _, line = rows[quantity]
    nums = NUMBER.findall(value)
    if index >= len(nums):
        raise LookupError(f"docs/data-provenance.md line {line}: value cell {value!r} has no number #{index}")
    return nums[index], line


# --- Rows -----------------------------------------------------------------------------------

CAP = 0.01  # at most 1 % of the value (see the module docstring)


def parse_printed(printed: str) -> float:
    return float(printed.replace(",", ""))


def half_unit(printed: str) -> float:
    """Half a unit of the last printed digit: "0.0753" -> 5e-5, "13,950" -> 0.5, "10" -> 0.5."""
    s = printed.replace(",", "").lstrip("+-")
    decimals = len(s.split(".")[1]) if "." in s else 0
    return 0.5 * 10.0 ** (-decimals)


@dataclass(frozen=True)
class Pin:
    id: str
    where: str                                   # what in the XML, for the message
    get: Callable[[Model], float]                # the XML's value, in `unit`
    printed: Callable[[], tuple[str, float]]     # (number as printed, scale to `unit`)
    unit: str
    source: str                                  # thesis line / page line / formula
    line: int | None = None                      # thesis line of `quotes`
    quotes: tuple[str, ...] = ()                 # fragments that must be on that thesis line
    value: float | None = None                   # expected, when not printed x scale (derivations)
    step: float | None = None                    # rounding step of `printed`, when not its last digit
    quantity: str = ""                           # docs/data-provenance.md row, for page rows
    note: str = ""
    xfail: str = ""

    def expected(self) -> tuple[float, float, str]:
        """Expected value, absolute tolerance and the tolerance's reason."""
        printed, scale = self.printed()
        expected = self.value if self.value is not None else parse_printed(printed) * scale
        if expected == 0.0:
            return 0.0, 1e-12, "a printed zero is exact"
        if self.step is not None:
            tol, reason = 0.5 * self.step, f"half the rounding step {self.step:g} of {printed!r}"
        else:
            tol = half_unit(printed) * abs(scale)
            reason = f"half a unit of the printed {printed!r}"
        if tol > CAP * abs(expected):
            tol, reason = CAP * abs(expected), f"{reason}, capped at 1 %"
        return expected, tol, reason


PINS: list[Pin] = []
ACCESSED: set[tuple[str, str]] = set()   # (kind, key) of every XML number a row reads


def _reg(kind: str, key: str) -> None:
    ACCESSED.add((kind, key))


# Getter factories: each records what it reads (for the completeness tests).
def prop(name: str, scale: float = 1.0) -> tuple[str, Callable[[Model], float]]:
    _reg("property", name)
    return f"<property>{name}", lambda m: m.property(name) * scale


def metric(tag: str, unit: str) -> tuple[str, Callable[[Model], float]]:
    _reg("metrics", tag)
    return f"<metrics><{tag}> [{unit}]", lambda m: m.metric(tag, unit)


def metric_loc(name: str, axis: str, unit: str = "IN") -> tuple[str, Callable[[Model], float]]:
    _reg("metrics", f"location:{name}:{axis}")
    return f"<metrics><location name={name}><{axis}> [{unit}]", lambda m: m.metric_location(name, axis, unit)


def mass(tag: str, unit: str) -> tuple[str, Callable[[Model], float]]:
    _reg("mass_balance", tag)
    return f"<mass_balance><{tag}> [{unit}]", lambda m: m.mass(tag, unit)


def cg(axis: str) -> tuple[str, Callable[[Model], float]]:
    _reg("mass_balance", f"location:CG:{axis}")
    return f"<mass_balance><location name=CG><{axis}> [in]", lambda m: m.cg(axis)


def force_loc(force: str, axis: str) -> tuple[str, Callable[[Model], float]]:
    _reg("force", f"{force}:{axis}")
    return f"<force name={force}><location><{axis}> [in]", lambda m: m.force_location(force, axis)


def table_at(name: str, x: float, x_tol: float, offset: float = 0.0, scale: float = 1.0):
    _reg("table", name)
    return (f"table {name} at {x:g}",
            lambda m: (m.at_breakpoint(name, x, x_tol) + offset) * scale)


def thesis(id, getter, printed, line, quotes, unit="", scale=1.0, note="", xfail=""):
    where, get = getter
    PINS.append(Pin(id=id, where=where, get=get, printed=lambda: (printed, scale), unit=unit,
                    source=f"thesis line {line}", line=line,
                    quotes=(quotes,) if isinstance(quotes, str) else tuple(quotes),
                    note=note, xfail=xfail))


def page(id, getter, quantity, index=0, unit="", scale=1.0, note="", xfail=""):
    where, get = getter

    def printed():
        number, _ = provenance_number(quantity, index)
        return number, scale

    PINS.append(Pin(id=id, where=where, get=get, printed=printed, unit=unit,
                    source=f"docs/data-provenance.md row {quantity!r} (number #{index} of its value cell)",
                    quantity=quantity, note=note, xfail=xfail))


def derived(id, getter, value, rounding, formula, unit="", lines=(), note="", xfail="", line=None, quotes=(),
            step=None):
    """value: recomputed from thesis numbers; rounding: the model's stated rounding of it
    (e.g. "104.0"), which sets the tolerance (half its last digit, or half `step` when the
    rounding is to tens, e.g. "23,640" with step=10). line/quotes: optionally, a thesis line the
    derivation's constants must be on."""
    where, get = getter
    src = f"derived: {formula}" + (f" (thesis lines {', '.join(map(str, lines))})" if lines else "")
    PINS.append(Pin(id=id, where=where, get=get, printed=lambda: (rounding, 1.0), unit=unit,
                    source=src, value=value, step=step, note=note, xfail=xfail, line=line,
                    quotes=(quotes,) if isinstance(quotes, str) else tuple(quotes)))


def combo(where: str, fn: Callable[[Model], float], reads: tuple[tuple[str, str], ...] = ()):
    for r in reads:
        _reg(*r)
    return where, fn


# Thesis numbers used in the derivations below, typed once here (with their lines).
TH = dict(
    S_w=186.0,        # 1474  "(132.1/186)"
    A=2.797,          # 1494  "(1.4)(2.797)(.765)"
    c_r=140.0,        # 1484  "56 / 140 = .4"
    c_t=56.0,         # 1484
    taper=0.4,        # 1484
    tan_le=0.84,      # 1496  "(2.1)(2.797)(0.84)"
    L_body=509.92,    # 1589  "509.92}{74}"
    l_N=144.0,        # 1755  "x_2 \doteq -.5(144)" (Datcom nose length)
    A_T=3.26,         # 1735  "A = 3.26 (Ref 2)"
    c_rT=67.0,        # 1789  "21}{67}"
    c_tT=21.0,        # 1789
    l_wt=16.663,      # 1809  "16.663}{11.41}" wing-tip quarter chord to tail quarter chord, ft
    cg_lo=0.095,      # 286   "from 0.095 to 0.145"
    cg_hi=0.145,      # 286
    T1_0=6450.0,      # 1971
    T2_0=7500.0,      # 1991
    T1_100=7100.0,    # 1977
    T1_200=7520.0,    # 1986
    T1_300=7500.0,    # 1989
    T95=13950.0,      # 684 / 2448
    rpm95=0.95,       # 686 / 2448
    rpm_span=0.45,    # 686 / 2448
    dV_rpm=0.08,      # 688 / 2449 "RPMV=RPMX-(0.08*V)/423."
    V_rpm=423.0,      # 688 / 2449
    F_I=200.0,        # 418
)
G0 = 32.174  # standard gravity, the model's W/g (the Fortran's 32.2 is its own rounding)


def _b_in() -> float:
    return math.sqrt(TH["A"] * TH["S_w"]) * 12.0


def _mac() -> float:
    l = TH["taper"]  # noqa: E741
    return 2.0 / 3.0 * TH["c_r"] * (1 + l + l * l) / (1 + l)


def _mac_le_x() -> float:
    l = TH["taper"]  # noqa: E741
    return (_b_in() / 6.0) * (1 + 2 * l) / (1 + l) * TH["tan_le"]


def _cg_x() -> float:
    return _mac_le_x() + 0.5 * (TH["cg_lo"] + TH["cg_hi"]) * _mac()


def _tail_ac_x() -> float:
    return (_b_in() / 2.0) * TH["tan_le"] + TH["c_t"] / 4.0 + TH["l_wt"] * 12.0


def _dT1(V: float) -> float:
    """Appendix B's cold-stream increment over 6450 lbf (C1-C3 by continuity, C4 = C3)."""
    c1 = (TH["T1_100"] - TH["T1_0"]) / 100.0
    c2 = (TH["T1_200"] - TH["T1_100"]) / 100.0
    c3 = (TH["T1_300"] - TH["T1_200"]) / 100.0
    if V <= 100.0:
        return c1 * V
    if V <= 200.0:
        return TH["T1_100"] - TH["T1_0"] + c2 * (V - 100.0)
    if V <= 300.0:
        return TH["T1_200"] - TH["T1_0"] + c3 * (V - 200.0)
    return TH["T1_300"] - TH["T1_0"] + c3 * (V - 300.0)


def _c5() -> float:
    """Least-squares hot-stream slope: T1(V) + 7500 + C5 V fits Sec. III's 13950 + s V over
    0-423 ft/s, s = 0.08 T.95/(0.45 x 423). C5 = s - int(dT1 V dV)/int(V^2 dV); the integrand is
    quadratic on each segment, so Simpson's rule per segment is exact."""
    s = TH["dV_rpm"] * TH["T95"] / (TH["rpm_span"] * TH["V_rpm"])
    edges = [0.0, 100.0, 200.0, 300.0, TH["V_rpm"]]
    num = 0.0
    for a, b in zip(edges, edges[1:]):
        f = lambda v: _dT1(v) * v  # noqa: E731
        num += (b - a) / 6.0 * (f(a) + 4 * f((a + b) / 2) + f(b))
    return s - num / (TH["V_rpm"] ** 3 / 3.0)


def _hover_h_T1(h: float, l_N: float = 60.0, spacing: float = 50.0) -> float:
    """Cold-nozzle station from the hover moment balance at 95 %, nozzles vertical, puffers 0:
    T1 (h - h_T1) + T2 (h - h_T1 - spacing) = F_I (l_N + h)."""
    T1, T2 = TH["T1_0"], TH["T2_0"]
    return h - (TH["F_I"] * (l_N + h) + T2 * spacing) / (T1 + T2)


# ===== Geometry (<metrics>) =====
thesis("S_w-wing-area", metric("wingarea", "FT2"), "186", 1474, "132.1/186", "ft^2",
       note="also Sec. III S_e/S_w = .71 (line 1421)")
thesis("A-aspect-ratio-from-span", combo("<metrics> wingspan^2/wingarea",
       lambda m: m.metric("wingspan", "FT") ** 2 / m.metric("wingarea", "FT2"),
       (("metrics", "wingspan"),)), "2.797", 1494, "(1.4)(2.797)(.765)",
       note="the XML has the span, not A")
derived("b-span", metric("wingspan", "FT"), _b_in() / 12.0, "22.81", "b = sqrt(A S_w)", "ft", (1494, 1474))
thesis("i_w-wing-incidence", metric("wing_incidence", "DEG"), "1.75", 1725, "constant incidence of 1.75", "deg")
derived("MAC-chord", metric("chord", "IN"), _mac(), "104.0",
        "c = (2/3) c_r (1 + l + l^2)/(1 + l), c_r = 140 in, l = 0.4", "in", (1484,))
thesis("c_r-wing-root-chord", prop("geometry/wing-root-chord-in"), "140", 1484, "56 / 140 = .4", "in")
thesis("lambda-wing-taper", prop("geometry/wing-taper-ratio"), ".4", 1484, "56 / 140 = .4")
thesis("tan_LE-wing-sweep", prop("geometry/wing-tan-le-sweep"), "0.84", 1496, "(2.1)(2.797)(0.84) = 4.95",
       note="also 'tan LE/beta = .84' (line 1763)")
thesis("L-fuselage-length", prop("geometry/fuselage-length-in"), "509.92", 1589, "509.92}{74}", "in")
thesis("h_nWB-AERORP-x", metric_loc("AERORP", "x"), "68", 1783, "h_{nWB} 68 in", "in")
thesis("h_nWB-AERORP-x-in-ft", metric_loc("AERORP", "x", "FT"), "5.65", 1783, "68 in = 5.65 ft", "ft",
       xfail="thesis-internal: 68 in is 5.667 ft, not the printed 5.65 ft (67.8 in); the XML keeps 68 in")
thesis("h_nWB-fraction-of-MAC", combo(
    "(AERORP x - MAC LE x)/chord, MAC LE from wingspan and geometry/wing-tan-le-sweep",
    lambda m: (m.metric_location("AERORP", "x") - (m.metric("wingspan", "IN") / 6.0)
               * (1 + 2 * m.property("geometry/wing-taper-ratio")) / (1 + m.property("geometry/wing-taper-ratio"))
               * m.property("geometry/wing-tan-le-sweep")) / m.metric("chord", "IN")),
    ".1775", 1783, ".1775 \\bar{c}",
    xfail="the XML's h_nWB 68 in, MAC 104.0 in and MAC leading edge 49.27 in give 0.1801 MAC, "
          "the thesis prints .1775 (1.5 % apart); docs/data-provenance.md states 0.18 and keeps 68 in")
derived("S_T-tail-area", metric("htailarea", "FT2"),
        (TH["A_T"] * (TH["c_rT"] + TH["c_tT"]) / 2.0) * ((TH["c_rT"] + TH["c_tT"]) / 2.0) / 144.0, "43.83",
        "b_T = A_T (c_r + c_t)/2, S_T = b_T (c_r + c_t)/2 with A_T = 3.26, chords 67, 21 in", "ft^2", (1735, 1789))
page("S_T-tail-area-page", metric("htailarea", "FT2"), "tail area S_T", unit="ft^2")
thesis("c_rT-tail-root-chord", prop("geometry/htail-root-chord-in"), "67", 1789, "\\frac{21}{67} = .314", "in")
thesis("c_tT-tail-tip-chord", prop("geometry/htail-tip-chord-in"), "21", 1789, "\\frac{21}{67} = .314", "in")
thesis("A_T-implied-by-the-XML-S_T-and-chords", combo(
    "<metrics><htailarea> / ((c_rT + c_tT)/2)^2 with geometry/htail-*-chord-in",
    lambda m: m.metric("htailarea", "IN2") / ((m.property("geometry/htail-root-chord-in")
                                               + m.property("geometry/htail-tip-chord-in")) / 2.0) ** 2),
    "3.26", 1735, "A = 3.26", note="S_T = b_T c_mean and b_T = A_T c_mean: the tail aspect ratio of Ref 2")
derived("htailarm", metric("htailarm", "IN"), round(_tail_ac_x(), 1) - round(_cg_x(), 2), "267.15",
        "h_T - h of the rounded stations 328.9 - 61.75 (derivations below); informational in JSBSim", "in")
page("htailarm-page", metric("htailarm", "IN"), "htailarm", unit="in")
page("AERORP-z-estimate", metric_loc("AERORP", "z"), "AERORP z (z_WB)", unit="in")
page("AERORP-y", metric_loc("AERORP", "y"), "VRP", 1, unit="in", note="on the centreline, as the VRP")
page("EYEPOINT-x", metric_loc("EYEPOINT", "x"), "EYEPOINT", 0, unit="in")
page("EYEPOINT-z", metric_loc("EYEPOINT", "z"), "EYEPOINT", 2, unit="in")
page("VRP-x", metric_loc("VRP", "x"), "VRP", 0, unit="in")
page("VRP-z", metric_loc("VRP", "z"), "VRP", 2, unit="in")

# ===== Aerodynamics =====
thesis("a_WB-flaps0", prop("aero/a-wb-flaps0-per-rad"), "3.35", 1476, "a_{WB} = 3.35", "1/rad")
thesis("a_WB-flaps50", prop("aero/a-wb-flaps50-per-rad"), "3.30", 1532, "= 3.30", "1/rad",
       note="Fortran App. B: AWB=3.30 (line 1937)")
thesis("C_L0-flaps50", prop("aero/cl0-flaps50"), "0.331", 1935, "CLWB=ALPHA*AWB+0.331")
thesis("C_Lmax-flaps0", prop("aero/clmax-flaps0"), ".78", 1516, "(C_{LMAX})_{WB} \\doteq .78")
thesis("C_Lmax-flaps50", prop("aero/clmax-flaps50"), "1.042", 1563, ".78 + .262 = 1.042")
thesis("alpha_max-flaps50", prop("aero/alpha-max-flaps50-rad"), "0.2090", 1922, "IF(ALPHA.LE.0.2090", "rad",
       note="the trim branch (line 2008) tests +-0.2090 instead; the model follows line 1922")
thesis("alpha_min-flaps50", prop("aero/alpha-min-flaps50-rad"), "-0.1395", 1922, "ALPHA.GE.-0.1395)", "rad")
thesis("dC_Dmin-flaps50", prop("aero/dcd-min-flaps50"), ".060", 1679, "= .054 + .00625 = .060",
       note="also (C_D0)ave = .060 + .010 (line 1681)")
thesis("C_Mac-flaps50", prop("aero/cm-ac-flaps50"), "-0.0753", 1936, "CMO=-0.0753",
       note="Table A-4 from alpha_w = 7 deg (line 1718); constant about the a.c., docs/errata.md E8")
thesis("a_T-tail-slope", prop("aero/a-t-per-rad"), "3.26", 1741, "C_{L\\alpha} = 3.26", "1/rad",
       note="Fortran AT=3.26 (line 1938)")
thesis("a_T-tail-slope-fortran", prop("aero/a-t-per-rad"), "3.26", 1938, "AT=3.26", "1/rad")
thesis("eps_max", prop("aero/downwash-eps-max-deg"), "10", 387, "approximately 10°", "deg")
thesis("deda-conventional", prop("aero/downwash-deda-conventional"), "0.39", 1962, "(0.39+(0.61/0.523)*DELJ)",
       note="App. A's Datcom value 0.42 at alpha = 3 deg is the alternative, docs/errata.md E7")

# Table A-1, C_D0 x 10^3, last column, against V (ft/s).
TABLE_A1 = [(10, "13.45", 1603), (20, "10.84", 1604), (30, "10.29", 1605), (40, "9.83", 1606),
            (50, "9.31", 1607), (60, "9.07", 1608), (70, "8.79", 1609), (80, "8.57", 1610),
            (90, "8.56", 1611), (100, "8.31", 1612), (125, "8.06", 1613), (150, "7.82", 1614),
            (200, "7.55", 1615), (300, "6.59", 1616)]
for V, cd0, ln in TABLE_A1:
    thesis(f"TableA1-C_D0-V{V}", table_at("aero/cd0-wb", V, 0.5 * 1), cd0, ln, (f"{V}\t", cd0),
           scale=1e-3, note="printed x 10^3 (column 'C_DO x 10^3')")

# Tables A-2 (flaps up) and A-3 (flaps 50), column C_Di, against alpha_w (deg); the XML mirrors
# them for negative alpha_w (C_L = a_WB alpha_w of a symmetric section).
TABLE_A2 = [(0, "0", 1653), (2, ".00156", 1654), (4, ".00612", 1655), (6, ".01395", 1656),
            (8, ".0398", 1657), (10, ".0640", 1658), (12, ".0908", 1659), (14, ".1367", 1660),
            (15.4, ".1656", 1661)]
TABLE_A3 = [(0, "0", 1700), (2, ".0015", 1701), (4, ".0064", 1702), (6, ".0136", 1703),
            (8, ".0342", 1704), (10, ".0528", 1705), (12, ".0793", 1706), (14, ".1107", 1707),
            (16, ".152", 1708), (18, ".196", 1709)]
for fname, tab, label in (("aero/cdi-wb-flaps0", TABLE_A2, "TableA2"), ("aero/cdi-wb-flaps50", TABLE_A3, "TableA3")):
    for a, cdi, ln in tab:
        signs = (1,) if a == 0 else (1, -1)
        for sgn in signs:
            note = "mirrored (negative alpha_w)" if sgn < 0 else ""
            if label == "TableA3" and a == 10:
                note += "; the row's C_L^2/(pi A) is OCR'd .0878 for .0378, C_Di .0528 is right (docs/errata.md E13)"
            thesis(f"{label}-C_Di-alpha{'m' if sgn < 0 else ''}{a:g}", table_at(fname, sgn * a, 0.05),
                   cdi, ln, (f"{a:g}\t", f"\t{cdi}\t"), note=note)

# Downwash schedules (Appendix B accelerating, Appendix C nonaccelerating). The XML's tables are in
# degrees of nozzle angle: breakpoints 30, 60, 90 deg as the Fortran comments state them.
DW = {
    "accel-eps0": "aero/downwash-eps0-norm-accel",
    "accel-deda": "aero/downwash-deda-shape-accel",
    "steady-eps0": "aero/downwash-eps0-norm-steady",
    "steady-deda": "aero/downwash-deda-shape-steady",
    "conv-weight": "aero/downwash-conventional-weight",
}
DW_BREAKPOINTS = {  # expected breakpoints of each table (deg); the thesis angle each stands for
    "accel-eps0": [0, 30, 60, 60, 98.5],
    "accel-deda": [0, 30, 60, 60, 98.5],
    "steady-eps0": [0, 30, 60, 90, 98.5],
    "steady-deda": [0, 30, 60, 90, 98.5],
    "conv-weight": [0, 30, 98.5],
}
DW_QUOTES = {30: (1948, "AT DELJ=30 DEG"), 60: (1947, "60 DEG."), 90: (1949, "FROM DELJ= 90 DEG")}
DW_QUOTES_C = {30: (2355, "30 DEG"), 60: (2337, "= 60 DEG"), 90: (2336, "DELJ = 90 DEG")}
for key, fname in DW.items():
    for i, bp in enumerate(DW_BREAKPOINTS[key]):
        if bp not in (30, 60, 90):
            continue
        _reg("table", fname)
        ln, q = (DW_QUOTES_C if key.startswith("steady") else DW_QUOTES)[bp]
        step = i > 0 and DW_BREAKPOINTS[key][i - 1] == bp
        thesis(f"downwash-{key}-breakpoint{i}-{bp}deg",
               (f"table {fname} breakpoint #{i} [deg]", lambda m, f=fname, i=i: m.table(f)[0][i]),
               str(bp), ln, q, "deg",
               note="the step just above 60 deg (60.01): eps_0 and d eps/d alpha jump there "
                    "(statements 22, 23)" if step else "")
# The Fortran's radian literals: 0.523 and 1.046 are truncated, not rounded (E4).
thesis("downwash-30deg-in-rad-0.523", combo("breakpoint 30 deg of aero/downwash-eps0-norm-accel, in rad",
       lambda m: math.radians(m.table(DW["accel-eps0"])[0][1])), "0.523", 1954, "IF(DELJ.LE.0.523)", "rad",
       xfail="docs/errata.md E4: 0.523 rad is 29.97 deg; the XML's 30 deg is 0.5236 rad, 1.2 units of the "
             "printed last digit away; decision: 30 deg, as the comments say")
thesis("downwash-60deg-in-rad-1.046", combo("breakpoint 60 deg of aero/downwash-eps0-norm-accel, in rad",
       lambda m: math.radians(m.table(DW["accel-eps0"])[0][2])), "1.046", 1952, "IF(DELJ.GT.1.046)", "rad",
       xfail="docs/errata.md E4: 1.046 rad is 59.93 deg; the XML's 60 deg is 1.0472 rad; decision: 60 deg")
thesis("downwash-90deg-in-rad-1.57", combo("breakpoint 90 deg of aero/downwash-eps0-norm-steady, in rad",
       lambda m: math.radians(m.table(DW["steady-eps0"])[0][3])), "1.57", 2349, "EPI=(1.57-DELJ)/0.523*EPIO", "rad")


def _eps0(m: Model, which: str, d: float) -> float:
    return m.lookup(DW[f"{which}-eps0"], d)


def _deda(m: Model, which: str, d: float) -> float:
    """d eps/d alpha as the XML composes it: shape + conventional value x its weight."""
    return (m.lookup(DW[f"{which}-deda"], d)
            + m.property("aero/downwash-deda-conventional") * m.lookup(DW["conv-weight"], d))


# (schedule, quantity, nozzle deg, expected as printed, line, quote, note, xfail)
DW_VALUES = [
    ("accel", "eps0", 0, "0", 1961, "EPI=(DELJ/0.523)*EPIO", "", ""),
    ("accel", "eps0", 30, "1.0", 1958, "EPI=(0.5+0.5*((1.046-DELJ)/0.523))*EPIO",
     "0.5 + 0.5 at 30 deg; statement 20 (DELJ/0.523) also gives 1", ""),
    ("accel", "eps0", 60, "0.5", 1958, "EPI=(0.5+0.5*",
     "statement 23 at 60 deg; the comment (line 1946-1948) says 'zero until 60 deg', the program jumps to 0.5", ""),
    ("accel", "eps0", 60.01, "0.0", 1955, "EPI=0.0", "", ""),
    ("accel", "eps0", 90, "0.0", 1955, "EPI=0.0", "", ""),
    ("accel", "deda", 0, "0.39", 1962, "0.39+(0.61/0.523)*DELJ", "", ""),
    ("accel", "deda", 30, "1.00", 1962, "0.39+(0.61/0.523)*DELJ", "0.39 + 0.61 at DELJ = 0.523", ""),
    ("accel", "deda", 60, "0.5", 1959, "ALPHAT=(0.5-((1.046-DELJ)/0.523)*0.5)*ALPHA",
     "1 - 0.5 at 60 deg", ""),
    ("accel", "deda", 60.01, "0", 1949, "IS ZERO FROM DELJ= 90 DEG",
     "the comment and Sec. VI; statement 22 (ALPHAT=0.0) means 1 (docs/errata.md E5)", ""),
    ("accel", "deda", 90, "0", 1949, "IS ZERO FROM DELJ= 90 DEG", "docs/errata.md E5", ""),
    ("accel", "deda", 90, "1.0", 1956, "ALPHAT=0.0", "statement 22: (1 - d eps/d alpha) alpha = 0",
     "docs/errata.md E5: statement 22 sets ALPHAT=0, i.e. d eps/d alpha = 1 above 60 deg; the XML "
     "follows the comment and Sec. VI (0)"),
    ("steady", "eps0", 0, "0", 2356, "DECREASED LINEARLY TO ZERO AS THE NOZZLE ANGLE GOES TO ZERO",
     "the comment and Sec. III; statement 20 has a 0.1 floor (docs/errata.md E6)", ""),
    ("steady", "eps0", 0, "0.1", 2359, "EPI=(0.1+0.9*(DELJ/0.523))*EPIO", "",
     "docs/errata.md E6: statement 20 gives 0.1 eps_max at delta_j = 0; the XML follows the comment (0)"),
    ("steady", "eps0", 30, "1.0", 2359, "EPI=(0.1+0.9*(DELJ/0.523))*EPIO", "0.1 + 0.9 at DELJ = 0.523", ""),
    ("steady", "eps0", 60, "1.0", 2352, "EPI=EPIO", "", ""),
    ("steady", "eps0", 90, "0", 2349, "EPI=(1.57-DELJ)/0.523*EPIO", "", ""),
    ("steady", "deda", 0, "0.39", 2360, "0.39+(0.61/0.523)*DELJ", "", ""),
    ("steady", "deda", 30, "1.00", 2360, "0.39+(0.61/0.523)*DELJ", "0.39 + 0.61", ""),
    ("steady", "deda", 60, "1.0", 2353, "ALPHAT=0.0", "(1 - d eps/d alpha) alpha = 0", ""),
    ("steady", "deda", 90, "0", 2350, "ALPHAT=(DELJ-1.046)/0.523*ALPHA",
     "1 - (1.57 - 1.046)/0.523 = -0.002, zero to the literals' precision (comment line 2336)", ""),
]
for which, qty, d, printed, ln, q, note, xf in DW_VALUES:
    fn = _eps0 if qty == "eps0" else _deda
    thesis(f"downwash-{which}-{qty}{'-fortran' if xf else ''}-at{d:g}deg",
           combo(f"{which} {'eps_0/eps_max' if qty == 'eps0' else 'd eps/d alpha'} at {d:g} deg (XML tables)",
                 lambda m, fn=fn, w=which, d=d: fn(m, w, d)),
           printed, ln, q, note=note, xfail=xf)
page("downwash-tables-end-at-nozzle-travel",
     combo("last breakpoint of every downwash table [deg]",
           lambda m: max(m.table(f)[0][-1] for f in DW.values()) if len({m.table(f)[0][-1] for f in DW.values()}) == 1
           else float("nan")), "nozzle travel", 1, unit="deg",
     note="the tables hold their end values beyond the last breakpoint; it must be the nozzle travel")

# ===== Mass and balance =====
page("W-weight-estimate", mass("emptywt", "LBS"), "weight W", unit="lb")
page("I_yy-estimate", mass("iyy", "SLUG*FT2"), "I_yy", unit="slug ft^2")
derived("I_yy-radius-of-gyration", mass("iyy", "SLUG*FT2"),
        13000.0 / G0 * (0.36 * TH["L_body"] / 12.0 / 2.0) ** 2, "23,640",
        "m (0.36 L/2)^2, m = 13,000 lb / 32.174, L = 509.92 in", "slug ft^2", (1589,), step=10.0)
page("I_xx-estimate", mass("ixx", "SLUG*FT2"), "I_xx", unit="slug ft^2")
derived("I_xx-radius-of-gyration", mass("ixx", "SLUG*FT2"),
        13000.0 / G0 * (0.28 * _b_in() / 12.0 / 2.0) ** 2, "4,120", "m (0.28 b/2)^2, b = sqrt(A S_w)", "slug ft^2",
        step=10.0)
page("I_zz-estimate", mass("izz", "SLUG*FT2"), "I_zz", unit="slug ft^2")
derived("I_zz-flat-body", combo("<mass_balance> izz - ixx - iyy",
        lambda m: m.mass("izz", "SLUG*FT2") - m.mass("ixx", "SLUG*FT2") - m.mass("iyy", "SLUG*FT2")),
        0.0, "0", "I_zz = I_xx + I_yy", "slug ft^2")
for tag in ("ixy", "ixz", "iyz"):
    derived(f"{tag}-symmetric", mass(tag, "SLUG*FT2"), 0.0, "0",
            "products of inertia zero (symmetric aircraft, longitudinal model)", "slug ft^2")
page("CG-x-estimate", cg("x"), "CG x (h)", unit="in")
derived("CG-x-0.12-MAC", cg("x"), _cg_x(), "61.75",
        "MAC LE + 0.12 c, 0.12 = middle of 0.095-0.145 MAC; MAC LE = (b/6)(1+2l)/(1+l) tan(LE)", "in",
        (286, 1484, 1496))
page("CG-z-estimate", cg("z"), "CG z", unit="in")
derived("CG-y", cg("y"), 0.0, "0", "on the plane of symmetry", "in")
_reg("mass_balance", "pointmass:ballast")
page("ballast-weight", ("<pointmass name=ballast><weight> [lb]",
                        lambda m: convert(float(m.pointmass("ballast").findtext("weight")),
                                          m.pointmass("ballast").find("weight").attrib["unit"], "LBS")),
     "ballast point mass", 0, unit="lb")
derived("ballast-at-CG", combo("<pointmass name=ballast> x - CG x [in]",
        lambda m: float(m.pointmass("ballast").findtext("location/x")) - m.cg("x")),
        0.0, "0", "the ballast sits at the CG", "in")

# ===== Stations of the forces (<external_reactions>) =====
for f in ("cold-nozzle-x", "cold-nozzle-z"):
    page(f"h_T1-{f}-estimate", force_loc(f, "x"), "cold (front) nozzles h_T1", unit="in")
    derived(f"h_T1-{f}-hover-balance", force_loc(f, "x"), _hover_h_T1(_cg_x()), "33.12",
            "T1 (h - h_T1) + T2 (h - h_T1 - 50) = F_I (l_N + h), T1 6450, T2 7500, F_I 200, l_N 60, h 61.75",
            "in", (1971, 1991, 418))
for f in ("hot-nozzle-x", "hot-nozzle-z"):
    page(f"h_T2-{f}-estimate", force_loc(f, "x"), "hot (rear) nozzles h_T2", unit="in")
    derived(f"h_T2-{f}-spacing", force_loc(f, "x"), _hover_h_T1(_cg_x()) + 50.0, "83.12",
            "h_T1 + 50 in nozzle spacing", "in")
for f in ("cold-nozzle-x", "cold-nozzle-z", "hot-nozzle-x", "hot-nozzle-z"):
    page(f"nozzle-height-{f}", force_loc(f, "z"), "nozzle heights", 0, unit="in")
for f in ("intake-momentum-x", "intake-momentum-z", "intake-jet-induced"):
    page(f"intake-station-{f}", force_loc(f, "x"), "intake (F_u, F_w, F_I)", 0, unit="in")
    page(f"intake-height-{f}", force_loc(f, "z"), "CG z", unit="in", note="at the CG height (z_e = 0)")
page("h_R2-nose-puffer-estimate", force_loc("nose-puffer", "x"), "nose puffer h_R2", unit="in")
derived("h_R2-nose-puffer-nose-cone", force_loc("nose-puffer", "x"), -TH["l_N"] + 14.0, "-130",
        "14 in aft of the nose at -l_N = -144 in", "in", (1755,))
page("h_R1-tail-puffer-estimate", force_loc("tail-puffer", "x"), "tail puffer h_R1", unit="in")
derived("h_R1-tail-puffer-tail-cone", force_loc("tail-puffer", "x"), -TH["l_N"] + TH["L_body"] - 16.0, "350",
        "16 in ahead of the fuselage end at -144 + 509.92 in", "in", (1755, 1589))
for f in ("nose-puffer", "tail-puffer"):
    page(f"puffer-height-{f}", force_loc(f, "z"), "CG z", unit="in", note="at the CG height")
for f in ("tail-lift-x", "tail-lift-z"):
    page(f"h_T-{f}-page", force_loc(f, "x"), "tail a.c. h_T", unit="in")
    derived(f"h_T-{f}-downwash-geometry", force_loc(f, "x"), _tail_ac_x(), "328.9",
            "(b/2) tan(LE) + c_t/4 + 16.663 ft (App. A '2 l_T/b = 16.663/11.41'), b = sqrt(A S_w)", "in",
            (1809, 1484, 1496),
            note="with the printed b/2 = 11.41 ft instead of sqrt(A S_w)/2 = 11.404 ft it is 328.97 in")
    page(f"z_T-{f}-estimate", force_loc(f, "z"), "tail a.c. height z_T", unit="in")

# ===== Pegasus =====
thesis("T1-static-95pct", prop("propulsion/pegasus/thrust-cold-ref-static-lbf"), "6450", 1971, "T1=6450.+C1*V", "lbf")
thesis("T2-static-95pct", prop("propulsion/pegasus/thrust-hot-ref-static-lbf"), "7500", 1991, "T2=7500.+C5*V", "lbf")
thesis("T95-total-static", combo("thrust-cold-ref-static + thrust-hot-ref-static",
       lambda m: m.property("propulsion/pegasus/thrust-cold-ref-static-lbf")
       + m.property("propulsion/pegasus/thrust-hot-ref-static-lbf")), "13,950", 684, "[13,950 - (T_1 + T_2)]", "lbf",
       note="Fortran App. C: RPMX=0.95-((13950.-TT)*0.45)/13950. (line 2448)")
_T1TAB = "propulsion/pegasus/thrust-cold-ref-lbf"
thesis("T1-at-V0", table_at(_T1TAB, 0.0, 0.5, offset=6450.0), "6450", 1971, "T1=6450.+C1*V", "lbf",
       note="XML table holds the increment over 6450 lbf")
thesis("T1-at-V100", combo("6450 + table thrust-cold-ref at 100 ft/s", lambda m: m.property(
       "propulsion/pegasus/thrust-cold-ref-static-lbf") + m.at_breakpoint(_T1TAB, 100.0, 0.5), (("table", _T1TAB),)),
       "7100", 1977, "T1=7100.+C2*(V-100.)", "lbf")
thesis("T1-at-V200", combo("6450 + table thrust-cold-ref at 200 ft/s", lambda m: m.property(
       "propulsion/pegasus/thrust-cold-ref-static-lbf") + m.at_breakpoint(_T1TAB, 200.0, 0.5)),
       "7520", 1986, "T1=7520.+C3*(V-200.)", "lbf")
thesis("T1-at-V300", combo("6450 + table thrust-cold-ref at 300 ft/s", lambda m: m.property(
       "propulsion/pegasus/thrust-cold-ref-static-lbf") + m.at_breakpoint(_T1TAB, 300.0, 0.5)),
       "7500", 1989, "T1=7500.+C4*(V-300.)", "lbf", note="C3 < 0 as printed, docs/errata.md E9")
for i, (bp, ln, q) in enumerate([(0, 1971, "T1=6450.+C1*V"), (100, 1970, "IF(V.GT.100.)"),
                                 (200, 1976, "IF(V.GT.200.)"), (300, 1989, "(V-300.)")]):
    thesis(f"T1-breakpoint{i}-V{bp}", (f"table {_T1TAB} breakpoint #{i} [ft/s]",
           lambda m, i=i: m.table(_T1TAB)[0][i]), str(bp), ln, q, "ft/s",
           note="line 1985 prints 'IF(V.GT.3CC.)' (OCR of 300.)" if bp == 300 else "")
for i, (name, idx, lo, hi) in enumerate([("C1", 0, 0, 1), ("C2", 1, 1, 2), ("C3", 2, 2, 3)]):
    page(f"T1-slope-{name}", combo(f"slope of table {_T1TAB} between breakpoints #{lo} and #{hi}",
         lambda m, lo=lo, hi=hi: (m.table(_T1TAB)[1][hi] - m.table(_T1TAB)[1][lo])
         / (m.table(_T1TAB)[0][hi] - m.table(_T1TAB)[0][lo])), "T1 slopes C1, C2, C3", idx, unit="lbf/(ft/s)")
page("T1-slope-C4-above-300", combo(f"slope of table {_T1TAB} between its last two breakpoints",
     lambda m: (m.table(_T1TAB)[1][-1] - m.table(_T1TAB)[1][-2]) / (m.table(_T1TAB)[0][-1] - m.table(_T1TAB)[0][-2])),
     "T1 slope above 300 ft/s C4", 0, unit="lbf/(ft/s)")
page("T1-table-end-600", (f"table {_T1TAB} last breakpoint [ft/s]", lambda m: m.table(_T1TAB)[0][-1]),
     "T1 slope above 300 ft/s C4", 1, unit="ft/s")
page("C5-hot-slope-estimate", prop("propulsion/pegasus/thrust-hot-speed-slope-lbf_fps"), "T2 slope C5",
     unit="lbf/(ft/s)")
derived("C5-least-squares", prop("propulsion/pegasus/thrust-hot-speed-slope-lbf_fps"), _c5(), "2.374",
        "least squares of T1(V) + 7500 + C5 V on 13950 + 0.08 x 13950/(0.45 x 423) V over 0-423 ft/s",
        "lbf/(ft/s)", (688, 2449, 1971, 1977, 1986, 1989), line=2449, quotes="RPMV=RPMX-(0.08*V)/423.",
        note="the XML encodes the RPM law's 0.08/423 only through C5")
thesis("RPM-ref-0.95", prop("propulsion/pegasus/rpm-ref-pct"), ".95", 686, "\\text{RPM}_x = .95 -", "%", scale=100.0,
       note="XML per cent")
thesis("RPM-span-0.45", prop("propulsion/pegasus/rpm-span-zero-thrust"), "0.45", 686, "0.45}{13,950}",
       note="also App. C line 2448; line 684 prints .47 (docs/errata.md E10)")
thesis("RPM-span-0.47-line684", prop("propulsion/pegasus/rpm-span-zero-thrust"), ".47", 684, "\\text{RPM}_x}{.47}",
       xfail="docs/errata.md E10: line 684 prints .47, the next line and the Fortran 0.45; the XML has 0.45")
derived("RPM-zero-thrust-50pct", ("<clipto><min> of propulsion/pegasus/rpm-pct [%]",
        lambda m: m.clipto("propulsion/pegasus/rpm-pct", "min")), 100.0 * (TH["rpm95"] - TH["rpm_span"]), "50",
        "100 (0.95 - 0.45): where the Sec. III law reaches zero thrust", "%", (686,))
page("RPM-max-100pct", ("<clipto><max> of propulsion/pegasus/rpm-pct [%]",
     lambda m: m.clipto("propulsion/pegasus/rpm-pct", "max")), "RPM range", 1, unit="%")
thesis("W_a-static-95pct", prop("propulsion/pegasus/airflow-ref-static-lbs_sec"), "370", 1973, "WA=370.", "lbf/s")
thesis("W_a-zero-thrust", prop("propulsion/pegasus/airflow-zero-thrust-lbs_sec"), "315", 2425,
       "600 WA=315.+(T1*(1.+K))*C60", "lbf/s")
page("C6-beyond-thrust-law", prop("propulsion/pegasus/airflow-speed-slope-lbs_sec_fps"),
     "C6 beyond the thrust law (`propulsion/pegasus/airflow-speed-slope-lbs_sec_fps`)", unit="(lbf/s)/(ft/s)")
thesis("F_I-hover", prop("propulsion/pegasus/intake-force-hover-lbf"), "200", 418, "about 200 lbf (Ref 2:7)", "lbf")
thesis("F_I-nozzle-90deg-1.57rad", prop("propulsion/pegasus/intake-force-hover-nozzle-deg", math.pi / 180.0),
       "1.57", 1966, "FI=(DELJ/1.57)*FIO", "rad", note="XML deg, converted")
page("g0-for-W_a", prop("propulsion/pegasus/g0-ft_sec2"), "g for W_a/g", unit="ft/s^2")
page("engine-offset-theta_0T-estimate", prop("propulsion/pegasus/engine-offset-deg"), "engine offset theta_0T",
     unit="deg")

# ===== Reaction controls =====
thesis("bleed-coefficient-2.14", prop("rcs/bleed-rpm-coefficient"), "2.14", 462, "[1 - 2.14(1 - N_F/N_{Fd})]")
thesis("full-bleed-nozzle-20deg", prop("rcs/full-bleed-nozzle-deg"), "20", 460, "nozzle deflection is 20° or greater",
       "deg")
thesis("full-bleed-nozzle-0.349rad", prop("rcs/full-bleed-nozzle-deg", math.pi / 180.0), "0.349", 2049,
       "IF(DELJ.LT.0.349)", "rad", note="XML deg, converted")
thesis("reference-RPM-95", prop("rcs/reference-rpm-pct"), ".95", 638, "[1 - 2.14 (.05)] = .893", "%", scale=100.0)
thesis("bleed-at-95pct-0.893", combo("1 - bleed-rpm-coefficient (1 - reference-rpm-pct/100)",
       lambda m: 1.0 - m.property("rcs/bleed-rpm-coefficient") * (1.0 - m.property("rcs/reference-rpm-pct") / 100.0)),
       ".893", 638, "= .893 w_{bMAX}")
page("bleed-thrust-cost-off", prop("rcs/bleed-thrust-cost-enable"), "bleed thrust cost", 0)
_MR = "rcs/moment-ref-lbft"
for i, (ls, mr, ln_ls, q_ls, ln_mr, q_mr, note) in enumerate([
        (-5.0, "16200", 2024, "IF(LS.LT.-5.)", 2029, "MR= 16200.", ""),
        (-1.4, "0", 2015, "(LS+1.4)*C7", 2015, "MR=- (LS+1.4)*C7", "zero of -(LS + 1.4) C7"),
        (1.0, "-12000", 2033, "IF(LS.GT.1.)", 2039, "MR=-12000.-C16*(LS-1.)", "E12: continuous through every printed point"),
        (1.6, "-19000", 2038, "IF(LS.GT.1.6)", 2043, "MR=-19000.", "")]):
    thesis(f"M_R-stick-breakpoint{i}", (f"table {_MR} breakpoint #{i} [in]", lambda m, i=i: m.table(_MR)[0][i]),
           f"{ls:g}", ln_ls, q_ls, "in")
    thesis(f"M_R-at-stick{ls:g}", table_at(_MR, ls, 0.005), mr, ln_mr, q_mr, "ft lbf", note=note)

# ===== Flight controls =====
_IT = "fcs/tail-incidence-rad"
for ls, it, ln, q, note in [(-5.0, "-0.0786", 2030, "ETA=(LS+5.)*C12-0.0786", ""),
                            (-2.0, "0", 2016, "ETA=(LS+2.)*C8", "zero of (LS + 2) C8"),
                            (0.0, "0.0611", 2035, "ETA=C9*LS+0.0611", ""),
                            (1.6, "0.1133", 2042, "0.1133*TC",
                             "statement 42's ETA prints 'C.1133' (OCR, line 2044); line 2042 has 0.1133")]:
    thesis(f"i_t-at-stick{ls:g}", table_at(_IT, ls, 0.005), it, ln, q, "rad", note=note)
for ls, ln, q in [(-5.0, 2024, "IF(LS.LT.-5.)"), (-2.0, 2013, "IF(LS.LT.-2.)"), (0.0, 2014, "IF(LS.GT.0.)"),
                  (1.6, 2038, "IF(LS.GT.1.6)")]:
    thesis(f"i_t-stick-breakpoint{ls:g}", (f"table {_IT}: the breakpoint at {ls:g} in",
           lambda m, ls=ls: min(m.table(_IT)[0], key=lambda x: abs(x - ls))), f"{ls:g}", ln, q, "in")
thesis("stabilator-max-12deg", (f"table {_IT} last value [deg]", lambda m: math.degrees(m.table(_IT)[1][-1])),
       "12", 280, "maximum incidences of 12° and -10°", "deg", note="XML rad, converted")
thesis("stabilator-min-10deg", (f"table {_IT} first value [deg]", lambda m: math.degrees(m.table(_IT)[1][0])),
       "-10", 280, "maximum incidences of 12° and -10°", "deg", note="XML rad, converted")
page("stick-travel-forward-page", (f"table {_IT} last breakpoint [in]", lambda m: m.table(_IT)[0][-1]),
     "stick travel", 1, unit="in")
page("stick-travel-aft-page", (f"table {_IT} first breakpoint [in]", lambda m: m.table(_IT)[0][0]),
     "stick travel", 0, unit="in")
derived("stick-travel-forward-slope-continued", (f"table {_IT} last breakpoint [in]", lambda m: m.table(_IT)[0][-1]),
        1.6 + (math.radians(12.0) - 0.1133) / ((0.1133 - 0.0611) / 1.6), "4.547",
        "1.6 + (12 deg - 0.1133)/C9, C9 = (0.1133 - 0.0611)/1.6 (C10 = C9)", "in", (280, 2035, 2042))
derived("stick-travel-aft-slope-continued", (f"table {_IT} first breakpoint [in]", lambda m: m.table(_IT)[0][0]),
        -5.0 - (math.radians(10.0) - 0.0786) / (0.0786 / 3.0), "-8.661",
        "-5 - (10 deg - 0.0786)/C11, C11 = 0.0786/3 (C12 = C11)", "in", (280, 2030, 2016),
        xfail="the derivation gives -8.66156 in, which rounds to -8.662; the XML (and the page) have -8.661, "
              "truncated: 0.0006 in, 0.015 % of the last slope C12 (an estimate, stabilator at -10 deg there)")
_reg("clipto", "fcs/nozzle-actuator")
thesis("nozzle-travel-min-0", ("<clipto><min> of fcs/nozzle-actuator [deg]",
       lambda m: m.clipto("fcs/nozzle-actuator", "min")), "0", 278, "rotatable from rearward in a line", "deg")
page("nozzle-travel-max-page", ("<clipto><max> of fcs/nozzle-actuator [deg]",
     lambda m: m.clipto("fcs/nozzle-actuator", "max")), "nozzle travel", 1, unit="deg")
thesis("nozzle-travel-max-thesis-100deg", ("<clipto><max> of fcs/nozzle-actuator [deg]",
       lambda m: m.clipto("fcs/nozzle-actuator", "max")), "100", 278, "through an angle of 100°", "deg",
       xfail="the XML's nozzle travel is 98.5 deg (Harrier data, docs/data-provenance.md 'nozzle travel'); "
             "the thesis (Sec. II) says 'through an angle of 100 deg'")
page("nozzle-rate-default-estimate", prop("fcs/nozzle-rate-dps"), "nozzle rate", 0, unit="deg/s")
page("nozzle-command-default", prop("fcs/nozzle-cmd-deg"), "default nozzle command", unit="deg")
derived("nozzle-command-hover-90-minus-theta0", prop("fcs/nozzle-cmd-deg"), 90.0 - 6.0, "84",
        "90 deg - theta_0 (6 deg, Sec. III) - theta_0T (0)", "deg", (472,))

# ===== Attitude hold =====
thesis("theta_ref-6deg", prop("ap/theta-ref-deg"), "6", 472, "attitude angle, 6°", "deg")
page("K_p-design", prop("ap/kp-in_per_deg"), "K_p, K_q, K_i", 0, unit="in/deg")
page("K_q-design", prop("ap/kq-in_per_dps"), "K_p, K_q, K_i", 1, unit="in/(deg/s)")
page("K_i-design", prop("ap/ki-in_per_deg_sec"), "K_p, K_q, K_i", 2, unit="in/(deg s)")


# ===== Lateral-directional model (docs/data-provenance.md, "Lateral-directional model") =====
thesis("Gamma-anhedral-12deg", prop("geometry/wing-dihedral-deg", -1.0), "12", 286, "large anhedral angle, 12°", "deg",
       note="XML negative: anhedral")
thesis("d-fuselage-diameter", prop("geometry/fuselage-diameter-in"), "74", 1589, "509.92}{74}", "in")
# App. A's section and lift build-up, which the lateral Datcom methods read (issue 25)
thesis("c_l_alpha-wing-section", prop("aero/wing-section-lift-slope-per-rad"), "6.60", 1415, "= 6.60", "1/rad")
thesis("c_l_alpha-tail-section", prop("aero/htail-section-lift-slope-per-rad"), "6.61", 1733, "= 6.61", "1/rad")
thesis("c_l_alpha-65-009-measured", prop("aero/section-lift-slope-measured-per-rad"), "6.50", 1417, "65-009} = 6.50",
       "1/rad")
thesis("K_N-lift-App-A", prop("aero/lift-factor-kn"), ".0432", 1461, "= .0432")
thesis("K_W(B)-App-A", prop("aero/lift-factor-kwb"), "1.24", 1470, "K_W(B) = 1.24")
thesis("K_B(W)-App-A", prop("aero/lift-factor-kbw"), ".40", 1472, "K_B(W) = .40")
thesis("x_ac-W(B)-over-c_r", prop("geometry/wing-ac-x-over-root-chord"), ".6545", 1769, "= .6545")
for _q, _props in {
        "`geometry/fuselage-diameter-in`": ("geometry/fuselage-diameter-in",),
        "`geometry/wing-root-height-in`": ("geometry/wing-root-height-in",),
        "`geometry/fin-exposed-area-ft2`": ("geometry/fin-exposed-area-ft2",),
        "`geometry/fin-exposed-span-in`": ("geometry/fin-exposed-span-in",),
        "`geometry/fin-exposed-taper-ratio`": ("geometry/fin-exposed-taper-ratio",),
        "`geometry/fin-half-chord-sweep-deg`": ("geometry/fin-half-chord-sweep-deg",),
        "`geometry/fin-root-le-x-in`": ("geometry/fin-root-le-x-in",),
        "`geometry/aileron-inboard-span-fraction`, `geometry/aileron-outboard-span-fraction`":
            ("geometry/aileron-inboard-span-fraction", "geometry/aileron-outboard-span-fraction"),
        "`geometry/aileron-chord-fraction`": ("geometry/aileron-chord-fraction",),
        "`geometry/rudder-chord-fraction`, `geometry/rudder-span-fraction`":
            ("geometry/rudder-chord-fraction", "geometry/rudder-span-fraction"),
        "`aero/fin-aspect-ratio-body-factor`": ("aero/fin-aspect-ratio-body-factor",),
        "`aero/fin-aspect-ratio-tailplane-factor`": ("aero/fin-aspect-ratio-tailplane-factor",),
        "`aero/fin-tailplane-kh`": ("aero/fin-tailplane-kh",),
        "`geometry/wing-exposed-area-ft2`": ("geometry/wing-exposed-area-ft2",),
        "`geometry/htail-tan-half-chord-sweep`": ("geometry/htail-tan-half-chord-sweep",),
        "`geometry/fuselage-nose-x-in`": ("geometry/fuselage-nose-x-in",),
        "`geometry/wing-thickness-ratio`, `geometry/htail-thickness-ratio`":
            ("geometry/wing-thickness-ratio", "geometry/htail-thickness-ratio"),
        "`fcs/aileron-max-deg`, `fcs/rudder-max-deg`": ("fcs/aileron-max-deg", "fcs/rudder-max-deg"),
        "`rcs/roll-moment-max-lbft`": ("rcs/roll-moment-max-lbft",),
        "`rcs/yaw-moment-max-lbft`": ("rcs/yaw-moment-max-lbft",),
        "lateral hold gains (`ap/kphi-norm_per_deg` and the rest)":
            ("ap/kphi-norm_per_deg", "ap/kp-norm_per_dps", "ap/kiphi-norm_per_deg_sec",
             "ap/kpsi-norm_per_deg", "ap/kr-norm_per_dps", "ap/kipsi-norm_per_deg_sec"),
}.items():
    for _i, _name in enumerate(_props):
        page(f"lateral-{_name}", prop(_name), _q, _i)
page("lateral-geometry/wing-dihedral-deg", prop("geometry/wing-dihedral-deg"), "`geometry/wing-dihedral-deg`")
for _ax, _i in (("x", 0), ("z", 1)):
    page(f"fin-ac-{_ax}", force_loc("fin-side-force", _ax), "fin a.c. (`fin-side-force` station)", _i, unit="in")
page("intake-station-intake-momentum-y", force_loc("intake-momentum-y", "x"), "intake (F_u, F_w, F_I)", 0, unit="in")
page("intake-height-intake-momentum-y", force_loc("intake-momentum-y", "z"), "CG z", unit="in")
for _f, _sign in (("left-tip-puffer", -1.0), ("right-tip-puffer", 1.0)):
    page(f"{_f}-x", force_loc(_f, "x"), "wing-tip puffers (`left-tip-puffer`, `right-tip-puffer`)", 0, unit="in")
    page(f"{_f}-z", force_loc(_f, "z"), "wing-tip puffers (`left-tip-puffer`, `right-tip-puffer`)", 2, unit="in")
    derived(f"{_f}-y-half-span", combo(f"<force name={_f}><location><y> [in]",
                                       lambda m, f=_f: m.force_location(f, "y"), (("force", f"{_f}:y"),)),
            _sign * _b_in() / 2.0, f"{_sign * 136.9:g}", "+-b/2, b = sqrt(A S_w)", "in", (1474, 1494))
page("tail-yaw-puffer-x", force_loc("tail-yaw-puffer", "x"), "tail puffer h_R1", unit="in",
     note="the same tail valve as the pitch puffer")
page("tail-yaw-puffer-z", force_loc("tail-yaw-puffer", "z"), "CG z", unit="in")

LATERAL_FORCES = ("left-tip-puffer", "right-tip-puffer")
"""The forces off the plane of symmetry, by design (their y stations are pinned above)."""

# Numbers of the XML deliberately not pinned (not data), with the reason.
NOT_PINNED = {
    ("property", "aero/downwash-schedule"): "a switch: 0 accelerating (App. B), 1 nonaccelerating (App. C)",
    ("property", "aero/alphadot-ic-rad_sec"): "an initial condition, 0 unless a caller sets it",
    ("property", "fcs/stick-cmd-in"): "the pilot's input, 0 at the start",
    ("property", "ap/attitude-hold-engage"): "a switch, off at the start",
    ("property", "sas/theta-per-stick-deg"): "design, not data: the attitude the front end's stick commands "
                                             "with the SAS on (pyanalysis.handling.sas.THETA_PER_STICK_DEG)",
    ("property", "sas/vertical-engage"): "a switch, off at the start",
    ("property", "sas/lateral-engage"): "a switch, off at the start",
    ("property", "sas/engage"): "a switch, off at the start (the SAS's gains are its design's output, not "
                                "P.1127 data: docs/handling-qualities.md)",
    ("property", "ap/lateral-hold-engage"): "a switch, off at the start",
    ("property", "ap/phi-ref-deg"): "the hold's reference, wings level (0) unless a caller sets it",
    ("property", "ap/heading-ref-deg"): "the hold's reference heading, north (0) unless a caller sets it",
    ("property", "geometry/fuselage-station-fraction"): "the independent variable of the fuselage's depth "
                                                        "table, not data (0 unless a caller reads the table)",
    **{("property", _n): "generated: Datcom's charts read on the geometry above by pyanalysis.datcom (the "
                         "aerodynamics' datcom block); tests/test_source_digital_datcom.py checks them against "
                         "Digital Datcom, tests/test_datcom_estimate.py that the block is current"
       for _n in ("geometry/fuselage-depth-at-fin-in", "geometry/wing-root-body-width-in", "aero/datcom/body-kn",
                  "aero/datcom/body-side-area-ft2", "aero/datcom/Cnbeta-body-per-krl", "aero/datcom/CYbeta-body",
                  "aero/datcom/CYbeta-wing", "aero/datcom/Clp-drag-per-CL2", "aero/datcom/Clr-dihedral",
                  "aero/datcom/Cnr-per-CL2", "aero/datcom/Cnr-per-CD0", "aero/datcom/CYdr")},
}


# --- Tests ------------------------------------------------------------------------------------

def _params():
    out = []
    for p in PINS:
        marks = [pytest.mark.xfail(strict=True, raises=AssertionError, reason=p.xfail)] if p.xfail else []
        out.append(pytest.param(p, id=p.id, marks=marks))
    return out


def test_row_ids_are_unique():
    ids = [p.id for p in PINS]
    assert len(ids) == len(set(ids)), sorted({i for i in ids if ids.count(i) > 1})


@pytest.mark.parametrize("pin", _params())
def test_pinned_input(pin: Pin):
    actual = pin.get(model())
    expected, tol, why = pin.expected()
    err = abs(actual - expected)
    rel = f"{err / abs(expected):.3%}" if expected else "n/a (expected 0)"
    page_line = f", line {provenance_rows()[pin.quantity][2]}" if pin.quantity else ""
    assert err <= tol, (
        f"{pin.id}: XML {pin.where} = {actual!r} {pin.unit}; expected {expected!r} {pin.unit} "
        f"+- {tol:.3g} ({why}); relative error {rel}; source: {pin.source}{page_line}"
        + (f" quote {pin.quotes!r}" if pin.quotes else "") + (f"; note: {pin.note}" if pin.note else ""))


def test_a_3_percent_change_of_any_pinned_value_fails():
    """The acceptance rule, on the bands themselves: the expected value changed by 3 % (either
    way) is outside every row's tolerance, so a 3 % change of the XML value cannot pass."""
    loose = []
    for p in PINS:
        expected, tol, why = p.expected()
        if expected != 0.0 and tol >= 0.03 * abs(expected):
            loose.append(f"{p.id} (+-{tol:g} on {expected:g}: {why})")
    assert not loose, f"rows whose band would let a 3 % change pass: {loose}"


def test_thesis_quotes_are_on_their_lines():
    path = thesis_path()
    if path is None:
        pytest.skip(f"thesis text not found: set P1127_THESIS_TXT or put it in ../shared/thesis/{THESIS_NAME}")
    lines = path.read_text(encoding="utf-8").splitlines()
    norm = lambda s: " ".join(s.split())  # noqa: E731
    bad = []
    for p in PINS:
        if p.line is None:
            continue
        text = lines[p.line - 1]
        for q in p.quotes:
            # a fragment with a tab must match the table cells exactly; others whitespace-normalised
            ok = (q in text) if "\t" in q else (norm(q) in norm(text))
            if not ok:
                bad.append(f"{p.id}: {q!r} not on line {p.line}: {text[:120]!r}")
    assert not bad, "\n".join(bad)


def test_thesis_tables_have_exactly_the_thesis_breakpoints():
    """Every breakpoint of Tables A-1 to A-3 as the XML tabulates them is a thesis row (the
    value rows look each up), and there is none the thesis does not have."""
    m = model()
    expect = {
        "aero/cd0-wb": [v for v, _, _ in TABLE_A1],
        "aero/cdi-wb-flaps0": sorted({s * a for a, _, _ in TABLE_A2 for s in (1, -1)}),
        "aero/cdi-wb-flaps50": sorted({s * a for a, _, _ in TABLE_A3 for s in (1, -1)}),
    }
    for name, xs in expect.items():
        got = m.table(name)[0]
        assert len(got) == len(xs) and all(abs(g - x) <= 0.05 for g, x in zip(got, xs)), \
            f"table {name}: XML breakpoints {got}, thesis {xs}"
    assert m.table_var("aero/cd0-wb") == "velocities/vt-fps"
    assert m.table_var("aero/cdi-wb-flaps0") == m.table_var("aero/cdi-wb-flaps50") == "aero/alpha-wing-deg"


def test_downwash_tables_have_the_schedule_breakpoints():
    """Breakpoints 0, 30, 60, (60.01 for the step), 90, 98.5 deg and nothing else; the 30/60/90
    ones are thesis rows, the step's width and the end are checked here."""
    m = model()
    for key, fname in DW.items():
        xs = m.table(fname)[0]
        exp = DW_BREAKPOINTS[key]
        assert len(xs) == len(exp), f"{fname}: breakpoints {xs}, expected {exp}"
        for i, (x, e) in enumerate(zip(xs, exp)):
            if i > 0 and exp[i - 1] == e:       # the step: just above the previous breakpoint
                assert 0 < x - xs[i - 1] <= 0.05, f"{fname}: step at {x}, should be just above {xs[i - 1]}"
            else:
                assert abs(x - e) <= 1e-9, f"{fname}: breakpoint #{i} {x}, expected {e}"
        assert m.table_var(fname) == "fcs/nozzle-pos-deg"


def test_every_declared_property_is_pinned_or_listed():
    """A new <property value=...> in the XML must get a row here (or a reason in NOT_PINNED)."""
    declared = set(model().declared_properties())
    pinned = {k for kind, k in ACCESSED if kind == "property"}
    listed = {k for kind, k in NOT_PINNED if kind == "property"}
    missing = sorted(declared - pinned - listed)
    assert not missing, f"properties with no row in tests/test_source_thesis_inputs.py: {missing}"


def test_every_metric_mass_and_force_station_is_pinned():
    m = model()
    metrics = set()
    for el in m.aircraft.find("metrics"):
        if el.tag == "location":
            metrics |= {f"location:{el.attrib['name']}:{ax}" for ax in ("x", "z")}
        elif el.tag != "documentation":
            metrics.add(el.tag)
    masses = {el.tag for el in m.aircraft.find("mass_balance") if el.tag not in ("documentation", "location", "pointmass")}
    masses |= {"location:CG:x", "location:CG:z"} | {f"pointmass:{p.attrib['name']}"
                                                   for p in m.aircraft.findall("mass_balance/pointmass")}
    forces = {f"{f}:{ax}" for f in m.force_names() for ax in ("x", "z")}
    wanted = ({("metrics", k) for k in metrics} | {("mass_balance", k) for k in masses}
              | {("force", k) for k in forces})
    missing = sorted(wanted - ACCESSED)
    assert not missing, f"XML numbers with no row: {missing}"
    off_plane = [f for f in m.force_names() if m.force_location(f, "y") != 0.0 and f not in LATERAL_FORCES]
    assert not off_plane, f"forces off the plane of symmetry: {off_plane}"
