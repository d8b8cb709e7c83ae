"""pyanalysis.report.lateral_validation: the lateral-directional section of docs/validation.md.

The section formats what it is given (:func:`pyanalysis.comparison.lateral_checks.lateral_results`'s
dict): here it is given made-up results, and the Markdown is checked against the numbers worked
out from them by hand (the time to double ln 2 / sigma, the period 2 pi / omega, the share of N_v
left to the intake and wing, the table's rows and its noise rule), the verdict on Fisher's remark
in either case, and the section's citation of the thesis (Fisher's words on the line it names).
"""

from __future__ import annotations

import math
import re
from types import SimpleNamespace

from pyanalysis.report.lateral_validation import lateral_section

from conftest import thesis_lines

FISHER_LINE = 1269   # the line the section cites for Fisher's remark


def _ld(Yv, Lv, Lp, Nv, Nr):
    return SimpleNamespace(Yv=Yv, Lv=Lv, Lp=Lp, Nv=Nv, Nr=Nr)


def _results(stable_from="160 kt", pair200=(complex(-0.0944, 1.739), 5.19, 2.47, True)):
    return {
        "dataset": "independent",
        "table": [
            (0.0, 84.0, _ld(-0.0285, -1.4e-9, 0.0, -0.0042, -0.0426),
             [(complex(-0.279, 0), "yaw"), (complex(0.104, 0.2), "yaw_oscillation"),
              (complex(0.104, -0.2), "yaw_oscillation"), (complex(-0.000136, 0), "neutral_yaw")]),
            (200.0, 9.2, _ld(-0.21, -0.031, -1.35, 0.00584, -0.41),
             [(complex(-1.9, 0), "roll_subsidence"), (complex(-0.0944, 1.739), "dutch_roll"),
              (complex(-0.0944, -1.739), "dutch_roll"), (complex(-0.012, 0), "spiral")]),
        ],
        "n_points": 28, "unstable_kts": [0.0, 10.0, 20.0, 150.0], "worst_low": (0.2619, 20.0),
        "nv_terms": {"total": 0.00584, "fin_doubled": 0.02028, "fin": 0.02116, "body": -0.01112,
                     "intake": -0.00429, "l_i_ft": 10.1458},
        "cross": {"accelerating": "76 kt", "nonaccelerating": "75 kt"},
        "stable_from": {"accelerating": stable_from, "nonaccelerating": "136 kt"},
        "pair200": pair200,
        "runs": {"settle_0.5": 3.17, "settle_0.25": 5.61, "xwind_phi": 0.35, "xwind_psi": 1.93,
                 "xwind_climb": 5.35, "free_t20": 6.58},
    }


def test_the_section_cites_fishers_remark_on_its_line():
    """The section quotes Fisher, "the P-1127 is laterally unstable at low speeds", at thesis line
    1269: that line of the thesis holds those words."""
    text = lateral_section(_results())
    assert f"thesis line {FISHER_LINE}" in text and '"the P-1127 is\nlaterally unstable at low speeds"' in text
    line = thesis_lines()[FISHER_LINE - 1]
    assert "the P-1127 is laterally unstable at low speeds" in line


def test_the_table_rows_and_the_noise_rule():
    """One row per tabulated point: V and the nozzle angle, Y_v, L_v, L_p, N_v, N_r to three
    figures, a derivative below 5e-8 (the central differences' noise) as 0, and the roots of
    non-negative imaginary part, a pair as "sigma +- omega j", the names without underscores."""
    text = lateral_section(_results())
    assert ("| 0 | 84.0 | -0.0285 | 0 | 0 | -0.0042 | -0.0426 | yaw -0.279; yaw oscillation +0.104 +- 0.200j; "
            "neutral yaw -0.000 |") in text
    assert ("| 200 | 9.2 | -0.21 | -0.031 | -1.35 | 0.00584 | -0.41 | roll subsidence -1.900; dutch roll -0.094 +- "
            "1.739j; spiral -0.012 |") in text
    assert text.count("\n| 0 |") == 1 and "|---|---|---|---|---|---|---|---|" in text


def test_the_numbers_worked_from_the_results():
    """The worst low-speed root as a time to double, ln 2/0.2619 = 2.6 s at 20 kt; the count of
    unstable points (4 of 28) and the fastest of them (150 kt); the 200 kt pair's period 2 pi/1.739
    = 3.6 s; N_v at 200 kt split as given, the intake and the wing the rest, 0.00584 - 0.02116 +
    0.01112 = -0.0042 1/(ft s); the hover runs' numbers to 0.1."""
    text = lateral_section(_results())
    assert f"time to\ndouble {math.log(2) / 0.2619:.1f} s, at 20 kt" in text
    assert "unstable at 4 of the accelerating transition's\n28 points, every one below 150 kt" in text
    assert f"period {2 * math.pi / 1.739:.1f} s" in text
    assert f"the intake momentum drag and the wing\n{0.00584 - 0.02116 + 0.01112:+.4f}" in text
    assert "the fin +0.0212, the body -0.0111" in text and "(the intake alone -0.0043)" in text
    assert "N_v = -m_a l_i / I_z = -0.0043 1/(ft s), l_i = 10.15 ft" in text
    assert "back within\n0.5 deg in 3.2 s and 0.25 deg in 5.6 s" in text and "after 6.6 s" in text
    assert "Doubling the fin\narea would move N_v at 200 kt to +0.0203" in text


def test_fishers_verdict_in_either_case():
    """Every root stable from a speed the transition reaches: Fisher's instability is "reproduced,
    and at low speed only"; never stable: "reproduced, but not its speed dependence"."""
    assert "reproduced, and at low speed only" in lateral_section(_results())
    never = lateral_section(_results(stable_from="no speed of the transition"))
    assert "reproduced, but not its speed dependence" in never and "at low speed only" not in never


def test_the_200kt_pair_is_named_by_its_shape():
    """The 200 kt pair is a Dutch roll when its sideslip's yaw rate is at least its bank's turn
    rate, else a coupled roll-spiral oscillation; without an oscillatory pair the paragraph is
    left out."""
    dutch = lateral_section(_results())
    assert "|phi/beta| = 5.2" in dutch and "a Dutch roll: sideslip and yaw" in dutch
    spiral = lateral_section(_results(pair200=(complex(-0.05, 0.4), 12.0, 0.6, False)))
    assert "a coupled roll-spiral oscillation" in spiral and "period 15.7 s" in spiral
    none = lateral_section(_results(pair200=None))
    assert "the oscillatory pair" not in none
    assert re.search(r"^## Lateral-directional \(independent data set\)$", none, re.M)
