"""Shared test setup: make tests/ importable so `from oracles.pinocchio_dh import ...` works,
and give the whole run a solution cache of its own (never the user's)."""

import os
import sys
import tempfile
from pathlib import Path

import pytest

TESTS_DIR = Path(__file__).resolve().parent
if str(TESTS_DIR) not in sys.path:
    sys.path.insert(0, str(TESTS_DIR))

# Set when this file is imported, before any test (or module-level code) can solve; the
# `robodyn` subprocesses that tests start inherit it.
_CACHE = tempfile.TemporaryDirectory(prefix="robodyn-test-cache-")
os.environ["ROBODYN_CACHE_DIR"] = _CACHE.name
os.environ.pop("ROBODYN_CACHE_DEBUG", None)


@pytest.fixture(scope="session")
def session_cache_dir() -> Path:
    """The run's solution cache (``ROBODYN_CACHE_DIR``), shared by every test."""
    return Path(_CACHE.name)
