#!/usr/bin/env python3
"""Mutation acceptance check: does a 3 % change of a key model number fail a test?

The acceptance criterion of the thesis-input review: "a 3 % change to any one of S_T, I_yy,
Delta C_Dmin, a_T, a_WB or a station fails at least one test other than the stored-copy
comparisons". A review found that changes of 3-20 % to such numbers went unnoticed, because
most physics tests compare two copies of the same physics fed the same numbers.

For each mutation this script copies the repository (tracked and untracked-but-not-ignored
files, as `git ls-files` lists them) into a temporary folder, multiplies one number of the
copy's JSBSim XML by 1.03 (failing loudly unless each pattern matches exactly once), and runs
`python -m pytest -q -x -p no:cacheprovider` in the copy with PYTHONPATH set to the copy, so
that the copy's own pyanalysis and XML are the ones tested. The stored-copy comparisons
(generated pages compared with their generators, which fail on any change of the model by
construction) are deselected: see STORED_COPY_TESTS. The unmutated copy is run first and must
pass; otherwise nothing can be concluded and the script exits 2.

Output: a table of mutation, factor, caught (yes/no), the failing tests and the seconds taken.
Exit status: 0 all caught, 1 some mutation not caught, 2 baseline failing or a usage/setup error.

The key numbers (issue 28; docs/data-provenance.md, "Key numbers"): `--key-numbers` scales each
by 1.03 and by 0.97 and runs only tests/test_key_numbers.py, the physics tests whose expected
values come from outside the code (no pins, snapshots or generated-file checks are in it), all
of it (no -x, so the table names every test that catches a mutation), the copies run
side by side (--jobs, default the CPU count). tests/test_mutation_check.py runs it in
`pytest -m slow`.

    python tools/mutation_check.py --list
    python tools/mutation_check.py                    # baseline + every mutation x1.03, the whole suite
    python tools/mutation_check.py --only I_yy        # baseline + one mutation
    python tools/mutation_check.py --exclude-pins     # without tests/test_source_thesis_inputs.py
    python tools/mutation_check.py --key-numbers      # +-3 % on every key number, tests/test_key_numbers.py
    python tools/mutation_check.py --both-signs --tests tests/test_key_numbers.py tests/test_xml_rcs.py
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
FACTOR = 1.03
FACTORS_BOTH_SIGNS = (1.03, 0.97)
KEY_NUMBER_TESTS = ("tests/test_key_numbers.py",)

# Tests that compare a stored, generated copy with what its generator produces now. Any change
# of the model fails them by construction, so they say nothing about whether the physics tests
# notice a wrong number. Deselected by function name (-k), so that they stay deselected if the
# restructure moves them to another file.
STORED_COPY_TESTS = (
    ("test_validation_page_is_current",
     "tests/test_report_validation_page.py: docs/validation.md against scripts/validate_table1.py's output"),
    ("test_readme_table1_is_current",
     "tests/test_report_export.py: README.md's Table I block against pyanalysis' table1_markdown"),
    ("test_readme_table1_of_the_reconstructed_data_set_is_current",
     "tests/test_report_export.py: README.md's reconstructed Table I block against table1_markdown"),
    ("test_reconstructed_aircraft_is_current",
     "tests/test_identification_dataset.py: the generated reconstructed aircraft against its generator"),
    ("test_reconstruction_page_is_current",
     "tests/test_report_reconstruction_page.py: docs/reconstruction.md against its generator"),
    ("test_readme_reconstruction_block_is_current",
     "tests/test_report_reconstruction_page.py: README.md's reconstruction block against its generator"),
    ("test_stored_fit_is_current",
     "tests/test_identification_fit.py: the stored reconstruction's recorded cost against the model's"),
    ("test_sas_xml_is_the_design_bookkeeping",
     "tests/test_handling_sas.py: systems/P1127-sas.xml against the SAS design from the model now"),
    ("test_handling_page_and_readme_block_are_current",
     "tests/test_report_handling_page.py: docs/handling-qualities.md and its README block against their generator"),
    ("test_errata_and_readme_form_blocks_are_current",
     "tests/test_report_validation_page.py: the errata and README form blocks against their generator"),
    ("test_hover_script_is_current",
     "tests/test_xml_files.py: the generated scripts/hover.xml against its generator, the model's hover trim"),
    # regression bounds: today's outputs within a band, named so; any model change may move them
    ("test_longitudinal_derivatives_unchanged_by_the_lateral_model_regression_bound",
     "tests/test_fdm_lateral_linearize.py: a regression bound"),
    ("test_known_misses_regression_bound", "tests/test_source_table1.py: a regression bound"),
    ("test_hover_times_to_double_regression_bound", "tests/test_thesis_transition_programs.py: a regression bound"),
)
PIN_TEST_FILE = "tests/test_source_thesis_inputs.py"

AIRCRAFT = "aircraft/P1127/P1127.xml"
AERO = "aircraft/P1127/P1127-aerodynamics.xml"
PEGASUS = "systems/Pegasus.xml"
NUM = r"([-+]?\d+(?:\.\d*)?(?:[eE][-+]?\d+)?)"


def _force_loc(force: str, axis: str = "x") -> str:
    """The x, y or z of <force name=...>'s <location>, not looking past that force's </force>."""
    before = {"x": "", "y": r"<x>[^<]*</x>\s*", "z": r"<x>[^<]*</x>\s*<y>[^<]*</y>\s*"}[axis]
    return (rf'<force name="{re.escape(force)}"[^>]*>(?:(?!</force>).)*?'
            rf'<location unit="IN">\s*{before}<{axis}>\s*{NUM}\s*</{axis}>')


def _force_x(force: str) -> str:
    return _force_loc(force, "x")


def _table_row(function: str, key: str, part: str = "value") -> str:
    """The value (or the key itself, part="key") of the row whose key is ``key`` (as typed) in the
    one-column table of <function name=...> or <fcs_function name=...>."""
    head = (rf'<(?:fcs_)?function name="{re.escape(function)}">(?:(?!</(?:fcs_)?function>).)*?'
            r'<tableData>(?:(?!</tableData>).)*?\n[ \t]*')
    if part == "key":
        return head + rf'({re.escape(key)})[ \t]+\S'
    return head + rf'{re.escape(key)}[ \t]+{NUM}\s'


@dataclass(frozen=True)
class Edit:
    file: str      # relative to the repository root
    pattern: str   # regex with exactly one group, the number to scale; must match exactly once
    follow: int | None = None  # instead of scaling: add the change made by the mutation's edit of this index


@dataclass(frozen=True)
class Mutation:
    name: str
    what: str
    edits: tuple[Edit, ...]


def _prop(name: str) -> str:
    return rf'<property value="{NUM}">{re.escape(name)}</property>'


_DOWNWASH_TABLES = ("aero/downwash-eps0-norm-accel", "aero/downwash-deda-shape-accel",
                    "aero/downwash-eps0-norm-steady", "aero/downwash-deda-shape-steady",
                    "aero/downwash-conventional-weight")

MUTATIONS = (
    Mutation("S_T", "horizontal tail area, <metrics><htailarea>",
             (Edit(AIRCRAFT, rf'<htailarea unit="FT2">\s*{NUM}\s*</htailarea>'),)),
    # I_zz is I_xx + I_yy (the provenance's flat-body estimate) and moves with I_yy: scaled alone,
    # I_yy x0.97 leaves I_zz above I_xx + I_yy, which the loader refuses (no body has it), and
    # every test would fail for that, not for the pitch inertia.
    Mutation("I_yy", "pitch inertia, <mass_balance><iyy> (and <izz> = I_xx + I_yy with it)",
             (Edit(AIRCRAFT, rf'<iyy unit="SLUG\*FT2">\s*{NUM}\s*</iyy>'),
              Edit(AIRCRAFT, rf'<izz unit="SLUG\*FT2">\s*{NUM}\s*</izz>', follow=0))),
    Mutation("dCDmin", "Delta C_Dmin of the 50 deg flaps, aero/dcd-min-flaps50",
             (Edit(AERO, _prop("aero/dcd-min-flaps50")),)),
    Mutation("a_T", "tail lift-curve slope, aero/a-t-per-rad",
             (Edit(AERO, _prop("aero/a-t-per-rad")),)),
    Mutation("a_WB50", "wing-body lift-curve slope flaps 50, aero/a-wb-flaps50-per-rad",
             (Edit(AERO, _prop("aero/a-wb-flaps50-per-rad")),)),
    Mutation("a_WB0", "wing-body lift-curve slope flaps up, aero/a-wb-flaps0-per-rad",
             (Edit(AERO, _prop("aero/a-wb-flaps0-per-rad")),)),
    Mutation("tail_ac_x", "tail a.c. station h_T (both tail-lift forces)",
             (Edit(AIRCRAFT, _force_x("tail-lift-x")), Edit(AIRCRAFT, _force_x("tail-lift-z")))),
    Mutation("hot_nozzle_x", "hot-nozzle station h_T2 (both hot-nozzle forces)",
             (Edit(AIRCRAFT, _force_x("hot-nozzle-x")), Edit(AIRCRAFT, _force_x("hot-nozzle-z")))),
    Mutation("cold_nozzle_x", "cold-nozzle station h_T1 (both cold-nozzle forces)",
             (Edit(AIRCRAFT, _force_x("cold-nozzle-x")), Edit(AIRCRAFT, _force_x("cold-nozzle-z")))),
    Mutation("intake_x", "intake station (F_u, F_w, F_I and the side momentum: four forces)",
             tuple(Edit(AIRCRAFT, _force_x(f)) for f in ("intake-momentum-x", "intake-momentum-z",
                                                         "intake-jet-induced", "intake-momentum-y"))),
    Mutation("nose_puffer_x", "nose puffer station h_R2",
             (Edit(AIRCRAFT, _force_x("nose-puffer")),)),
    Mutation("tail_puffer_x", "tail puffer station h_R1",
             (Edit(AIRCRAFT, _force_x("tail-puffer")),)),
    Mutation("tip_puffer_y", "wing-tip puffer stations, y of both tips",
             (Edit(AIRCRAFT, _force_loc("left-tip-puffer", "y")), Edit(AIRCRAFT, _force_loc("right-tip-puffer", "y")))),
    Mutation("yaw_puffer_x", "tail yaw puffer station",
             (Edit(AIRCRAFT, _force_x("tail-yaw-puffer")),)),
    Mutation("eps_max", "maximum downwash, aero/downwash-eps-max-deg",
             (Edit(AERO, _prop("aero/downwash-eps-max-deg")),)),
    Mutation("deda_conv", "conventional d eps/d alpha, aero/downwash-deda-conventional",
             (Edit(AERO, _prop("aero/downwash-deda-conventional")),)),
    Mutation("eps0_accel_60", "accelerating schedule's eps_0/eps_max at 60 deg (0.5)",
             (Edit(AERO, _table_row("aero/downwash-eps0-norm-accel", "60")),)),
    Mutation("deda_accel_60", "accelerating schedule's d eps/d alpha at 60 deg (0.5)",
             (Edit(AERO, _table_row("aero/downwash-deda-shape-accel", "60")),)),
    Mutation("eps0_steady_60", "nonaccelerating schedule's eps_0/eps_max at 60 deg (1.0)",
             (Edit(AERO, _table_row("aero/downwash-eps0-norm-steady", "60")),)),
    Mutation("deda_steady_60", "nonaccelerating schedule's d eps/d alpha at 60 deg (1.0)",
             (Edit(AERO, _table_row("aero/downwash-deda-shape-steady", "60")),)),
    Mutation("downwash_break_30", "the schedules' 30 deg breakpoint (all five downwash tables)",
             tuple(Edit(AERO, _table_row(t, "30", "key")) for t in _DOWNWASH_TABLES)),
    Mutation("rpm_span", "thrust against RPM, Sec. III's 0.45 (propulsion/pegasus/rpm-span-zero-thrust)",
             (Edit(PEGASUS, _prop("propulsion/pegasus/rpm-span-zero-thrust")),)),
    Mutation("T1_static", "cold thrust at 95 %, V = 0 (6450 lbf)",
             (Edit(PEGASUS, _prop("propulsion/pegasus/thrust-cold-ref-static-lbf")),)),
    Mutation("T2_static", "hot thrust at 95 %, V = 0 (7500 lbf)",
             (Edit(PEGASUS, _prop("propulsion/pegasus/thrust-hot-ref-static-lbf")),)),
    Mutation("T1_200", "cold thrust's gain at 200 ft/s (1070 lbf over the static; the slopes C2, C3)",
             (Edit(PEGASUS, _table_row("propulsion/pegasus/thrust-cold-ref-lbf", "200.0")),)),
    Mutation("C5", "hot thrust's speed slope C5, propulsion/pegasus/thrust-hot-speed-slope-lbf_fps",
             (Edit(AIRCRAFT, _prop("propulsion/pegasus/thrust-hot-speed-slope-lbf_fps")),)),
    Mutation("W_a", "intake air flow at 95 %, V = 0 (370 lbf/s)",
             (Edit(PEGASUS, _prop("propulsion/pegasus/airflow-ref-static-lbs_sec")),)),
    Mutation("F_I", "jet-induced intake force in the hover (200 lbf)",
             (Edit(PEGASUS, _prop("propulsion/pegasus/intake-force-hover-lbf")),)),
    Mutation("fin_area", "fin exposed area, geometry/fin-exposed-area-ft2",
             (Edit(AIRCRAFT, _prop("geometry/fin-exposed-area-ft2")),)),
)


class ToolError(Exception):
    """A setup or usage problem: one line on stderr, exit 2."""


class OneLineParser(argparse.ArgumentParser):
    def error(self, message):  # noqa: D102 - argparse's two-line usage error, as one line
        self.exit(2, f"{self.prog}: error: {message}\n")


# --- Copying and mutating ------------------------------------------------------------------------

_SKIP_PARTS = {".git", "out", "__pycache__", ".pytest_cache"}


def _skipped(rel: Path) -> bool:
    return any(p in _SKIP_PARTS or p.startswith(".venv") for p in rel.parts)


def copy_repo(dst: Path) -> None:
    """The working tree as git sees it (tracked + untracked, not ignored; symlinks kept as
    symlinks, so relative ones point into the copy), else copytree."""
    try:
        out = subprocess.run(["git", "-C", str(REPO), "ls-files", "-z", "--cached", "--others",
                              "--exclude-standard"], check=True, capture_output=True).stdout
        files = [Path(f) for f in out.decode().split("\0") if f]
    except (OSError, subprocess.CalledProcessError):
        files = None
    if files is None:
        shutil.copytree(REPO, dst, dirs_exist_ok=True, symlinks=True,
                        ignore=shutil.ignore_patterns(".git", ".venv*", "out", "__pycache__", ".pytest_cache"))
        return
    for rel in files:
        src = REPO / rel
        if _skipped(rel):
            continue
        if src.is_symlink():                     # e.g. pyanalysis/model/jsbsim_root/* -> ../../../aircraft
            (dst / rel).parent.mkdir(parents=True, exist_ok=True)
            os.symlink(os.readlink(src), dst / rel)
            continue
        if not src.is_file():                    # deleted in the work tree, or a submodule
            continue
        (dst / rel).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(src, dst / rel)


def apply_mutation(root: Path, m: Mutation, factor: float = FACTOR) -> list[str]:
    """Scale the number each edit's pattern captures (or, for an edit that follows another, add
    that edit's change); returns 'file: old -> new' lines."""
    done, changes = [], []
    for e in m.edits:
        path = root / e.file
        if not path.is_file():
            raise ToolError(f"mutation {m.name}: {e.file} not found")
        text = path.read_text()
        hits = list(re.finditer(e.pattern, text, flags=re.DOTALL))
        if len(hits) != 1:
            raise ToolError(f"mutation {m.name}: pattern matched {len(hits)} times in {e.file}, "
                            f"expected exactly once: {e.pattern}")
        a, b = hits[0].span(1)
        old = float(text[a:b])
        value = old + changes[e.follow] if e.follow is not None else old * factor
        changes.append(value - old)
        new = f"{value:.10g}"
        path.write_text(text[:a] + new + text[b:])
        done.append(f"{e.file}: {text[a:b]} -> {new}")
    return done


def check_patterns(mutations) -> None:
    """Apply each mutation to a scratch copy of its files alone: a pattern that does not match
    exactly once is a setup error (ToolError), found before any test runs."""
    with tempfile.TemporaryDirectory(prefix="mutation-patterns-") as d:
        for m in mutations:
            for e in m.edits:
                if not (REPO / e.file).is_file():
                    raise ToolError(f"mutation {m.name}: {e.file} not found")
                dst = Path(d) / e.file
                dst.parent.mkdir(parents=True, exist_ok=True)
                shutil.copy2(REPO / e.file, dst)
            apply_mutation(Path(d), m)


# --- Running the tests ---------------------------------------------------------------------------

@dataclass
class Result:
    name: str
    factor: float | None
    rc: int | None
    first_failure: str
    seconds: float
    edits: list[str]
    output: str = ""
    failures: list[str] = field(default_factory=list)

    @property
    def caught(self) -> bool:
        return self.rc is not None and self.rc in (1, 2)   # 1 tests failed, 2 collection error

    @property
    def label(self) -> str:
        return self.name if self.factor is None else f"{self.name} x{self.factor:g}"


def _env(root: Path) -> dict[str, str]:
    env = os.environ.copy()
    env["PYTHONPATH"] = str(root) + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    # The copy has no ../shared next to it: point the tests at the real one, unless already set.
    shared = REPO.parent / "shared"
    if not env.get("JSBSIM_SCHEMA_DIR") and (shared / "jsbsim-schema" / "JSBSim.xsd").is_file():
        env["JSBSIM_SCHEMA_DIR"] = str(shared / "jsbsim-schema")
    thesis = shared / "thesis" / "GAM-AE-68-11-winters-1968.txt"
    if not env.get("P1127_THESIS_TXT") and thesis.is_file():
        env["P1127_THESIS_TXT"] = str(thesis)
    env.pop("PYTEST_ADDOPTS", None)
    return env


def _check_imports_the_copy(root: Path) -> None:
    r = subprocess.run([sys.executable, "-c", "import pyanalysis, sys; sys.stdout.write(pyanalysis.__file__)"],
                       cwd=root, env=_env(root), capture_output=True, text=True)
    if r.returncode != 0:
        last = (r.stderr.strip().splitlines() or ["?"])[-1]
        raise ToolError(f"the copy's pyanalysis does not import: {last}")
    if not Path(r.stdout).resolve().is_relative_to(root.resolve()):
        raise ToolError(f"pyanalysis is imported from {r.stdout}, not from the copy {root}: "
                        "an installed package shadows PYTHONPATH")


def pytest_command(exclude_pins: bool, tests: tuple[str, ...] = (), stop_first: bool = True) -> list[str]:
    """The pytest run of one copy: the stored-copy comparisons deselected; ``tests`` (paths or
    node ids) restricts it, ``stop_first`` stops at the first failure (-x)."""
    k = " and ".join(f"not {name}" for name, _ in STORED_COPY_TESTS)
    cmd = [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-rfE", "-k", k]
    if stop_first:
        cmd.append("-x")
    if exclude_pins:
        cmd += ["--ignore", PIN_TEST_FILE]
    return cmd + list(tests)


_FAIL_LINE = re.compile(r"^(?:FAILED|ERROR) (\S+)", re.MULTILINE)


@dataclass(frozen=True)
class RunOptions:
    exclude_pins: bool = False
    tests: tuple[str, ...] = ()
    stop_first: bool = True
    timeout: float = 1800.0
    keep: bool = False


def run_case(m: Mutation | None, opts: RunOptions, factor: float = FACTOR) -> Result:
    """Copy the repository, apply ``m`` scaled by ``factor`` (none: the baseline), run pytest in it."""
    name = m.name if m else "baseline"
    tag = f"{name}-x{factor:g}-" if m else "baseline-"
    tmp = Path(tempfile.mkdtemp(prefix=f"mutation-{tag}"))
    t0 = time.monotonic()
    fac = factor if m else None
    try:
        copy_repo(tmp)
        edits = apply_mutation(tmp, m, factor) if m else []
        if m is None:
            _check_imports_the_copy(tmp)
        try:
            r = subprocess.run(pytest_command(opts.exclude_pins, opts.tests, opts.stop_first), cwd=tmp,
                               env=_env(tmp), capture_output=True, text=True, timeout=opts.timeout)
        except subprocess.TimeoutExpired:
            return Result(name, fac, None, f"timeout after {opts.timeout:g} s", time.monotonic() - t0, edits)
        out = r.stdout + r.stderr
        failures = list(dict.fromkeys(_FAIL_LINE.findall(out)))
        if failures:
            first = failures[0]
        elif r.returncode == 0:
            first = "-"
        else:
            tail = [ln for ln in out.strip().splitlines() if ln.strip()]
            first = f"(pytest exit {r.returncode}: {tail[-1] if tail else 'no output'})"
        return Result(name, fac, r.returncode, first, time.monotonic() - t0, edits, out, failures)
    finally:
        if opts.keep:
            print(f"  kept {tmp}", file=sys.stderr)
        else:
            shutil.rmtree(tmp, ignore_errors=True)


def caught_by(r: Result) -> str:
    """The failing tests of a run, by function (parameter ids dropped, the count of cases in brackets)."""
    if not r.failures:
        return r.first_failure
    counts: dict[str, int] = {}
    for f in r.failures:
        fn = f.split("::")[-1].split("[")[0]
        counts[fn] = counts.get(fn, 0) + 1
    named = ", ".join(f"{fn} ({n})" if n > 1 else fn for fn, n in counts.items())
    # A change the loader refuses fails every test at once, for that and not for the physics.
    return named + (" [the model refused to load]" if "ModelFileError" in r.output else "")


def print_table(results: list[Result], all_catchers: bool = False) -> None:
    """One row per run: mutation and factor, caught, the failing tests, seconds."""
    rows = [("mutation", "caught", "caught by" if all_catchers else "first failing test", "seconds")]

    def status(r: Result) -> str:
        if r.rc is None:
            return "timeout"
        if r.name == "baseline":
            return "passes" if r.rc == 0 else "FAILS"
        return "yes" if r.caught else "no"
    rows += [(r.label, status(r), caught_by(r) if all_catchers else r.first_failure, f"{r.seconds:.1f}")
             for r in results]
    w = [max(len(row[i]) for row in rows) for i in range(4)]
    for i, row in enumerate(rows):
        print("  ".join(c.ljust(w[j]) for j, c in enumerate(row)).rstrip())
        if i == 0:
            print("  ".join("-" * x for x in w))


def main(argv: list[str] | None = None) -> int:
    ap = OneLineParser(prog="mutation_check",
                       description="Scale one model number by 1.03 (and 0.97) in a copy of the repository and "
                                   "check that a test other than the stored-copy comparisons fails.")
    ap.add_argument("--list", action="store_true", help="list the mutations and exit")
    ap.add_argument("--only", metavar="NAME", action="append",
                    help="run only this mutation (repeatable); the baseline always runs")
    ap.add_argument("--exclude-pins", action="store_true",
                    help=f"also leave out {PIN_TEST_FILE}: do the physics tests alone catch it?")
    ap.add_argument("--both-signs", action="store_true",
                    help="scale each number by 1.03 and by 0.97 (default 1.03 only)")
    ap.add_argument("--tests", metavar="PATH", nargs="+",
                    help="run only these test files (or node ids) in each copy, all of them (no -x)")
    ap.add_argument("--key-numbers", action="store_true",
                    help=f"the key-number check: --both-signs --tests {' '.join(KEY_NUMBER_TESTS)}")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, metavar="N",
                    help="copies tested side by side (default the CPU count)")
    ap.add_argument("--timeout", type=float, default=1800.0, metavar="S",
                    help="seconds allowed per pytest run (default 1800)")
    ap.add_argument("--keep", action="store_true", help="keep the temporary copies")
    args = ap.parse_args(argv)
    if args.timeout <= 0:
        ap.error("--timeout must be positive")
    if args.jobs < 1:
        ap.error("--jobs must be at least 1")
    if args.key_numbers and args.tests:
        ap.error("--key-numbers chooses the tests; leave out --tests")

    by_name = {m.name: m for m in MUTATIONS}
    if args.list:
        for m in MUTATIONS:
            print(f"{m.name:17s} {m.what}")
        print("deselected stored-copy comparisons:")
        for name, why in STORED_COPY_TESTS:
            print(f"  {name}: {why}")
        return 0
    unknown = [n for n in (args.only or []) if n not in by_name]
    if unknown:
        ap.error(f"unknown mutation {unknown[0]!r} (choose from {', '.join(by_name)})")
    chosen = [by_name[n] for n in dict.fromkeys(args.only)] if args.only else list(MUTATIONS)
    tests = KEY_NUMBER_TESTS if args.key_numbers else tuple(args.tests or ())
    for t in tests:
        if not (REPO / t.split("::")[0]).exists():
            ap.error(f"no such test file: {t}")
    factors = FACTORS_BOTH_SIGNS if (args.both_signs or args.key_numbers) else (FACTOR,)
    opts = RunOptions(args.exclude_pins, tests, stop_first=not tests, timeout=args.timeout, keep=args.keep)
    cases = [(m, f) for m in chosen for f in factors]

    t0 = time.monotonic()
    try:
        check_patterns(chosen)
        print("baseline (unmutated copy) ...", file=sys.stderr, flush=True)
        base = run_case(None, opts)
        if base.rc != 0:
            print_table([base])
            tail = [ln for ln in base.output.splitlines() if ln.strip()][-12:]
            print("\n".join(f"  | {ln}" for ln in tail), file=sys.stderr)
            print(f"mutation_check: error: the baseline fails ({base.first_failure}); nothing can be "
                  "concluded until the unmutated tests pass", file=sys.stderr)
            return 2
        results = [base]

        def one(case):
            m, f = case
            r = run_case(m, opts, f)
            print(f"{r.label}: {'caught' if r.caught else 'NOT CAUGHT'} ({r.seconds:.1f} s)"
                  + "".join(f"\n  {e}" for e in r.edits), file=sys.stderr, flush=True)
            return r
        with ThreadPoolExecutor(max_workers=args.jobs) as pool:
            results += list(pool.map(one, cases))
    except ToolError as e:
        print(f"mutation_check: error: {e}", file=sys.stderr)
        return 2
    print_table(results, all_catchers=bool(tests))
    print(f"{len(cases)} mutations in {time.monotonic() - t0:.1f} s ({args.jobs} at a time)")
    if any(r.rc is None for r in results[1:]):
        print("mutation_check: error: a run timed out; raise --timeout", file=sys.stderr)
        return 2
    missed = [r.label for r in results[1:] if not r.caught]
    if missed:
        print(f"not caught: {', '.join(missed)}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
