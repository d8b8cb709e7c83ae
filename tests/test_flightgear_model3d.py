"""pyanalysis.flightgear.model3d: the P.1127's 3-D model (AC3D) from the XML's geometry.

The AC3D text of :func:`ac3d` is parsed here (AC3D's own layout: ``OBJECT``, ``numvert``,
``numsurf``/``SURF``/``refs``, y up) and its shapes compared with App. A's numbers, typed with
their thesis lines, not with the geometry the generator was given:

* the wing: span sqrt(A S), tip chord 56 in, apex at the visual reference point, the 12 deg
  anhedral's drop to the tip;
* the fuselage: from the nose 144 in ahead of the apex over l_B = 509.92 in, 74 in deep at most;
* the tailplane's span from its area and chords (its aspect ratio 3.26), the fin's exposed span;
* a well-formed mesh: every face's vertex references exist, the materials it uses are defined;
* :func:`nozzle_pivots_m` at the aircraft file's thrust stations (read here with xml.etree), 50 in
  apart (docs/data-provenance.md), and a clear error for an aircraft file without them.

(The built FlightGear folder, with this file in it, is tests/test_flightgear_aircraft.py's.)
"""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from pyanalysis.flightgear import model3d as M
from pyanalysis.model import jsbsim_root, load_fdm

from conftest import quotes_off_their_lines, thesis_lines

THESIS_QUOTES = {
    1474: "(132.1/186)", 1494: "(2.797)", 1484: "56 / 140 = .4",
    286: "The wings have a large anhedral angle, 12°",
    1589: "509.92}{74}", 1755: "-.5(144)", 1789: "\\frac{21}{67}", 1735: "A = 3.26",
}
FT, IN = 0.3048, 0.0254          # exact
B_M = math.sqrt(2.797 * 186.0) * FT          # thesis lines 1494, 1474
C_T_M = 56.0 * IN                            # thesis line 1484
ANHEDRAL_DEG = 12.0                          # thesis line 286
NOSE_M, L_B_M, D_M = -144.0 * IN, 509.92 * IN, 74.0 * IN   # thesis lines 1755, 1589
S_H_FT2 = 43.83                              # aircraft/P1127/P1127.xml <htailarea>: A_T 3.26, chords 67, 21 in
TAIL_SPAN_M = 2.0 * S_H_FT2 * 144.0 / (67.0 + 21.0) * IN   # S = b (c_r + c_t)/2
FIN_SPAN_M = 60.0 * IN                       # aircraft/P1127/P1127.xml geometry/fin-exposed-span-in
SPACING_M = 50.0 * IN                        # docs/data-provenance.md: h_T2 - h_T1 = 50 in
AIRCRAFT = jsbsim_root() / "aircraft" / "P1127" / "P1127.xml"


def test_thesis_quotes_are_on_their_lines():
    """Every thesis line this file cites holds the text quoted for it (whitespace-normalised)."""
    bad = quotes_off_their_lines(thesis_lines(), THESIS_QUOTES)
    assert not bad, bad


def _parse(text: str):
    """AC3D text -> (materials, {name: (vertices (x aft, y right, z up) [m], faces, materials)}),
    read line by line as AC3D lays it out (y up: a vertex is written (x, z, -y))."""
    lines = text.splitlines()
    assert lines[0] == "AC3Db"
    materials = [ln for ln in lines if ln.startswith("MATERIAL ")]
    objs, i = {}, 0
    while i < len(lines):
        if lines[i] == "OBJECT poly":
            name = re.fullmatch(r'name "([^"]+)"', lines[i + 1]).group(1)
            n = int(lines[i + 2].split()[1])
            v = np.array([[float(c) for c in ln.split()] for ln in lines[i + 3:i + 3 + n]])
            i += 3 + n
            m = int(lines[i].split()[1])
            i += 1
            faces, mats = [], set()
            for _ in range(m):
                assert lines[i].startswith("SURF ")
                mats.add(int(lines[i + 1].split()[1]))
                k = int(lines[i + 2].split()[1])
                faces.append([int(ln.split()[0]) for ln in lines[i + 3:i + 3 + k]])
                i += 3 + k
            assert lines[i] == "kids 0"
            objs[name] = (np.column_stack([v[:, 0], -v[:, 2], v[:, 1]]), faces, mats)
        i += 1
    return materials, objs


@pytest.fixture(scope="module")
def parts():
    from pyanalysis.datcom import geometry
    g = geometry(load_fdm())
    text = M.ac3d(g, ET.parse(AIRCRAFT).getroot())
    assert re.search(r"OBJECT world\nkids 10\n", text)
    return g, _parse(text)


def test_the_mesh_is_well_formed(parts):
    """Ten objects (fuselage, two wing panels, two tailplane panels, the fin, the four nozzles named
    by ``NOZZLES``), every face at least a triangle whose vertex references exist in its object,
    and every material used defined in the header (three)."""
    _, (materials, objs) = parts
    assert set(objs) == {"fuselage", "wing-left", "wing-right", "tailplane-left", "tailplane-right", "fin",
                         *M.NOZZLES}
    assert len(materials) == 3
    for name, (v, faces, mats) in objs.items():
        assert faces and all(len(f) >= 3 and all(0 <= k < len(v) for k in f) for f in faces), name
        assert mats <= {0, 1, 2}, name


def test_the_wing_is_app_a_s(parts):
    """The wing panels: apex at the visual reference point (x = 0 at the root's leading edge),
    span sqrt(A S) = 22.809 ft (App. A), tip chord 56 in, and the tip below the root by
    (b/2) tan 12 deg (the anhedral). Tolerance 5e-4 m: the vertices are written to 0.1 mm and the
    XML's span is 22.81 ft (0.4 mm on the semispan)."""
    _, (_, objs) = parts
    left, right = objs["wing-left"][0], objs["wing-right"][0]
    assert right[:, 1].max() == pytest.approx(B_M / 2, abs=5e-4)
    assert left[:, 1].min() == pytest.approx(-B_M / 2, abs=5e-4)
    root = right[np.abs(right[:, 1]) < 1e-6]
    tip = right[right[:, 1] > B_M / 2 - 5e-3]
    assert root[:, 0].min() == pytest.approx(0.0, abs=1e-4)
    assert tip[:, 0].max() - tip[:, 0].min() == pytest.approx(C_T_M, abs=5e-4)
    drop = root[:, 2].mean() - tip[:, 2].mean()
    assert drop == pytest.approx(B_M / 2 * math.tan(math.radians(ANHEDRAL_DEG)), abs=5e-4)


def test_the_fuselage_tailplane_and_fin(parts):
    """The fuselage runs from the nose, 144 in ahead of the apex, over l_B = 509.92 in, and is at
    most App. A's 74 in deep (its sections' height is the depth profile); the tailplane's span is
    2 S_h/(c_r + c_t) (43.83 ft^2, 67 and 21 in: aspect ratio 3.26); the fin stands its exposed
    span, 60 in, above its root. 5e-4 m: vertices to 0.1 mm, a section's points on its ellipse."""
    _, (_, objs) = parts
    f = objs["fuselage"][0]
    assert f[:, 0].min() == pytest.approx(NOSE_M, abs=5e-4)
    assert f[:, 0].max() == pytest.approx(NOSE_M + L_B_M, abs=5e-4)
    assert f[:, 2].max() - f[:, 2].min() == pytest.approx(D_M, abs=5e-4)
    t = np.vstack([objs["tailplane-left"][0], objs["tailplane-right"][0]])
    assert t[:, 1].max() - t[:, 1].min() == pytest.approx(TAIL_SPAN_M, abs=5e-4)
    fin = objs["fin"][0]
    assert fin[:, 2].max() - fin[:, 2].min() == pytest.approx(FIN_SPAN_M, abs=5e-4)
    assert np.abs(fin[:, 1]).max() < 0.2   # a thin slab on the plane of symmetry


def test_nozzle_pivots_are_the_thrust_stations(parts):
    """Each nozzle pivots at its stream's thrust station of the aircraft file (read here with
    xml.etree), the pair 50 in apart (docs/data-provenance.md), left and right mirror images on
    the FDL; each nozzle object starts at its pivot and points aft (delta_j = 0). Exact up to the
    0.1 mm the vertices are written to."""
    g, (_, objs) = parts
    root = ET.parse(AIRCRAFT).getroot()
    piv = M.nozzle_pivots_m(root, g)
    assert set(piv) == set(M.NOZZLES)
    for stream in ("cold", "hot"):
        (force,) = [f for f in root.iter("force") if f.get("name") == f"{stream}-nozzle-x"]
        x = float(force.find("location/x").text) * IN
        (xl, yl, zl), (xr, yr, zr) = piv[f"nozzle-{stream}-left"], piv[f"nozzle-{stream}-right"]
        assert xl == pytest.approx(x, rel=1e-12) and xr == pytest.approx(x, rel=1e-12)
        assert yl == -yr and yr > 0 and zl == zr == 0.0
        v = objs[f"nozzle-{stream}-right"][0]
        assert v[:, 0].min() == pytest.approx(x, abs=1e-4) and v[:, 0].max() > x
    assert piv["nozzle-hot-left"][0] - piv["nozzle-cold-left"][0] == pytest.approx(SPACING_M, abs=1e-9)


def test_an_aircraft_file_without_the_thrust_stations_is_refused(parts):
    """Bad input: an aircraft file with no ``cold-nozzle-x`` force gives a LookupError naming it."""
    g, _ = parts
    root = ET.fromstring('<fdm_config><external_reactions><force name="hot-nozzle-x"><location unit="IN">'
                         "<x>83</x><y>0</y><z>0</z></location></force></external_reactions></fdm_config>")
    with pytest.raises(LookupError, match="cold-nozzle-x"):
        M.nozzle_pivots_m(root, g)
