"""What the CLI tests share: a key folder with the seed's exercises 9 (cone) and 10 (PRR arm)."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

EXERCISES = Path(__file__).resolve().parents[2] / "exercises" / "unidad05"


@pytest.fixture(scope="session")
def unit_key_folder(tmp_path_factory) -> Path:
    """A folder holding copies of u05-e09.yaml and u05-e10.yaml (a key for check)."""
    folder = tmp_path_factory.mktemp("key")
    for name in ("u05-e09.yaml", "u05-e10.yaml"):
        shutil.copy(EXERCISES / name, folder / name)
    return folder
