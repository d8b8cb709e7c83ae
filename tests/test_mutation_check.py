"""tools/mutation_check.py: a 3 % change (+ and -) of every key number fails a physics test.

The slow test runs the tool's key-number check (issue 28, item 2): each number of
docs/data-provenance.md's "Key numbers" table scaled by 1.03 and by 0.97 in a copy of the model,
tests/test_key_numbers.py run on each copy (no pins, snapshots or generated-file checks), and it
fails if any change survives, printing the tool's table. The fast tests keep the tool and the
table in step: every pattern still matches its number exactly once, and every key number has
its mutation and its test.
"""

from __future__ import annotations

import importlib.util
import re
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
TOOL = ROOT / "tools" / "mutation_check.py"


def _tool():
    spec = importlib.util.spec_from_file_location("mutation_check", TOOL)
    module = importlib.util.module_from_spec(spec)
    sys.modules.setdefault("mutation_check", module)
    spec.loader.exec_module(module)
    return module


def _key_table() -> list[list[str]]:
    """The rows of docs/data-provenance.md's "Key numbers" table, as cells."""
    text = (ROOT / "docs" / "data-provenance.md").read_text()
    section = text.split("## Key numbers", 1)[1].split("\n## ", 1)[0]
    rows = [ln for ln in section.splitlines() if ln.startswith("| K")]
    return [[c.strip() for c in ln.strip().strip("|").split("|")] for ln in rows]


def test_every_mutation_pattern_matches_its_number_once():
    mc = _tool()
    mc.check_patterns(mc.MUTATIONS)  # raises ToolError otherwise


def test_the_key_table_and_the_tool_name_the_same_mutations():
    """Every key number has a mutation in the tool, and every mutation of the tool is a key number's."""
    mc = _tool()
    rows = _key_table()
    assert len(rows) >= 12
    in_table = [n for r in rows for n in re.findall(r"`([^`]+)`", r[-1])]
    assert sorted(in_table) == sorted(m.name for m in mc.MUTATIONS)


def test_the_key_tables_tests_exist():
    """Every test the table names is a test of tests/test_key_numbers.py."""
    source = (ROOT / "tests" / "test_key_numbers.py").read_text()
    defined = set(re.findall(r"^def (test_\w+)", source, flags=re.MULTILINE))
    for r in _key_table():
        named = re.findall(r"`(test_\w+)", r[5])
        assert named, r[0]
        assert set(named) <= defined, (r[0], set(named) - defined)


@pytest.mark.slow
def test_every_key_number_change_of_3_percent_is_caught():
    """+3 % and -3 % of every key number, tests/test_key_numbers.py on each copy: none survives.
    About 80 s on 2 cores (58 copies, two at a time)."""
    t0 = time.monotonic()
    r = subprocess.run([sys.executable, str(TOOL), "--key-numbers", "--timeout", "300"],
                       cwd=ROOT, capture_output=True, text=True, timeout=1200)
    print(r.stdout)
    print(f"mutation check: {time.monotonic() - t0:.0f} s")
    assert r.returncode == 0, f"exit {r.returncode}\n{r.stdout}\n{r.stderr[-3000:]}"
    assert "not caught" not in r.stderr
    # A change the loader refuses (I_yy alone below I_zz - I_xx, say) fails every test for that:
    # it says nothing of the physics tests, and the mutation must be made consistent instead.
    assert "[the model refused to load]" not in r.stdout, r.stdout
