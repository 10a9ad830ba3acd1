"""Shared test setup: make tests/ importable so `from oracles.pinocchio_dh import ...` works."""

import sys
from pathlib import Path

TESTS_DIR = Path(__file__).resolve().parent
if str(TESTS_DIR) not in sys.path:
    sys.path.insert(0, str(TESTS_DIR))
