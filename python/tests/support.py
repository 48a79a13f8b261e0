"""Shared by the tests: the repository's paths and a tiny CSV reader for the fixtures."""

import csv
import os

SOURCE_DIR = os.environ.get(
    "MTHRL_SOURCE_DIR", os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
FIXTURES = os.path.join(SOURCE_DIR, "tests", "fixtures", "highway-env")
CONFIGS = os.path.join(SOURCE_DIR, "configs")


def fixture(name):
    return os.path.join(FIXTURES, name)


def read_csv(path):
    """Rows as dicts of strings (empty fields stay "")."""
    with open(path, newline="") as f:
        return list(csv.DictReader(f))
