"""pyanalysis.cli.reconstruct (``scripts/reconstruct.py``): --page-only refuses the fit's
options it would ignore."""

from pyanalysis.cli import reconstruct

from conftest import exit_code


def test_page_only_refuses_the_fit_options_it_would_ignore(capsys):
    """Issue 21, D8: reconstruct.py --page-only --seeds 9 --maxiter 1 --workers 99 ignored the
    three silently."""
    code, lines = exit_code(reconstruct.main, ["--page-only", "--seeds", "9", "--maxiter", "1", "--workers", "99"],
                             capsys)
    assert code == 2 and len(lines) == 1, lines
    assert all(o in lines[0] for o in ("--seeds", "--maxiter", "--workers")) and "ignored" in lines[0]
