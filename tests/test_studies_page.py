"""pyanalysis.studies.page: docs/studies.md, the two example studies, their figures and their claims.

:func:`write_page` runs both example studies and writes the page; the slow test runs it on a
copy of ``study_files/`` with the sample counts cut (Saltelli N = 8, a 3 x 3 map, 8 Latin-hypercube
samples; everything else as committed) in a temporary root, and checks the page against what it
says it is made of: every number read from the studies' tables (read here independently with
pandas from ``table.csv``), the thesis's recommendation quoted as the thesis words it (thesis line
1271), the figures it links written, the claims' check present. The fast tests give the page's
helpers made-up numbers: the inputs table's ranges and units, and each claim of the paragraph
holding or failing as its numbers say.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from conftest import REPO_ROOT, thesis_lines
from pyanalysis.studies import page as P
from pyanalysis.studies.inputs import BY_NAME
from pyanalysis.studies.spec import parse_study

RECOMMENDATION_LINE = 1271
RECOMMENDATION = ("The programs of Appendices B and C with slight modifications could be used to obtain optimum "
                  "design configurations for a vectored thrust VTOL. The variation of such parameters as the intake "
                  "height, center of mass position, and engine position should provide very interesting changes in "
                  "the stability")


def test_the_recommendation_is_the_thesis_s_words():
    """The recommendation the page opens with is thesis line 1271, word for word."""
    line = thesis_lines()[RECOMMENDATION_LINE - 1]
    assert RECOMMENDATION in " ".join(line.split())


def test_the_examples_are_the_committed_study_files():
    """``EXAMPLES`` names the study files of ``study_files/``, which parse (bookkeeping)."""
    assert sorted(P.EXAMPLES) == sorted(p.stem for p in (REPO_ROOT / "study_files").glob("*.toml"))


def test_the_inputs_table_gives_each_range_and_unit():
    """One row per input: its unit and description from the catalogue, a uniform input's range
    ("lo to hi", four figures), a normal one's mean and standard deviation."""
    st = parse_study('[study]\nname = "t"\nsampling = "lhs"\nsamples = 4\n[inputs]\n'
                     'cg_mac = { range = [0.095, 0.145] }\nweight_lbf = { normal = [13000.0, 200.0] }\n'
                     '[outputs]\nnames = ["worst_t_double_s"]\n')
    lines = P._inputs_table(st).splitlines()
    assert lines[:2] == ["| input | unit | range | what |", "|---|---|---|---|"]
    assert lines[2] == f"| `cg_mac` | MAC | 0.095 to 0.145 | {BY_NAME['cg_mac'].description} |"
    assert lines[3] == f"| `weight_lbf` | lbf | normal, mean 1.3e+04, sd 200 | {BY_NAME['weight_lbf'].description} |"


def _claim_inputs(**change):
    """Numbers for which every claim of the paragraph holds (worked out beside each), and one
    ``change`` to break."""
    q = np.linspace(0.0, 1.0, 40)
    # over the engine offset's quartiles the time to double is 1.2, 1.6, 1.4, 1.1 s: longest in a
    # middle quartile, shorter aft than forward; the design spread is 1.6 - 1.1 = 0.5 s
    t2 = np.select([q < 0.25, q < 0.5, q < 0.75], [1.2, 1.6, 1.4], 1.1)
    rank = pd.Series(t2).rank(method="first").to_numpy() / 40.0   # t2 grows with the intake's height and station
    ok = pd.DataFrame({"worst_V_kts": 30.0 + 20.0 * q,             # every worst instability below 60 kt
                       "engine_x_offset_in": q, "intake_z_in": rank, "intake_x_in": rank, "worst_t_double_s": t2})
    failed = pd.DataFrame({"engine_x_offset_in": [5.0, 8.0], "engine_z_in": [6.0, 9.0]})   # aft and high
    names = ["cg_mac", "intake_x_in", "intake_z_in", "engine_x_offset_in", "engine_z_in"]
    sob = {"worst_re_per_s": {"names": names, "ST": [0.01, 0.2, 0.3, 0.6, 0.25]},   # engine, then intake height
           "stable_from_kts": {"names": names, "ST": [0.5, 0.4, 0.1, 0.05, 0.02]}}  # CG and intake station
    mapn = {"along_x": (1.0, 1.1), "along_y": (0.5, 2.0)}                          # 1.5 s > 5 x 0.1 s
    unc_ok = pd.DataFrame({"worst_t_double_s": [1.0, 1.5]})                       # 0.5 s: ratio 1
    args = {"ok": ok, "failed": failed, "sob": sob, "mapn": mapn, "unc_ok": unc_ok}
    args.update(change)
    return args


def test_every_claim_holds_on_numbers_made_for_it():
    """On numbers made up so that each claim is true (worked out beside them), every one of the
    ten claims holds."""
    claims = P._claims(**_claim_inputs())
    assert len(claims) == 10
    assert all(holds for holds, _ in claims), [text for holds, text in claims if not holds]


@pytest.mark.parametrize("change,broken", [
    ({"mapn": {"along_x": (1.0, 1.5), "along_y": (0.5, 2.0)}}, "more than five times"),
    ({"unc_ok": pd.DataFrame({"worst_t_double_s": [1.0, 3.0]})}, "between half and twice"),
    ({"failed": pd.DataFrame({"engine_x_offset_in": [-5.0], "engine_z_in": [6.0]})}, "aft, high"),
], ids=["map-ratio", "uncertainty-spread", "untrimmable-forward"])
def test_a_claim_fails_when_its_numbers_say_so(change, broken):
    """Each claim is checked against its own numbers: the map's intake span only 3 times the CG's,
    the uncertainty's spread 4 times the designs', the untrimmable designs' engine forward: that
    claim, and only it, fails."""
    claims = P._claims(**_claim_inputs(**change))
    failing = [text for holds, text in claims if not holds]
    assert len(failing) == 1 and broken in failing[0], failing


def _small_copy(root: Path) -> None:
    (root / "study_files").mkdir(parents=True)
    for name, subs in (("thesis_recommendation", ((r"samples = 512", "samples = 8"), (r"points = 11", "points = 3"))),
                       ("estimated_inputs_uncertainty", ((r"samples = 512", "samples = 8"),))):
        text = (REPO_ROOT / "study_files" / f"{name}.toml").read_text()
        for a, b in subs:
            text, n = re.subn(a, b, text)
            assert n == 1, (name, a)
        (root / "study_files" / f"{name}.toml").write_text(text)
    (root / "docs" / "figures").mkdir(parents=True)


@pytest.mark.slow
def test_write_page_reads_its_numbers_from_the_tables(tmp_path):
    """The page from small copies of the example studies: the Saltelli count N (D + 2) = 8 x 7 = 56
    and the map's 3 x 3; the worst time to double's range and median over the trimmable designs, and
    the uncertainty study's, are those of ``table.csv`` read here with pandas; each figure it links
    is written; the claims' check is there; the recommendation is the thesis's (line 1271)."""
    _small_copy(tmp_path)
    said = P.write_page(tmp_path, workers=2, progress=False)
    page = (tmp_path / "docs" / "studies.md").read_text()
    assert said[-1] == "wrote docs/studies.md"
    assert "N (D + 2) = 56 transitions" in page and "an 3 x 3 design map" in page
    assert RECOMMENDATION in " ".join(page.split())
    for name in P.EXAMPLES:
        t = pd.read_csv(tmp_path / "out" / "studies" / name / "table.csv", comment="#")
        ok = t[t.status == "ok"]
        t2 = ok.worst_t_double_s
        if name == "thesis_recommendation":
            assert len(t) == 56
            assert f"runs from {t2.min():.2f} s to {t2.max():.2f} s (median {t2.median():.2f} s)" in page
        else:
            assert len(t) == 8 and "a Latin hypercube of 8 samples" in page
            assert f"runs from {t2.min():.2f} s to {t2.max():.2f} s (median {t2.median():.2f} s); stable from" in page
    for fig in re.findall(r"\]\(figures/([^)]+)\)", page):
        assert (tmp_path / "docs" / "figures" / fig).is_file(), fig
    assert "Checked against the numbers above when this page was generated:" in page
