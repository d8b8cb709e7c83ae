"""pyanalysis.report.handling_page: docs/handling-qualities.md and the README's block are
current (stored copies; the flights are tests/conftest.py's fixtures)."""

from conftest import REPO_ROOT


def test_handling_page_and_readme_block_are_current(levels, hold, sas, schedule, accelerating, steady):
    """Stored copies: docs/handling-qualities.md and the README's block are what
    scripts/handling_qualities.py --page writes from this model."""
    from pyanalysis.handling.sas import attitude_held_growth
    from pyanalysis.cli.handling_qualities import flown_metrics
    from pyanalysis.handling.augmentation import summary
    from pyanalysis.model import load_fdm
    from pyanalysis.report.handling_page import README_MARKERS, augmentation_section, page, readme_block
    flights = flown_metrics(hold, sas)
    aug = augmentation_section(*summary(accelerating, steady, load_fdm()))
    readme = (REPO_ROOT / "README.md").read_text()
    begin, end = README_MARKERS
    assert readme.split(begin + "\n", 1)[1].split("\n" + end, 1)[0] == readme_block(levels, flights), \
        "run python scripts/handling_qualities.py --page"
    assert (REPO_ROOT / "docs" / "handling-qualities.md").read_text() == page(levels, flights, schedule, attitude_held_growth(sas.points),
                                                                          augmentation=aug), \
        "run python scripts/handling_qualities.py --page"
