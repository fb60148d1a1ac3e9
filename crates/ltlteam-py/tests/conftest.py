"""Shared fixtures: the repository's paths and the ``ltlteam`` command the
Python results are compared with."""

import os
import pathlib
import shutil
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[3]
CASE_STUDY = ROOT / "examples" / "kloetzer-belta-2006.yaml"


@pytest.fixture(scope="session")
def root() -> pathlib.Path:
    return ROOT


@pytest.fixture(scope="session")
def case_study():
    import ltlteam

    return ltlteam.Mission.load(CASE_STUDY)


@pytest.fixture(scope="session")
def cli() -> str:
    """The ``ltlteam`` binary: $LTLTEAM_BIN, or the workspace's release
    build (made here if it is missing)."""
    given = os.environ.get("LTLTEAM_BIN")
    if given:
        return given
    binary = ROOT / "target" / "release" / "ltlteam"
    if not binary.exists():
        cargo = shutil.which("cargo")
        assert cargo, "the CLI comparison needs cargo or LTLTEAM_BIN"
        subprocess.run(
            [cargo, "build", "--release", "-q", "-p", "ltlteam"], cwd=ROOT, check=True
        )
    return str(binary)
