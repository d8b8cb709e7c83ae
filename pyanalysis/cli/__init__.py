"""The command-line tools, and the plumbing they share: one-line errors, exit codes.

Each tool is a module here with a ``main(argv)`` (``scripts/*.py`` are thin
entry points to them). Bad arguments exit 2 with one line (``prog: error:
...``), never a usage dump or a traceback; an output path that cannot be
written is refused before any work; a model error (a trim that does not
converge, a state outside the model's range) exits 1 with one line naming it.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

from ..errors import ModelError

__all__ = ["OneLineParser", "dataset_option", "figures_option", "form_option", "model_root", "path_arg", "positive", "root_label", "root_option", "run",
           "writable_folder"]


class OneLineParser(argparse.ArgumentParser):
    """argparse with a one-line error and exit code 2."""

    def error(self, message):
        """Print ``prog: error: message`` on one line and exit with code 2.

        Parameters
        ----------
        message : str
        """
        self.exit(2, f"{self.prog}: error: {message}\n")


def dataset_option(ap: argparse.ArgumentParser) -> None:
    """``--dataset``, its choices the data-set registry's (:data:`pyanalysis.model.datasets.DATASETS`:
    issue 28, they were typed by hand in four tools).

    Parameters
    ----------
    ap : argparse.ArgumentParser
    """
    from ..model.datasets import DATASETS
    ap.add_argument("--dataset", choices=list(DATASETS), default="independent",
                    help="the P.1127 data set: the independent estimates (default) or a reconstruction "
                         "from the thesis's reported transition (docs/reconstruction.md)")


def form_option(ap: argparse.ArgumentParser, forms=None, help: str | None = None) -> None:
    """``--form``, its choices the closed form's registry (:data:`pyanalysis.thesis.forms.FORMS`,
    or the subset ``forms`` a tool evaluates in).

    Parameters
    ----------
    ap : argparse.ArgumentParser
    forms : sequence of str, optional
        The forms the tool takes, each one of FORMS; default all.
    help : str, optional
        The option's help; default the three forms described.
    """
    from ..thesis.forms import FORMS
    forms = list(FORMS if forms is None else forms)
    if not set(forms) <= set(FORMS):
        raise ValueError(f"forms {forms} not all in the registry's {FORMS}")
    ap.add_argument("--form", choices=forms, default="derived",
                    help=help or "the form of the closed form: derived exactly (default; what the FDM computes), "
                                 "Sec. IV as printed, or as the Appendix B program computed it (docs/errata.md)")


def figures_option(ap: argparse.ArgumentParser, what: str = "the figures into OUT/figures") -> None:
    """``--figures`` / ``--no-figures``, the same on every tool: figures are drawn by default
    (issue 27), and the folder is written whole, so an earlier run's figures go with it.

    Parameters
    ----------
    ap : argparse.ArgumentParser
    what : str
        What the option draws, for its help.
    """
    ap.add_argument("--figures", action=argparse.BooleanOptionalAction, default=True,
                    help=f"draw {what} (the default); --no-figures skips them, for speed (the folder is "
                         "written whole: an earlier run's figures go with it)")


def positive(name: str):
    """An argparse type: a float > 0, with a one-line error naming the option.

    Parameters
    ----------
    name : str
        The option's name, for the message.
    """
    def parse(text):
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be a number, got {text!r}")
        if not (v > 0 and math.isfinite(v)):
            raise argparse.ArgumentTypeError(f"{name} must be a positive finite number, got {text}")
        return v
    return parse


def count(name: str, least: int = 1):
    """An argparse type: a whole number of at least ``least`` (one line on anything else).

    Parameters
    ----------
    name : str
        The option, for the message.
    least : int
        The smallest accepted.
    """
    def parse(text):
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be a whole number, got {text!r}") from None
        if v < least:
            raise argparse.ArgumentTypeError(f"{name} must be at least {least}, got {v}")
        return v
    return parse


def seed(name: str):
    """An argparse type: a random seed, a whole number 0 to 2**32 - 1 (numpy's range).

    Parameters
    ----------
    name : str
        The option, for the message.
    """
    def parse(text):
        v = count(name, 0)(text)
        if v > 2**32 - 1:
            raise argparse.ArgumentTypeError(f"{name} must be at most 2**32 - 1, got {v}")
        return v
    return parse


def path_arg(name: str):
    """An argparse type: a file or folder path, refusing an empty one (``Path("")`` is the
    current folder, which would write the outputs where the user did not ask).

    Parameters
    ----------
    name : str
        The option's name, for the message.
    """
    def parse(text):
        if not text.strip():
            raise argparse.ArgumentTypeError(f"{name} must name a path, got {text!r}")
        return Path(text)
    return parse


ROOT_HELP = ("a JSBSim root holding an edited copy of the model's aircraft/, engine/ and systems/ "
             "(default: the model shipped in the package)")
"""``--root``'s help, the same on every tool that takes it."""


def root_option(ap: argparse.ArgumentParser, refused: str | None = None) -> None:
    """``--root DIR``, the same on every tool (issue 27): fly a user's edited copy of the model.
    Check it after parsing with :func:`model_root`.

    Parameters
    ----------
    ap : argparse.ArgumentParser
    refused : str, optional
        Why this tool does not take a root (its help says so, and :func:`model_root`
        refuses one in one line); None for a tool that flies it.
    """
    text = (f"{ROOT_HELP}; the package's scripts fly DIR's aircraft, DIR needs no scripts/" if refused is None
            else f"not taken by this tool: {refused}")
    ap.add_argument("--root", type=path_arg("--root"), default=None, metavar="DIR", help=text)


def model_root(ap: argparse.ArgumentParser, root: Path | None, dataset: str = "independent",
               refused: str | None = None) -> Path | None:
    """Check ``--root`` before any work: DIR holds the data set's aircraft file
    (``aircraft/P1127/P1127.xml`` for the independent one), ``engine/`` and ``systems/``;
    else exit 2 with one line. A model that is there and fails to load is a
    :class:`~pyanalysis.errors.ModelError` later (one line, exit 1, :func:`run`).

    Parameters
    ----------
    ap : argparse.ArgumentParser
        The tool's parser.
    root : Path or None
        ``args.root``.
    dataset : str
        The data set flown (:mod:`pyanalysis.model.datasets`): its aircraft must be in DIR.
    refused : str, optional
        As :func:`root_option`: any DIR is refused with this reason.

    Returns
    -------
    Path or None
        DIR resolved (the manifest and the report name it so), or None without ``--root``.
    """
    if root is None:
        return None
    if refused is not None:
        ap.error(f"--root {root}: not taken by this tool: {refused}")
    from ..model.datasets import aircraft_name
    if not root.is_dir():
        ap.error(f"--root {root}: {'is a file, not a folder' if root.exists() else 'no such folder'}")
    name = aircraft_name(dataset)
    parts = {f"aircraft/{name}/{name}.xml": (root / "aircraft" / name / f"{name}.xml").is_file(),
             "engine/": (root / "engine").is_dir(), "systems/": (root / "systems").is_dir()}
    missing = [part for part, there in parts.items() if not there]
    if missing:
        ap.error(f"--root {root}: not a JSBSim root of the P.1127: no {', no '.join(missing)} (copy aircraft/, engine/ "
                 "and systems/ from the folder `python -m pyanalysis root` prints)")
    return root.resolve()


def root_label(root: Path | str | None) -> str:
    """The model a run flew, as its outputs name it: ``the shipped model``, or DIR with
    ``(not the shipped model)``.

    Parameters
    ----------
    root : path or None
        ``--root``, checked (:func:`model_root`).
    """
    from ..model import jsbsim_root
    if root is None or Path(root).resolve() == jsbsim_root():
        return "the shipped model"
    return f"{root} (not the shipped model)"


def writable_file(ap: argparse.ArgumentParser, option: str, path: Path) -> Path:
    """Check, before any work, that ``path`` can be written as a file (its folder exists and
    takes a new file; an existing file opens for writing); else exit 2 with one line.

    Parameters
    ----------
    ap : argparse.ArgumentParser
        The tool's parser.
    option : str
        The option's name, for the message.
    path : Path
    """
    import tempfile
    path = Path(path)
    if path.is_dir():
        ap.error(f"{option} {path}: is a folder, not a file")
    folder = path.parent if str(path.parent) else Path(".")
    if not folder.is_dir():
        ap.error(f"{option} {path}: its folder {folder} does not exist")
    try:
        if path.exists():
            with open(path, "a"):
                pass
        with tempfile.NamedTemporaryFile(dir=folder, prefix=".p1127-write-check-"):
            pass
    except OSError as e:
        ap.error(f"{option} {path}: {e.strerror or e}")
    return path


def installed_copy(path: Path) -> bool:
    """Whether ``path`` lies in an installed package (site-packages), not a checkout.

    Parameters
    ----------
    path : Path
    """
    return any(part in ("site-packages", "dist-packages") for part in Path(path).resolve().parts)


def checkout_root() -> Path | None:
    """The repository this package runs from (the folder holding ``pyproject.toml`` and
    ``docs/``), or None for an installed copy: the page-writing tools default to the
    checkout's ``docs/`` and, outside one, ask for the folder instead of making ``./docs``
    wherever they run (issue 21, D10).
    """
    root = Path(__file__).resolve().parents[2]
    if installed_copy(root) or not ((root / "pyproject.toml").is_file() and (root / "docs").is_dir()):
        return None
    return root


def writable_folder(ap: argparse.ArgumentParser, option: str, path: Path, file: Path | None = None,
                    keep: bool = True) -> Path:
    """Check, before any work, that ``path`` is or can be made a writable folder; else
    exit 2 with one line naming ``option`` and what was given.

    Parameters
    ----------
    ap : argparse.ArgumentParser
        The tool's parser (its ``error`` gives the one line).
    option : str
        The option's name, for the message.
    path : Path
        The folder.
    file : Path, optional
        The file the option gave, when ``path`` is its folder: the message names the file
        first (issue 27, item 9: ``--out /proc/x.csv`` was refused as ``--out /proc``).
    keep : bool
        Keep the folders the check made. False for a tool that writes through
        :class:`staged`, which makes them when its run is complete: a run that fails leaves
        no empty folder behind (issue 27, item 9).
    """
    from ..report.csvfile import check_writable
    missing = [q for q in (Path(path), *Path(path).parents) if not q.exists()]
    try:
        checked = check_writable(path)
    except OSError as e:
        what = f"{option} {file}: its folder {path}" if file is not None else f"{option} {path}"
        ap.error(f"{what} cannot be written ({e.strerror or e})")
    if not keep:
        for q in missing:  # deepest first
            q.rmdir()
    return checked


MANIFEST = "manifest.json"
"""The file in each output folder that says what wrote it (:class:`staged`)."""


class staged:
    """Write a tool's output folder whole: into a hidden sibling, swapped into place when the
    run is complete (issue 27: an interrupted run left a folder of new and old files that looked
    complete). An interrupted or failed run leaves the earlier folder as it was and removes its
    own partial one.

    The folder gets ``manifest.json``: the tool, its options, the package version and each
    file's SHA-256. A folder another tool wrote (its manifest names another tool), or one
    holding files and no manifest (not a tool's output: replacing it would delete them), is
    refused in one line (:class:`~pyanalysis.errors.InputError`).

    Use::

        with staged(out, PROG, vars(args)) as work:
            ... write into work ...
    """

    def __init__(self, out: Path, tool: str, options: dict):
        """Check the folder (before anything is flown): raises InputError as above."""
        import json
        from ..errors import InputError
        self.out, self.tool, self.options = Path(out), tool, options
        out = self.out
        if out.is_dir():
            manifest = out / MANIFEST
            if manifest.is_file():
                try:
                    owner = json.loads(manifest.read_text()).get("tool")
                except ValueError:
                    owner = None
                if owner != self.tool:
                    raise InputError(f"--out {out}: holds the outputs of {owner or 'an unknown tool'}, not "
                                     f"{self.tool}'s: give each tool its own folder")
            elif any(out.iterdir()):
                raise InputError(f"--out {out}: holds files no run of {self.tool} wrote (no {MANIFEST}; "
                                 "an earlier version's outputs have none): give another folder, or empty it")

    def __enter__(self) -> Path:
        import os
        self.made = [q for q in self.out.parents if not q.exists()]  # removed again if the run fails
        self.work = self.out.parent / f".{self.out.name}.partial-{os.getpid()}"
        if self.work.exists():
            import shutil
            shutil.rmtree(self.work)
        self.work.mkdir(parents=True)
        return self.work

    def __exit__(self, exc_type, exc, tb) -> bool:
        import shutil
        if exc_type is not None or interrupts.seen:  # a Ctrl-C a finalizer swallowed counts too
            from . import forked
            forked.stop_all()  # no child of this run's writes here after the folder is removed
            shutil.rmtree(self.work, ignore_errors=True)
            for q in self.made:  # deepest first
                try:
                    q.rmdir()
                except OSError:  # not empty: something else wrote there meanwhile
                    break
            if exc_type is None:
                raise KeyboardInterrupt
            return False
        self._manifest()
        old = self.out.parent / f".{self.out.name}.old-{self.work.name.rsplit('-', 1)[1]}"
        if self.out.exists():
            self.out.rename(old)
        self.work.rename(self.out)
        shutil.rmtree(old, ignore_errors=True)
        return False

    def _manifest(self) -> None:
        import hashlib
        import json
        from .. import __version__
        files = {str(p.relative_to(self.work)): hashlib.sha256(p.read_bytes()).hexdigest()
                 for p in sorted(self.work.rglob("*")) if p.is_file()}
        options = {k: (str(v) if isinstance(v, Path) else v) for k, v in self.options.items()}
        (self.work / MANIFEST).write_text(json.dumps({"tool": self.tool, "version": __version__, "options": options,
                                                      "files": files}, indent=1, default=str) + "\n")


class interrupts:
    """Ctrl-C, however it arrives (issue 27: an interrupt while the figures were drawn was
    once swallowed and the run ended with exit 0, and sometimes printed "Exception ignored").

    Python raises :class:`KeyboardInterrupt` wherever the main thread is; raised inside a
    finalizer or a weak-reference callback (matplotlib's figures have both) it cannot
    propagate and is dropped. :meth:`guard` records every Ctrl-C in :attr:`seen` as well,
    drops only the "Exception ignored" report of such an interrupt, and :func:`run` and
    :class:`staged` act on :attr:`seen`: no folder is swapped into place after a Ctrl-C and
    the exit code is 130.
    """

    seen = False

    @classmethod
    def _on_sigint(cls, signum, frame):
        cls.seen = True
        raise KeyboardInterrupt

    @classmethod
    def guard(cls):
        """Install the handler (in the main thread only); returns a callable that undoes it."""
        import signal
        import threading
        if threading.current_thread() is not threading.main_thread():
            return lambda: None
        cls.seen = False
        previous, hook = signal.signal(signal.SIGINT, cls._on_sigint), sys.unraisablehook

        def quiet(unraisable):
            if not issubclass(unraisable.exc_type, KeyboardInterrupt):
                hook(unraisable)
        sys.unraisablehook = quiet

        def undo():
            signal.signal(signal.SIGINT, previous)
            sys.unraisablehook = hook
            cls.seen = False
        return undo


def run(main, prog: str, exiting: bool = True) -> int:
    """Call ``main()``; model and trim errors become one line on stderr and exit code 1.

    Parameters
    ----------
    main : callable
        The tool's main, called without arguments.
    prog : str
        The tool's name, for the message.
    exiting : bool
        The process ends when this returns (a console entry point): its objects are left
        out of the interpreter's last collection (``gc.freeze``), about 0.1 s of the main
        job's 0.7 s. False where the process goes on (a test).
    """
    import os
    # The tools only write figures to files: Agg, unless the user chose a backend (read by
    # matplotlib when it is first imported, which the tools do lazily, after this).
    os.environ.setdefault("MPLBACKEND", "Agg")
    undo = interrupts.guard()
    try:
        code = main()
        if interrupts.seen:  # swallowed on the way (a finalizer's): still an interrupted run
            raise KeyboardInterrupt
        return code
    except ModelError as e:
        print(f"{prog}: {e}", file=sys.stderr)
        return 1
    except OSError as e:  # an output folder that cannot be written, say
        print(f"{prog}: {e.strerror or e}: {e.filename or ''}".rstrip(": "), file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"{prog}: interrupted", file=sys.stderr)
        return 130
    finally:
        undo()
        if exiting:  # every output is closed by now: nothing in the frozen objects needs finalizing
            import gc
            gc.freeze()
