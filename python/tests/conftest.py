"""Options of the test suite: --houle, the houle executable the tests that run it use (default
build/houle of the project tree). A test that needs it fails when it is missing, it is not
skipped."""
from pathlib import Path

import pytest

from houle_tools import ROOT


def pytest_addoption(parser):
    parser.addoption("--houle", default=str(ROOT / "build" / "houle"),
                     help="the houle executable (default: build/houle of the project tree)")


@pytest.fixture(scope="session")
def houle(request):
    path = Path(request.config.getoption("--houle"))
    if not path.is_file():
        pytest.fail(f"no houle executable at {path} (build it, or pass --houle PATH)")
    return str(path)
