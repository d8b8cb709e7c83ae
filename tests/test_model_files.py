"""pyanalysis.model.files: where the model lives and its XML read without JSBSim.

Expected values come from outside the readers:

* the thesis (AFIT GAM/AE/68-11, ../shared/thesis/GAM-AE-68-11-winters-1968.txt, each number
  with its line, checked by test_thesis_quotes_are_on_their_lines): Fig. 10's tailplane
  gearing and Fig. 11's puffer moment as the Appendix B Fortran linearises them, the tail's
  lift-curve slope, the RPM law's span;
* analytic results worked here: the stick travel where Fig. 10's outer segments reach the
  tailplane's -10 and +12 deg (the stops stick_range_in documents), the hover nozzle rule
  90 - theta - theta_0T;
* documented limits: the nozzle actuator's 0 to 98.5 deg (README: aft to the braking stop);
* the file system itself: the package's root is the checkout's folders (``os.path.samefile``),
  the XML files listed are the ones on disk (``glob``, bookkeeping: named so below).

Tolerances: a table value typed in the thesis and in the XML is compared exactly to the
printed digits (abs 1e-12: both are the same decimal); a derived station to the XML's
rounding (three decimals of an inch, 5e-4 in, doubled).
"""

import math
import os
import shutil

import numpy as np
import pytest

from conftest import REPO_ROOT, quotes_off_their_lines, thesis_lines
from pyanalysis.errors import InputError, ModelFileError
from pyanalysis.model.files import (AIRCRAFT, clip_range, control_travel, declared, hover_nozzle_deg, jsbsim_root,
                                    nozzle_range_deg, root_of, rpm_range_pct, script_path, stick_range_in, xml_files,
                                    xml_table, xml_table2d)

# Fig. 10 as the Fortran linearises it (stick in -> tail incidence rad):
FIG10 = ((-5.0, -0.0786),  # thesis line 2030: "ETA=(LS+5.)*C12-0.0786"
         (-2.0, 0.0),      # thesis line 2016: "ETA=(LS+2.)*C8", zero at -2 in
         (0.0, 0.0611),    # thesis line 2035: "ETA=C9*LS+0.0611"
         (1.6, 0.1133))    # thesis line 2044: "ETA=C10*(LS-1.6)+C.1133" (OCR "C.1133": 0.1133)
# Fig. 11 (stick in -> reaction moment ft lbf, nose up positive):
FIG11 = ((-5.0, 16200.0),  # thesis line 2028: "LS=(M+16200. ..."
         (-1.4, 0.0),      # thesis line 2015: "MR=- (LS+1.4)*C7"
         (1.0, -12000.0),  # thesis line 2039: "MR=-12000.-C16*(LS-1.)"
         (1.6, -19000.0))  # thesis line 2043: "MR=-19000."
A_T = 3.26               # thesis line 1741: "C_{L\alpha} = 3.26", the tail's lift-curve slope per rad
RPM_SPAN = 0.45          # thesis line 2448: "RPMX=0.95-((13950.-TT)*0.45)/13950.": zero thrust 45 % below 95 %
TAIL_STOPS_DEG = (-10.0, 12.0)  # stick_range_in's documented tailplane stops
NOZZLE_TRAVEL_DEG = (0.0, 98.5)  # README: the nozzle lever "0 deg aft to 98.5 deg (braking stop)"

THESIS_QUOTES = {2030: "ETA=(LS+5.)*C12-0.0786", 2016: "ETA=(LS+2.)*C8", 2035: "ETA=C9*LS+0.0611",
                 2044: ".1133", 2028: "16200.", 2015: "(LS+1.4)", 2039: "MR=-12000.", 2043: "MR=-19000.",
                 1741: "C_{L\\alpha} = 3.26", 2448: "RPMX=0.95-((13950.-TT)*0.45)/13950."}


def _copy_model(tmp_path):
    """A user's root: aircraft/, engine/ and systems/ copied out of the package (a few ms)."""
    root = tmp_path / "root"
    for sub in ("aircraft", "engine", "systems"):
        shutil.copytree(jsbsim_root() / sub, root / sub)
    return root


# --- Where the model lives --------------------------------------------------------------------------

def test_the_packages_root_is_the_checkouts_model():
    """jsbsim_root() holds the aircraft, engine, systems and scripts, and in a checkout they are
    the repository's own files (the module docstring: the package folder links to them)."""
    root = jsbsim_root()
    assert root.is_absolute()
    for rel in (f"aircraft/{AIRCRAFT}/{AIRCRAFT}.xml", "systems/P1127-fcs.xml", "scripts/accel_transition.xml"):
        assert os.path.samefile(root / rel, REPO_ROOT / rel), rel
    assert os.path.samefile(root / "engine", REPO_ROOT / "engine")


def test_root_of_a_loaded_model_and_the_scripts(fdm):
    """root_of(fdm) is the root the FDM was loaded from (load_fdm's default, the package's);
    script_path names a file under its scripts/."""
    assert root_of(fdm) == jsbsim_root()
    p = script_path("accel_transition.xml")
    assert p.is_file() and p.parent == jsbsim_root() / "scripts"


def test_xml_files_are_the_aircraft_its_aerodynamics_and_the_systems():
    """Bookkeeping against the file system: xml_files() is the aircraft file, its aerodynamics
    and every systems/*.xml on disk (glob), sorted; none of the placeholder engine/."""
    root = jsbsim_root()
    want = sorted([root / "aircraft" / AIRCRAFT / f"{AIRCRAFT}.xml",
                   root / "aircraft" / AIRCRAFT / f"{AIRCRAFT}-aerodynamics.xml", *root.glob("systems/*.xml")])
    got = xml_files()
    assert got == want and all(p.is_file() for p in got)
    assert not any("engine" in p.parts for p in got)


# --- Tables and declared constants, against the thesis ------------------------------------------------

def test_the_tailplane_gearing_passes_through_fig10s_points():
    """xml_table("fcs/tail-incidence-rad") reads the stick and holds Fig. 10's four points as
    the Fortran typed them (lines 2030, 2016, 2035, 2044), to the printed digits."""
    var, x, y = xml_table("fcs/tail-incidence-rad")
    assert var == "fcs/stick-pos-in"
    for stick, it in FIG10:
        assert np.interp(stick, x, y) == pytest.approx(it, abs=1e-12), stick
    assert np.all(np.diff(x) > 0)


def test_the_puffer_moment_is_fig11():
    """xml_table("rcs/moment-ref-lbft") is Fig. 11 as the Fortran typed it, point for point
    (lines 2028, 2015, 2039, 2043): the same four breakpoints and values."""
    _, x, y = xml_table("rcs/moment-ref-lbft")
    want_x, want_y = np.array(FIG11).T
    assert x == pytest.approx(want_x, abs=1e-12) and y == pytest.approx(want_y, abs=1e-12)


def test_the_stick_travel_ends_where_fig10_reaches_the_tailplane_stops():
    """stick_range_in() is where Fig. 10's outer segments, extended, reach -10 and +12 deg of
    tail incidence: -5 + (-10 deg - i(-5)) / slope(-5..-2) = -8.662 in, and 1.6 + (12 deg -
    i(1.6)) / slope(0..1.6) = 4.547 in (worked here from the thesis's points). The XML types
    the ends to 3 decimals: 1e-3 in, twice that rounding."""
    (x0, y0), (x1, y1), (x2, y2), (x3, y3) = FIG10
    lo = x0 + (math.radians(TAIL_STOPS_DEG[0]) - y0) / ((y1 - y0) / (x1 - x0))
    hi = x3 + (math.radians(TAIL_STOPS_DEG[1]) - y3) / ((y3 - y2) / (x3 - x2))
    assert stick_range_in() == pytest.approx((lo, hi), abs=1e-3)


def test_declared_constants_are_the_thesis_numbers():
    """declared() reads a property's declared value from the XML without JSBSim: the tail's
    a_T = 3.26 per rad (line 1741) and the RPM span 0.45 (line 2448, errata E10), exact."""
    assert declared("aero/a-t-per-rad") == A_T
    assert declared("propulsion/pegasus/rpm-span-zero-thrust") == RPM_SPAN


def test_control_travel_nozzles_rpm_and_stick():
    """nozzle_range_deg() is the README's 0 to 98.5 deg; rpm_range_pct() is 50 to 100 %: the
    thesis's thrust law reaches zero thrust 45 % below 95 % (line 2448), 50 %, and 100 % is the
    maximum by definition; control_travel() gathers the three, the stick's as above."""
    assert nozzle_range_deg() == NOZZLE_TRAVEL_DEG
    assert rpm_range_pct() == pytest.approx((95.0 - 100.0 * RPM_SPAN, 100.0), abs=1e-12)
    assert clip_range("fcs/nozzle-actuator") == NOZZLE_TRAVEL_DEG
    assert control_travel() == {"stick_in": stick_range_in(), "nozzle_deg": NOZZLE_TRAVEL_DEG,
                                "rpm_pct": rpm_range_pct()}


@pytest.mark.parametrize("theta_deg,offset,want", [(6.0, None, 84.0), (0.0, None, 90.0), (6.0, 2.5, 81.5),
                                                   (-4.0, 0.0, 94.0)])
def test_hover_nozzle_points_the_thrust_down(theta_deg, offset, want):
    """The thrust is straight down when delta_j + theta_0T + theta_0 = 90 deg (the thesis's
    Sec. III resolves the thrust at delta_j + theta_0T from the body): 90 - theta - offset,
    the model's offset 0 when none is given (the transition's start, 84 deg at 6 deg)."""
    assert hover_nozzle_deg(theta_deg, offset) == pytest.approx(want, abs=1e-12)


# --- Bad input ----------------------------------------------------------------------------------------

@pytest.mark.parametrize("call,match", [
    (lambda: xml_table("aero/no-such-table"), "no table named"),
    (lambda: declared("aero/no-such-constant"), "declares no property"),
    (lambda: clip_range("fcs/no-such-component"), "no component"),
], ids=["xml_table", "declared", "clip_range"])
def test_unknown_names_are_input_errors(call, match):
    """A name the model does not have: an InputError (a ValueError) naming it."""
    with pytest.raises(InputError, match=match):
        call()


def test_an_unknown_2d_table_is_a_key_error():
    """xml_table2d's documented exception for a name without a two-dimensional table: KeyError."""
    with pytest.raises(KeyError, match="no two-dimensional table"):
        xml_table2d("fcs/tail-incidence-rad")  # one-dimensional, so not found among the 2-D ones


def test_a_root_without_the_model_names_the_missing_file(tmp_path):
    """A user's root that is not a model: the readers raise ModelFileError, one line naming the
    first of the model's files it lacks (under aircraft/P1127/) and the system's reason."""
    with pytest.raises(ModelFileError) as e:
        xml_table("fcs/tail-incidence-rad", tmp_path)
    msg = str(e.value)
    assert "\n" not in msg and f"{tmp_path}/aircraft/P1127/" in msg and "cannot be read: No such file" in msg, msg


def test_a_malformed_xml_file_names_the_file_and_line(tmp_path):
    """One tag broken in a copy's systems/P1127-fcs.xml: one ModelFileError line naming that file
    and the parser's line, before any table is read."""
    root = _copy_model(tmp_path)
    path = root / "systems" / "P1127-fcs.xml"
    text = path.read_text()
    path.write_text(text.replace("<clipto>", "<clipto", 1))
    line = text[:text.index("<clipto>")].count("\n") + 1
    with pytest.raises(ModelFileError) as e:
        nozzle_range_deg(root)
    msg = str(e.value)
    assert "\n" not in msg and str(path) in msg and "does not parse" in msg
    assert f"line {line}" in msg or f"line {line + 1}" in msg, msg  # expat names the tag's line or the next


def test_an_edited_copy_is_read_not_the_package(tmp_path):
    """The readers read the root they are given: a copy whose a_T is changed to 3.0 declares
    3.0 while the package's still declares the thesis's 3.26 (line 1741)."""
    root = _copy_model(tmp_path)
    hits = [p for p in root.rglob("*.xml") if "aero/a-t-per-rad" in p.read_text()]
    edited = False
    for p in hits:
        text = p.read_text()
        new = text.replace('value="3.26">aero/a-t-per-rad', 'value="3.0">aero/a-t-per-rad')
        edited |= new != text
        p.write_text(new)
    assert edited, "the declaration's form changed: the test must find it another way"
    assert declared("aero/a-t-per-rad", root) == 3.0
    assert declared("aero/a-t-per-rad") == A_T


# --- The citations --------------------------------------------------------------------------------------

def test_thesis_quotes_are_on_their_lines():
    """Bookkeeping: every thesis line this file cites holds the text quoted for it."""
    bad = quotes_off_their_lines(thesis_lines(), THESIS_QUOTES)
    assert not bad, bad

