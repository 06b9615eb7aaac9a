"""Shared fixtures: the repository's test data and the V tree of random3."""
import pathlib

import pytest

import psp

ROOT = pathlib.Path(__file__).resolve().parents[2]
VECTORS = ROOT / "tests" / "data" / "vectors"
# The window of the shared test vectors' random3 (tests/data/vectors/expected.json).
RANDOM3_WINDOW = "0,0,64,64,-16"


@pytest.fixture(scope="session")
def random3():
    return psp.load_scene(VECTORS / "random3.off")


@pytest.fixture(scope="session")
def window3():
    return psp.Window(RANDOM3_WINDOW)


@pytest.fixture(scope="session")
def vtree(random3, window3):
    return psp.build(random3, window3, trim="v", certify=True)
