"""The P.1127's XML files: valid against JSBSim's schemas, loaded cleanly in Python and in the
jsbsim CLI, and its scripts flown there (scripts/hover.xml, which types the model's hover
trim, and scripts/accel_transition.xml)."""

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from conftest import REPO_ROOT

from pyanalysis.fdm.trim import trim
from pyanalysis.model import FlightState, load_fdm, xml_files


lxml_etree = pytest.importorskip("lxml.etree")

# What JSBSim prints when it meets a property, element or file it does not know.
# Words inside property names (ap/theta-error-deg) are not messages.
WARNING = re.compile(r"(?<![\w/-])(warn\w*|unknown|not found|could not|error|already defined|already been|invalid|unable)(?![\w/-])", re.I)


def _schema_for(path: Path) -> str:
    text = path.read_text()
    if "<fdm_config" in text:
        return "JSBSim.xsd"
    if "<runscript" in text:
        return "JSBSimScript.xsd"
    if "<system" in text:
        return "JSBSimSystem.xsd"
    if "<aerodynamics" in text:
        return "JSBSim.xsd"  # a section loaded by file: a global element of the aircraft schema
    return ""


MODEL_FILES = [*xml_files(), REPO_ROOT / "aircraft" / "P1127-reconstructed" / "P1127-reconstructed.xml",
               *sorted((REPO_ROOT / "scripts").glob("*.xml"))]


@pytest.mark.parametrize("path", MODEL_FILES, ids=lambda p: str(p.relative_to(REPO_ROOT)))
def test_xml_validates_against_jsbsim_schema(path, schema_dir):
    name = _schema_for(path)
    assert name, f"{path} is neither an aircraft, a system nor a script file"
    schema = lxml_etree.XMLSchema(lxml_etree.parse(str(schema_dir / name)))
    doc = lxml_etree.parse(str(path))
    assert schema.validate(doc), f"{path.name} against {name}:\n{schema.error_log}"


@pytest.mark.parametrize("aircraft", ["P1127", "P1127-reconstructed"])
def test_loads_in_python_without_warnings(aircraft):
    # JSBSim's default debug level, so that every load message is printed.
    code = ("import jsbsim; f = jsbsim.FGFDMExec(%r); f.set_aircraft_path('aircraft');"
            "f.set_engine_path('engine'); f.set_systems_path('systems');"
            "assert f.load_model(%r); f.run_ic(); print('LOADED')" % (str(REPO_ROOT), aircraft))
    env = {k: v for k, v in os.environ.items() if k != "JSBSIM_DEBUG"}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=60)
    text = out.stdout + out.stderr
    assert out.returncode == 0 and "LOADED" in text, text[-2000:]
    bad = [line for line in text.splitlines() if WARNING.search(line)]
    assert not bad, "JSBSim complained while loading P1127:\n" + "\n".join(bad)


def _jsbsim_cli():
    exe = shutil.which("jsbsim") or str(Path(sys.executable).with_name("jsbsim"))
    if not Path(exe).exists():
        pytest.skip("the jsbsim command-line program is not installed")
    return exe


def test_hover_script_runs_in_cli(tmp_path):
    """`jsbsim --root . --script scripts/hover.xml`: 30 s of attitude-held hover.

    Tolerances are the hover requirement of the P.1127 issue: altitude within
    20 ft of 500 ft and attitude within 1 deg of 6 deg after 30 s.
    """
    out = subprocess.run([_jsbsim_cli(), f"--root={REPO_ROOT}", f"--script={REPO_ROOT / 'scripts/hover.xml'}",
                          f"--outputpath={tmp_path}", "--nohighlight"], capture_output=True, text=True, cwd=tmp_path,
                         timeout=120)
    text = out.stdout + out.stderr
    assert out.returncode == 0, text[-2000:]
    bad = [line for line in text.splitlines() if WARNING.search(line)]
    assert not bad, "jsbsim complained:\n" + "\n".join(bad)
    values = dict(re.findall(r"^\s*(h_ft|theta_deg) = (\S+)", text, re.M))
    assert abs(float(values["h_ft"]) - 500.0) < 20.0, values
    assert abs(float(values["theta_deg"]) - 6.0) < 1.0, values
    # issue 21, D10: the script writes the hover's time series, as the README says
    import pandas as pd
    t = pd.read_csv(tmp_path / "hover.csv")
    assert {"h_ft", "theta_deg", "u_fps", "w_fps", "stick_in", "rcs_moment_lbft"} <= set(t.columns)
    assert t["Time"].iloc[-1] == pytest.approx(30.0, abs=0.2)


def test_loads_in_cli_with_aircraft_and_initfile(tmp_path):
    """`jsbsim --root . --aircraft P1127 --initfile hover500`: the model and its initial
    condition load and run in the command line without complaint."""
    out = subprocess.run([_jsbsim_cli(), f"--root={REPO_ROOT}", "--aircraft=P1127", "--initfile=hover500",
                          "--end=1", "--nohighlight"], capture_output=True, text=True, cwd=tmp_path, timeout=60)
    text = out.stdout + out.stderr
    assert out.returncode == 0 and "Execution beginning" in text, text[-2000:]
    bad = [line for line in text.splitlines() if WARNING.search(line)]
    assert not bad, "jsbsim complained:\n" + "\n".join(bad)


def test_cli_run_writes_under_the_output_path_and_stops_at_the_end(tmp_path):
    """`jsbsim --root <root> --script scripts/accel_transition.xml --outputpath <dir>` writes its
    CSV there, not into the root, with the contract's column names, and stops when the nozzles
    reach 0 deg (84 deg at 3.5 deg/s: 24 s), not 6 s later; no "BETA release" banner."""
    import pyanalysis
    root = pyanalysis.jsbsim_root()
    before = set(root.iterdir())
    out = subprocess.run([_jsbsim_cli(), f"--root={root}", "--script=scripts/accel_transition.xml",
                          f"--outputpath={tmp_path}", "--nohighlight"],
                         capture_output=True, text=True, timeout=120, cwd=tmp_path)
    assert out.returncode == 0, out.stderr[-2000:]
    assert set(root.iterdir()) == before
    assert "BETA" not in out.stdout
    log = pd.read_csv(tmp_path / "accel_transition.csv")
    assert {"V_kts", "alpha_deg", "nozzle_deg", "theta_deg"} <= set(log.columns)
    assert log.nozzle_deg.iloc[-1] == 0.0 and log.Time.iloc[-1] == pytest.approx(24.0, abs=0.1)


SCRIPTS = REPO_ROOT / "scripts"


def test_accel_transition_script_runs_in_the_cli(tmp_path):
    """`jsbsim --root <checkout> --script scripts/accel_transition.xml` flies the transition to
    the end: the nozzles reach 0 deg after (84 deg)/(3.5 deg/s) = 24 s."""
    exe = shutil.which("jsbsim") or str(Path(sys.executable).with_name("jsbsim"))
    if not Path(exe).exists():
        pytest.skip("the jsbsim command-line program is not installed")
    out = subprocess.run([exe, f"--root={REPO_ROOT}", f"--script={SCRIPTS / 'accel_transition.xml'}",
                          f"--outputlogfile={tmp_path / 'acc.csv'}", "--nohighlight"],
                         capture_output=True, text=True, timeout=120, cwd=tmp_path)
    assert out.returncode == 0, out.stderr[-2000:]
    assert "End of the transition" in out.stdout and "executed at time: 24.0" in out.stdout
    log = pd.read_csv(tmp_path / "acc.csv")
    assert log["nozzle_deg"].iloc[-1] == 0.0 and log["V_kts"].iloc[-1] > 150.0
    # Issue 27, item 8: the t = 0 row holds the transition's controls (95 % RPM, the -1.4 in of
    # the script's start stick, both nozzles' thrust), not those before the start event (50 %
    # RPM, no thrust, stick 0), which flew the first frame.
    first = log.iloc[0]
    assert first["Time"] == 0.0 and first["rpm_pct"] == pytest.approx(95.0)
    assert first["stick_in"] == pytest.approx(-1.4) and first["thrust_cold_lbf"] > 0 and first["thrust_hot_lbf"] > 0


@pytest.fixture(scope="module")
def hover():
    """Hover at 500 ft, attitude 6 deg, flaps 50: RPM, nozzle and stick for udot = wdot = qdot = 0."""
    fdm = load_fdm()
    # first guess: thrust vertical, the Fig. 11 neutral stick (the trim finds the rest)
    return trim(fdm, FlightState(h_ft=500.0, theta_deg=6.0, nozzle_deg=84.0, rpm_pct=92.0, stick_in=-1.4))


def test_hover_script_is_current(hover):
    """scripts/hover.xml is a generated file (``python scripts/hover.py --write-script
    scripts/hover.xml``): the model's hover trim typed into a script the jsbsim CLI flies. It
    must be what the trim writes now, byte for byte (a stored copy against its generator:
    tools/mutation_check.py sets it aside)."""
    from pyanalysis.cli.hover import hover_script
    assert (REPO_ROOT / "scripts" / "hover.xml").read_text() == hover_script(hover.controls)


def test_the_scripts_start_stick_is_the_rcs_neutral_of_the_thesis():
    """scripts/accel_transition.xml starts the stick at -1.4 in (transition/stick-start-in, and
    the fcs/stick-cmd-in its <run> sets before the initial condition): the zero of Sec. III's
    M_R = (l_s + 1.4) C_2 (thesis line 512; App. B's MR=-(LS+1.4)*C7, line 2015), so the
    hold starts from the stick that demands no puffer moment."""
    from conftest import thesis_lines
    text = (SCRIPTS / "accel_transition.xml").read_text()
    typed = {name: float(v) for v, name in re.findall(r'<property value="([-\d.]+)">(transition/stick-start-in|'
                                                      r'fcs/stick-cmd-in)</property>', text)}
    assert typed == {"transition/stick-start-in": -1.4, "fcs/stick-cmd-in": -1.4}
    lines = thesis_lines()
    assert "(\\ell_s + 1.4)C_2" in lines[512 - 1] and "MR=- (LS+1.4)*C7" in lines[2015 - 1]
