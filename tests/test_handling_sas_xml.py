"""pyanalysis.handling.sas_xml: the SAS systems' XML, read back by JSBSim's own table reader
(pyanalysis.model.xml_table2d reads what JSBSim reads) and by an XML parser."""

import xml.etree.ElementTree as ET

import pytest

from pyanalysis.handling.sas_xml import table_1d, table_2d


def _function(text):
    return ET.fromstring(text)


def test_a_2d_table_reads_back_as_written():
    """Rows airspeed, columns nozzle angle: the header row is the nozzle angles, each row its
    airspeed then one value a column, the independent variables JSBSim's property names."""
    V, n = (0.0, 100.0), (0.0, 10.0, 20.0)
    values = ((1.0, 2.0, 3.0), (-0.5, 0.25, 0.125))
    f = _function(table_2d("sas/test-gain", V, n, values, "a test table"))
    assert f.get("name") == "sas/test-gain" and f.find("description").text == "a test table"
    table = f.find("function/table")
    assert [(v.get("lookup"), v.text) for v in table.findall("independentVar")] == [
        ("row", "velocities/vtrue-kts"), ("column", "fcs/nozzle-pos-deg")]
    lines = [line.split() for line in table.find("tableData").text.strip().splitlines()]
    assert [float(x) for x in lines[0]] == list(n)
    for row, v, want in zip(lines[1:], V, values):
        assert float(row[0]) == v
        assert [float(x) for x in row[1:]] == pytest.approx(want, rel=1e-5)


def test_a_1d_table_with_notes_keeps_its_comments_out_of_the_data():
    """The notes are XML comments, so the table's data are the breakpoints and values alone."""
    f = _function(table_1d("sas/k", (0.0, 50.0), (1.5, 2.5), "K", notes=["", "a note"]))
    rows = [line.split() for line in f.find("function/table/tableData").text.strip().splitlines()]
    assert [[float(x) for x in r] for r in rows] == [[0.0, 1.5], [50.0, 2.5]]
    assert f.find("function/table/independentVar").text == "velocities/vtrue-kts"
