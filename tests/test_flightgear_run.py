"""pyanalysis.flightgear.run: FlightGear run headless, everything of it that runs without FlightGear.

FlightGear itself is flown in tests/test_flightgear.py. Here ``fgfs`` and ``Xvfb`` are stood in
for (monkeypatched ``shutil.which``, ``subprocess.Popen`` and the virtual display), and what the
module documents is checked against its own documentation, the contract a caller relies on:

* where ``fgfs`` and ``Xvfb`` are looked for (the PATH, then Debian's /usr/games), and the
  one-line error with the package to install when they are not there;
* the headless options are well-formed fgfs options (``--name``, ``--name=value``,
  ``--prop:/path=value``), each given once, logging at ``info`` (the Nasal's ``print`` lines are
  the channel);
* the command :func:`run` starts (the aircraft folder as an absolute ``--fg-aircraft``, the
  aircraft, the headless options, the Nasal module, the caller's options last), its environment
  (the virtual display, software rendering, a private FG_HOME), the Nasal file in place while it
  runs and removed after, the display stopped;
* a FlightGear that ends, or runs out of time, before the Nasal says ``DONE``: an InputError
  with the reason and the log's last lines.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from pyanalysis.errors import InputError
from pyanalysis.flightgear import run as R


class _Display:
    """Xvfb's stand-in: records that it was stopped."""

    def __init__(self):
        self.stopped = False

    def terminate(self):
        self.stopped = True

    def wait(self, timeout=None):
        return 0


class _FlightGear:
    """``subprocess.Popen``'s stand-in for fgfs: writes ``log`` into its stdout (FlightGear's log
    file), and has ended with ``code`` (None: still running until terminated)."""

    calls: list = []

    def __init__(self, log: str, code=None, nasal: Path | None = None):
        self.log, self.code, self.nasal = log, code, nasal

    def __call__(self, cmd, env=None, stdout=None, **kw):
        self.cmd, self.env, self.kw = cmd, env, kw
        self.nasal_text = self.nasal.read_text() if self.nasal and self.nasal.exists() else None
        stdout.write(self.log)
        stdout.flush()
        self.returncode = self.code
        return self

    def poll(self):
        return self.returncode

    def terminate(self):
        self.returncode = -15

    def kill(self):
        self.returncode = -9

    def wait(self, timeout=None):
        return self.returncode


@pytest.fixture
def fake(monkeypatch, tmp_path):
    """fgfs found, a display started: returns (aircraft folder, display, install(fg))."""
    monkeypatch.setattr(R, "fgfs_path", lambda: "/opt/fg/bin/fgfs")
    display = _Display()
    monkeypatch.setattr(R, "_start_xvfb", lambda: (display, ":42"))
    aircraft = tmp_path / "fg-aircraft"
    (aircraft / "P1127" / "Nasal").mkdir(parents=True)

    def install(fg):
        monkeypatch.setattr(R.subprocess, "Popen", fg)
        return fg
    return aircraft, display, install


def test_fgfs_is_looked_for_on_the_path_then_in_debians_games_folder(monkeypatch):
    """The PATH's ``fgfs`` first; else Debian's /usr/games/fgfs (off the default PATH); else an
    InputError saying how to install it (``apt-get install flightgear``)."""
    assert R.FGFS_CANDIDATES == ("fgfs", "/usr/games/fgfs")
    monkeypatch.setattr(R.shutil, "which", {"fgfs": "/opt/fg/bin/fgfs", "/usr/games/fgfs": "/usr/games/fgfs"}.get)
    assert R.fgfs_path() == "/opt/fg/bin/fgfs"
    monkeypatch.setattr(R.shutil, "which", {"/usr/games/fgfs": "/usr/games/fgfs"}.get)
    assert R.fgfs_path() == "/usr/games/fgfs"
    monkeypatch.setattr(R.shutil, "which", lambda name: None)
    with pytest.raises(InputError, match="apt-get install flightgear"):
        R.fgfs_path()


def test_xvfb_missing_says_how_to_install_it(monkeypatch):
    """No Xvfb on the PATH: an InputError naming the package (``apt-get install xvfb``)."""
    monkeypatch.setattr(R.shutil, "which", lambda name: None)
    with pytest.raises(InputError, match="apt-get install xvfb"):
        R.xvfb_path()
    monkeypatch.setattr(R.shutil, "which", {"Xvfb": "/usr/bin/Xvfb"}.get)
    assert R.xvfb_path() == "/usr/bin/Xvfb"


def test_headless_options_are_well_formed_and_log_at_info():
    """Every headless option is an fgfs option, ``--name``, ``--name=value`` or
    ``--prop:/path=value``; no option is given twice (a later one would silently win); the log is
    at ``info``, where the Nasal's ``print`` lines appear (the module's channel), and sound, the
    scenery download and the weather fetch are off (no network)."""
    form = re.compile(r"--[a-z][a-z-]*(=[^\s=]+)?|--prop:/[\w/-]+=[\w.-]+")
    names = []
    for o in R.HEADLESS_OPTIONS:
        assert form.fullmatch(o), o
        names.append(o.split("=", 1)[0])
    assert len(names) == len(set(names))
    assert "--log-level=info" in R.HEADLESS_OPTIONS
    assert {"--disable-sound", "--disable-terrasync", "--disable-real-weather-fetch"} <= set(R.HEADLESS_OPTIONS)


def test_the_command_environment_and_nasal_of_a_run(fake):
    """A run whose FlightGear prints ``DONE``: the command is fgfs, the aircraft folder as an
    absolute ``--fg-aircraft``, ``--aircraft=P1127``, the headless options in order, the Nasal
    module ``p1127run`` from Aircraft/P1127/Nasal/run.nas, then the caller's options; the
    environment has the virtual display, software rendering and a private FG_HOME in the work
    folder; the Nasal is in place when FlightGear starts and removed after; the display is
    stopped; the log is returned. (About 1 s: the run polls the log once a second.)"""
    aircraft, display, install = fake
    nasal = aircraft / "P1127" / "Nasal" / "run.nas"
    fg = install(_FlightGear("loading\nP1127 hover 0.1 ft\n" + R.DONE + "\n", nasal=nasal))
    work = aircraft.parent / "work"
    text = R.run(aircraft, 'print("P1127DONE");', options=("--in-air", "--altitude=500"), timeout_s=30,
                 work_dir=work)
    assert R.DONE in text and "P1127 hover 0.1 ft" in text
    n = len(R.HEADLESS_OPTIONS)
    assert fg.cmd[:2] == ["/opt/fg/bin/fgfs", f"--fg-aircraft={aircraft.resolve()}"]
    assert Path(fg.cmd[1].split("=", 1)[1]).is_absolute()
    assert fg.cmd[2] == "--aircraft=P1127"
    assert tuple(fg.cmd[3:3 + n]) == R.HEADLESS_OPTIONS
    assert fg.cmd[3 + n:] == ["--prop:/nasal/p1127run/file=Aircraft/P1127/Nasal/run.nas", "--in-air", "--altitude=500"]
    assert fg.env["DISPLAY"] == ":42" and fg.env["LIBGL_ALWAYS_SOFTWARE"] == "1"
    assert fg.env["FG_HOME"] == str(work / "home") and (work / "home").is_dir()
    assert fg.nasal_text == 'print("P1127DONE");'
    assert not nasal.exists() and display.stopped
    assert (work / "fgfs.log").read_text() == text


def test_a_flightgear_that_ends_before_done_is_an_error(fake):
    """FlightGear ending (code 1) before the Nasal says ``DONE``: an InputError with the code and
    the log's last lines; the display is stopped and the Nasal removed all the same."""
    aircraft, display, install = fake
    install(_FlightGear("a\nb\nc\nFatal error: no aircraft P1127\n", code=1))
    with pytest.raises(InputError, match=r"ended with code 1 .*Fatal error: no aircraft P1127"):
        R.run(aircraft, "", timeout_s=30)
    assert display.stopped and not (aircraft / "P1127" / "Nasal" / "run.nas").exists()


def test_a_flightgear_that_runs_out_of_time_is_stopped_and_an_error(fake):
    """FlightGear still running at the time bound, no ``DONE``: it is stopped and the run is an
    InputError saying it timed out. (About 1 s.)"""
    aircraft, display, install = fake
    fg = install(_FlightGear("still loading scenery\n"))
    with pytest.raises(InputError, match="timed out before the run finished: still loading scenery"):
        R.run(aircraft, "", timeout_s=0.2)
    assert fg.returncode == -15 and display.stopped


def test_no_flightgear_is_refused_before_anything_starts(monkeypatch, tmp_path):
    """Without fgfs the run is refused at once: no display is started, no Nasal written."""
    monkeypatch.setattr(R.shutil, "which", lambda name: None)
    started = []
    monkeypatch.setattr(R, "_start_xvfb", lambda: started.append(1))
    (tmp_path / "P1127" / "Nasal").mkdir(parents=True)
    with pytest.raises(InputError, match="FlightGear not found"):
        R.run(tmp_path, "print(1);")
    assert not started and not (tmp_path / "P1127" / "Nasal" / "run.nas").exists()
