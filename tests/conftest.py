"""Shared fixtures: one loaded P.1127 for the session, its data, the schemas."""

import os
from pathlib import Path

import pytest

from pyanalysis.model import aircraft_data, load_fdm

REPO_ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def fdm():
    return load_fdm()


@pytest.fixture(scope="session")
def data(fdm):
    return aircraft_data(fdm)


@pytest.fixture(scope="session")
def schema_dir():
    """JSBSim's XML schemas: $JSBSIM_SCHEMA_DIR, else ../shared/jsbsim-schema."""
    candidates = [os.environ.get("JSBSIM_SCHEMA_DIR"), REPO_ROOT.parent / "shared" / "jsbsim-schema"]
    for c in candidates:
        if c and (Path(c) / "JSBSim.xsd").is_file():
            return Path(c)
    pytest.skip("JSBSim's schemas not found: set JSBSIM_SCHEMA_DIR to the folder holding JSBSim.xsd")
