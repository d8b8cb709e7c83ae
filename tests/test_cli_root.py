"""``--root DIR`` on the tools (issue 27, item 5): a user's edited copy of the model's aircraft/,
engine/ and systems/ flown, and the outputs say so; a folder that is not a model refused in one
line (exit 2), a model there that does not load one line too (exit 1).

The copies change one number, the empty weight in ``aircraft/P1127/P1127.xml``, whose effect
follows from Newton's second law and the thesis's thrust law, not from the code:

* the hover (``hover.py``): the trimmed thrust balances the weight and the intake force, so it
  rises by the weight's rise; the engine speed by that over the Sec. III thrust slope;
* the accelerating transition (``accel_transition.py``): the script's engine speed, attitude and
  nozzle schedule are the same, so for the first half second (below 1 kt, no aerodynamic force
  to speak of) the vertical force is too, and the heavier aircraft's vertical acceleration
  follows from m a + m g being unchanged;
* the nonaccelerating transition (``steady_transition.py``, slow): level flight at the same
  alpha ends wing-borne where the dynamic pressure carries the weight, at sqrt(W) times the speed.

The copies have no ``scripts/``: the tools fly the package's scripts with the copy's aircraft.
"""

import contextlib
import hashlib
import io
import json
import math
import re
import shutil
import subprocess
import sys

import pandas as pd
import pytest

from conftest import REPO_ROOT
from pyanalysis.cli import accel_transition, hover, run
from pyanalysis.model import jsbsim_root
from pyanalysis.units import KTS_TO_FPS

G0_FPS2 = 32.174
"""Standard gravity [ft/s^2]: the weight in the XML is mass times it. JSBSim's gravity at the
script's start (the equator, 500 ft) is about 0.3 % less: the tolerances below allow it."""

F_INTAKE_HOVER_LBF = 200.0 * 84.0 / 90.0
"""The jet-induced intake force at the hover's 84 deg nozzles, downward: 200 lbf x delta_j / 90 deg
(thesis Sec. III); it does not change with the weight."""

THRUST_SLOPE_LBF_PER_PCT = (6450.0 + 7500.0) / 45.0
"""Sec. III's thrust law: the 95 % static thrust (6450 lbf cold + 7500 lbf hot) over the 45 % of
engine speed from zero thrust, lbf per % RPM."""

WEIGHT = re.compile(r'(<emptywt unit="LBS">\s*)([0-9.]+)(\s*</emptywt>)')


def _copy_model(dest, weight_factor=None):
    """The package's model (aircraft/, engine/, systems/; no scripts/) copied to ``dest``, with
    the empty weight times ``weight_factor``; returns (dest, shipped weight, copy's weight)."""
    for part in ("aircraft", "engine", "systems"):
        shutil.copytree(jsbsim_root() / part, dest / part)
    aircraft = dest / "aircraft" / "P1127" / "P1127.xml"
    text = aircraft.read_text()
    (m,) = WEIGHT.finditer(text)
    shipped = float(m.group(2))
    weight = shipped if weight_factor is None else shipped * weight_factor
    aircraft.write_text(WEIGHT.sub(lambda m: f"{m.group(1)}{weight:g}{m.group(3)}", text))
    return dest, shipped, weight


def _main(main, argv):
    """A tool's main in this process: (exit code, stdout lines)."""
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        code = main(argv)
    return code, out.getvalue().splitlines()


def _options(folder):
    return json.loads((folder / "manifest.json").read_text())["options"]


# ---------------------------------------------------------------- the hover, 10 % heavier

HOVER_LINE = re.compile(r"hover trim at 500 ft, attitude 6 deg: (?P<rpm>[0-9.]+) % RPM, .*, thrust (?P<T>[0-9]+) lbf "
                        r"for a weight of (?P<W>[0-9]+) lbf")


@pytest.fixture(scope="module")
def hovers(tmp_path_factory):
    """The hover trimmed and flown 0.1 s with the shipped model and with a copy 10 % heavier."""
    base = tmp_path_factory.mktemp("hover")
    copy, _, _ = _copy_model(base / "heavier", 1.10)
    runs = {}
    for name, extra in (("shipped", []), ("heavier", ["--root", str(copy)])):
        code, lines = _main(hover.main, ["--out", str(base / f"out_{name}"), "--duration", "0.1", "--no-figures",
                                         *extra])
        assert code == 0
        (m,) = [HOVER_LINE.match(ln) for ln in lines if HOVER_LINE.match(ln)]
        runs[name] = {"lines": lines, "out": base / f"out_{name}", **{k: float(v) for k, v in m.groupdict().items()}}
    return copy, runs


def test_a_copy_ten_percent_heavier_hovers_on_that_much_more_thrust(hovers):
    """Weight +10 %: the hover's vertical balance T = W + F_I (the nozzles vertical, F_I fixed)
    puts all of the weight's rise on the thrust, so T rises by 1 + 0.1 W / (W + F_I) = 1.0986,
    and the engine speed by dW over Sec. III's 310 lbf per %. Tolerances: 1.5 % of the rise
    (JSBSim's gravity at the equator is 0.3 % under g0; the puffers' bleed moves with the engine
    speed); measured dT/dW = 0.9915, T ratio 1.0980, dN 4.16 %."""
    _, runs = hovers
    ship, heavy = runs["shipped"], runs["heavier"]
    assert heavy["W"] / ship["W"] == pytest.approx(1.10, abs=1e-4)  # the one number changed, as flown
    dW, dT = heavy["W"] - ship["W"], heavy["T"] - ship["T"]
    assert dT / dW == pytest.approx(1.0, abs=0.015), f"thrust {ship['T']:.0f} -> {heavy['T']:.0f} lbf for dW {dW:.0f}"
    expected_ratio = 1.0 + 0.1 * ship["W"] / (ship["W"] + F_INTAKE_HOVER_LBF)
    assert heavy["T"] / ship["T"] == pytest.approx(expected_ratio, abs=0.015 * 0.1), \
        f"thrust ratio {heavy['T'] / ship['T']:.4f}, expected {expected_ratio:.4f}"
    dN = heavy["rpm"] - ship["rpm"]
    assert dN == pytest.approx(dW / THRUST_SLOPE_LBF_PER_PCT, rel=0.02), \
        f"RPM {ship['rpm']} -> {heavy['rpm']} (+{dN:.2f} %), Sec. III's law gives +{dW / THRUST_SLOPE_LBF_PER_PCT:.2f} %"


def test_the_hover_names_the_root_it_flew(hovers):
    """The printed output's first line and the manifest name the copy; the shipped run's do not."""
    copy, runs = hovers
    assert runs["heavier"]["lines"][0] == f"model: {copy.resolve()} (not the shipped model)"
    assert not any(ln.startswith("model:") for ln in runs["shipped"]["lines"])
    assert _options(runs["heavier"]["out"])["root"] == str(copy.resolve())
    assert _options(runs["shipped"]["out"])["root"] is None


# ---------------------------------------------------------------- the accelerating transition, 5 % heavier

@pytest.fixture(scope="module")
def transitions(tmp_path_factory):
    """The accelerating transition (no figures) with the shipped model and with a copy 5 %
    heavier: 10 % heavier it comes down (test below)."""
    base = tmp_path_factory.mktemp("accel")
    copy, _, _ = _copy_model(base / "heavier", 1.05)
    assert not (copy / "scripts").exists()
    runs = {}
    for name, extra in (("shipped", []), ("heavier", ["--root", str(copy)])):
        out = base / f"out_{name}"
        code, lines = _main(accel_transition.main, ["--out", str(out), "--quiet", "--no-figures", *extra])
        assert code == 0
        runs[name] = {"lines": lines, "out": out, "ts": pd.read_csv(out / "timeseries.csv", comment="#")}
    return copy, runs


def _mean_vertical_acceleration(ts, t_s):
    """Mean vertical acceleration [ft/s^2] from rest to ``t_s``: the climb rate V sin(gamma) there over t."""
    row = ts[ts.t_s.sub(t_s).abs() < 1e-6].iloc[0]
    return row.V_kts * KTS_TO_FPS * math.sin(math.radians(row.gamma_deg)) / t_s


def test_a_heavier_copy_lifts_off_slower_by_newtons_second_law(transitions):
    """Weight +5 % at the script's 95 % RPM: over the first 0.5 s (below 1 kt) thrust, intake force
    and attitude are the shipped run's, so m (a + g) is too: a_heavy = (a + g) / 1.05 - g, a drop
    of (a + g) 0.05 / 1.05. Tolerance 1.5 % of the drop (JSBSim's gravity 0.3 % under g0, the
    ram thrust of the faster shipped run); measured 0.994 of it (2.00 -> 0.38 ft/s^2)."""
    _, runs = transitions
    a_ship = _mean_vertical_acceleration(runs["shipped"]["ts"], 0.5)
    a_heavy = _mean_vertical_acceleration(runs["heavier"]["ts"], 0.5)
    drop = (a_ship + G0_FPS2) * (1.0 - 1.0 / 1.05)
    assert a_ship - a_heavy == pytest.approx(drop, rel=0.015), \
        f"vertical acceleration {a_ship:.3f} -> {a_heavy:.3f} ft/s^2, Newton's law gives a drop of {drop:.3f}"
    # and afterwards: the heavier aircraft ends the transition slower
    assert runs["heavier"]["ts"].V_kts.iloc[-1] < runs["shipped"]["ts"].V_kts.iloc[-1]


def test_the_transition_names_the_root_it_flew(transitions):
    """The summary's first line, the manifest's options and the report's Options table (report.md
    and report.html) name the copy; the shipped run's report says it flew the shipped model."""
    copy, runs = transitions
    heavy, ship = runs["heavier"], runs["shipped"]
    label = f"{copy.resolve()} (not the shipped model)"
    assert heavy["lines"][0] == f"model: {label}"
    assert not any(ln.startswith("model:") for ln in ship["lines"])
    assert _options(heavy["out"])["root"] == str(copy.resolve())
    assert f"| model root | {label} |" in (heavy["out"] / "report.md").read_text()
    assert str(copy.resolve()) in (heavy["out"] / "report.html").read_text()
    assert "| model root | the shipped model |" in (ship["out"] / "report.md").read_text()


def test_a_copy_ten_percent_heavier_comes_down_in_the_transition(tmp_path, capsys):
    """At the script's 95 % RPM the Pegasus gives 13950 lbf (Sec. III), less than 1.1 x 13000 lbf
    plus the intake force: the aircraft sinks from the start and the run stops in one line."""
    copy, _, weight = _copy_model(tmp_path / "heavier", 1.10)
    assert 6450.0 + 7500.0 < weight + F_INTAKE_HOVER_LBF
    code = run(lambda: accel_transition.main(["--root", str(copy), "--out", str(tmp_path / "o"), "--quiet",
                                              "--no-figures"]), accel_transition.PROG, exiting=False)
    err = [ln for ln in capsys.readouterr().err.splitlines() if ln.strip()]
    assert code == 1 and len(err) == 1 and "came down" in err[0], err


def test_the_tools_limits_are_read_from_the_root(tmp_path, capsys):
    """The checks before the flight read the copy's XML, not the package's: a nozzle travel cut
    to 90 deg refuses --nozzle0 95 (the shipped 98.5 deg would take it)."""
    copy, _, _ = _copy_model(tmp_path / "copy")
    fcs = copy / "systems" / "P1127-fcs.xml"
    text = fcs.read_text()
    assert text.count("<max>98.5</max>") == 1
    fcs.write_text(text.replace("<max>98.5</max>", "<max>90.0</max>"))
    with pytest.raises(SystemExit) as e:
        accel_transition.main(["--root", str(copy), "--nozzle0", "95", "--out", str(tmp_path / "o")])
    err = [ln for ln in capsys.readouterr().err.splitlines() if ln.strip()]
    assert e.value.code == 2 and len(err) == 1 and "0 to 90 deg" in err[0], err


# ---------------------------------------------------------------- not a model, a broken model

def _script(tool, *args):
    return subprocess.run([sys.executable, str(REPO_ROOT / "scripts" / f"{tool}.py"), *map(str, args)],
                          capture_output=True, text=True, timeout=120)


@pytest.mark.parametrize("tool", ["accel_transition", "hover", "steady_transition"])
def test_a_folder_that_is_not_a_model_is_refused_in_one_line(tool, tmp_path):
    """An empty folder: exit 2, ``prog: error: --root DIR: ...`` naming what is missing, nothing on
    stdout, no traceback, before anything is flown or written."""
    empty = tmp_path / "empty"
    empty.mkdir()
    r = _script(tool, "--root", empty, "--out", tmp_path / "o")
    err = [ln for ln in r.stderr.splitlines() if ln.strip()]
    assert r.returncode == 2 and len(err) == 1 and not r.stdout, r.stderr
    assert err[0].startswith(f"{tool}.py: error: --root {empty}: ") and "aircraft/P1127/P1127.xml" in err[0], err
    assert "Traceback" not in r.stderr and not (tmp_path / "o").exists()


@pytest.mark.parametrize("case", ["missing", "a file", "no systems", "reconstructed data set"])
def test_what_is_not_a_model_says_why(case, tmp_path, capsys):
    """A folder that does not exist, a file, a copy without systems/, a copy without the data
    set's aircraft: one line each, exit 2."""
    root, argv, why = tmp_path / "root", [], {"missing": "no such folder", "a file": "is a file",
                                               "no systems": "no systems/",
                                               "reconstructed data set": "P1127-reconstructed/P1127-reconstructed.xml"}[case]
    if case == "a file":
        root.write_text("")
    elif case != "missing":
        _copy_model(root)
        if case == "no systems":
            shutil.rmtree(root / "systems")
        else:
            shutil.rmtree(root / "aircraft" / "P1127-reconstructed")
            argv = ["--dataset", "reconstructed"]
    with pytest.raises(SystemExit) as e:
        hover.main(["--root", str(root), "--out", str(tmp_path / "o"), *argv])
    err = [ln for ln in capsys.readouterr().err.splitlines() if ln.strip()]
    assert e.value.code == 2 and len(err) == 1 and f"--root {root}: " in err[0] and why in err[0], err


def _break_xml(root):
    """systems/P1127-fcs.xml no longer well-formed (a closing tag removed)."""
    fcs = root / "systems" / "P1127-fcs.xml"
    text = fcs.read_text()
    i = text.index("</channel>")
    fcs.write_text(text[:i] + text[i + len("</channel>"):])
    return fcs


def _missing_system(root):
    """Well-formed XML that JSBSim cannot load: the aircraft names a system file that is not there."""
    aircraft = root / "aircraft" / "P1127" / "P1127.xml"
    text = aircraft.read_text()
    assert text.count('<system file="P1127-attitude-hold"/>') == 1
    aircraft.write_text(text.replace('<system file="P1127-attitude-hold"/>', '<system file="P1127-no-such-system"/>'))
    return "P1127-no-such-system"


@pytest.mark.parametrize("tool", ["accel_transition", "hover"])
@pytest.mark.parametrize("breakage", ["not well-formed", "a system file missing"])
def test_a_model_that_does_not_load_is_one_line_and_exit_1(tool, breakage, tmp_path):
    """The folder is a model but JSBSim (or the XML parser before it) refuses it: one line on
    stderr naming the file and the cause, exit 1, nothing on stdout (JSBSim prints its reasons
    on stdout: caught and put in the line), no traceback."""
    copy, _, _ = _copy_model(tmp_path / "copy")
    named = _break_xml(copy).name if breakage == "not well-formed" else _missing_system(copy)
    r = _script(tool, "--root", copy, "--out", tmp_path / "o", "--no-figures")
    err = [ln for ln in r.stderr.splitlines() if ln.strip()]
    assert r.returncode == 1 and len(err) == 1 and not r.stdout.strip(), (r.stdout, r.stderr)
    assert err[0].startswith(f"{tool}.py: ") and named in err[0] and "Traceback" not in r.stderr, err


# ---------------------------------------------------------------- the tools that do not take a root

@pytest.mark.parametrize("tool,argv", [("reconstruct", ["--page-only", "--docs", "x"]), ("validate_table1", ["--out", "x.md"]),
                                       ("design_study", ["x.toml"]), ("handling_qualities", ["--page"])])
def test_the_tools_that_refuse_a_root_say_why(tool, argv, tmp_path, capsys):
    """reconstruct.py, validate_table1.py (they rewrite the shipped model's pages and fit),
    design_study.py (its store and its Dask workers know no root) and handling_qualities.py
    --page refuse --root in one line, exit 2; their --help says why."""
    import importlib
    module = importlib.import_module(f"pyanalysis.cli.{tool}")
    copy, _, _ = _copy_model(tmp_path / "copy")
    with pytest.raises(SystemExit) as e:
        module.main(["--root", str(copy), *argv])
    err = [ln for ln in capsys.readouterr().err.splitlines() if ln.strip()]
    assert e.value.code == 2 and len(err) == 1 and f"--root {copy}: " in err[0], err
    if tool != "handling_qualities":
        with pytest.raises(SystemExit):
            module.main(["--help"])
        assert "--root DIR not taken by this tool: " in " ".join(capsys.readouterr().out.split())


# ---------------------------------------------------------------- slow: whole tools on a copy

@pytest.mark.slow
def test_a_heavier_copy_is_wing_borne_at_root_w_times_the_speed(tmp_path):
    """The nonaccelerating transition: level flight at alpha 6 deg ends (nozzles aft) where lift
    and the thrust's share carry the weight; at the same alpha every force but the weight scales
    with the dynamic pressure, so W +10 % ends at sqrt(1.1) = 1.0488 times the speed. Tolerance
    0.5 % (the hot thrust's speed slope and the ram drag are not in q); measured 1.0498."""
    copy, _, _ = _copy_model(tmp_path / "heavier", 1.10)
    ends = {}
    for name, extra in (("shipped", []), ("heavier", ["--root", str(copy)])):
        out = tmp_path / f"out_{name}"
        r = _script("steady_transition", "--out", out, "--dv", "50", "--quiet", "--no-figures", *extra)
        assert r.returncode == 0, r.stderr
        ends[name] = pd.read_csv(out / "timeseries.csv", comment="#").V_kts.iloc[-1]
        if extra:
            assert r.stdout.splitlines()[0] == f"model: {copy.resolve()} (not the shipped model)"
            assert f"| model root | {copy.resolve()} (not the shipped model) |" in (out / "report.md").read_text()
    assert ends["heavier"] / ends["shipped"] == pytest.approx(math.sqrt(1.1), rel=0.005), ends


@pytest.mark.slow
def test_design_sas_writes_the_copys_sas_not_the_packages(tmp_path):
    """design_sas.py --root DIR designs on DIR's model and writes DIR's systems/P1127-sas.xml; the
    package's file is untouched. Designed on an unchanged copy it is the package's, byte for byte
    (the committed SAS is what the design writes, issue 27, item 9)."""
    copy, _, _ = _copy_model(tmp_path / "copy")
    shipped = jsbsim_root() / "systems" / "P1127-sas.xml"
    before = hashlib.sha256(shipped.read_bytes()).hexdigest()
    mine = copy / "systems" / "P1127-sas.xml"
    mine.write_text(mine.read_text() + "<!-- the copy's, before the design -->\n")  # to see it rewritten
    r = _script("design_sas", "--root", copy)
    assert r.returncode == 0, r.stderr
    assert r.stdout.splitlines()[0] == f"model: {copy.resolve()} (not the shipped model)"
    assert hashlib.sha256(shipped.read_bytes()).hexdigest() == before
    assert mine.read_bytes() == shipped.read_bytes()


@pytest.mark.slow
def test_handling_qualities_flies_the_root(tmp_path):
    """handling_qualities.py --root DIR flies DIR's model (here an unchanged copy: the same levels
    as the shipped model's, every flight of it through the root) and says so."""
    copy, _, _ = _copy_model(tmp_path / "copy")
    out = {}
    for name, extra in (("shipped", []), ("copy", ["--root", copy])):
        out[name] = tmp_path / f"out_{name}"
        r = _script("handling_qualities", "--out", out[name], "--quiet", "--no-figures", *extra)
        assert r.returncode == 0, r.stderr
    assert r.stdout.splitlines()[0] == f"model: {copy.resolve()} (not the shipped model)"
    assert _options(out["copy"])["root"] == str(copy.resolve())
    assert (out["copy"] / "handling_qualities.csv").read_bytes() == (out["shipped"] / "handling_qualities.csv").read_bytes()


def test_a_model_with_no_body_is_refused_naming_it_and_leaves_no_folder(tmp_path):
    """Issue 27, item 9: a negative empty weight loaded, and the flight's crash was blamed on
    the nozzle rate. Now the tools refuse it in one line naming the weight and the XML element
    (exit 1), and leave no output folder behind (they left an empty one)."""
    import shutil
    import subprocess
    import sys

    from pyanalysis.model import jsbsim_root
    copy = tmp_path / "model"
    for part in ("aircraft", "engine", "systems"):
        shutil.copytree(jsbsim_root() / part, copy / part)
    xml = copy / "aircraft" / "P1127" / "P1127.xml"
    text = xml.read_text()
    assert text.count('<emptywt unit="LBS"> 13000 </emptywt>') == 1
    xml.write_text(text.replace('<emptywt unit="LBS"> 13000 </emptywt>', '<emptywt unit="LBS"> -13000 </emptywt>'))
    for tool in ("accel_transition.py", "hover.py"):
        out = tmp_path / tool / "deeper"
        r = subprocess.run([sys.executable, str(REPO_ROOT / "scripts" / tool), "--root", str(copy), "--out", str(out),
                            "--no-figures"], capture_output=True, text=True, timeout=120)
        lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
        assert r.returncode == 1 and len(lines) == 1, r.stderr
        assert "the weight is -13000 lbf, not positive" in lines[0] and "<emptywt>" in lines[0]
        assert not (tmp_path / tool).exists()


def test_a_non_number_in_the_xml_is_named_with_its_file_and_line(tmp_path):
    """Issue 27, item 9: JSBSim's "Expecting a numeric attribute value, but got: abc" named no
    file or line; the one line now ends with where the value stands (the empty weight's line
    of the aircraft file, found here independently by reading the file)."""
    import shutil

    from pyanalysis.errors import ModelFileError
    from pyanalysis.model import jsbsim_root, load_fdm
    copy = tmp_path / "model"
    for part in ("aircraft", "engine", "systems"):
        shutil.copytree(jsbsim_root() / part, copy / part)
    xml = copy / "aircraft" / "P1127" / "P1127.xml"
    lines = xml.read_text().splitlines(keepends=True)
    (n,) = [i for i, ln in enumerate(lines, 1) if "<emptywt" in ln]
    lines[n - 1] = lines[n - 1].replace("13000", "abc")
    xml.write_text("".join(lines))
    with pytest.raises(ModelFileError, match=rf"but got: abc \(at aircraft/P1127/P1127.xml:{n}\)"):
        load_fdm(copy)
