"""pyanalysis.studies.spec: the example study files parse, and a study file's error names it."""

import pytest

from conftest import REPO_ROOT
from pyanalysis.studies.spec import StudyFileError, load_study


def test_the_example_studies_parse():
    for f in (REPO_ROOT / "study_files").glob("*.toml"):
        s = load_study(f)
        assert s.outputs and s.inputs


def test_study_file_errors_name_the_file(tmp_path):
    with pytest.raises(StudyFileError, match=r"^.*missing\.toml: "):
        load_study(tmp_path / "missing.toml")
