"""Shared pytest fixtures for the OmniWheels tests.

Fixtures are grouped in blocks by author; keep each block self-contained.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import pytest

# --- library / native fixtures -------------------------------------------------


@pytest.fixture
def write_mo(tmp_path: Path) -> Callable[[str, str], Path]:
    """Write a one-package Modelica file ``<tmp>/<Pkg>/package.mo`` and return its path.

    Each package gets its own directory because a Rumoca Session scans the
    directory of the file it loads.
    """

    def _write(package: str, source: str) -> Path:
        folder = tmp_path / package
        folder.mkdir(parents=True, exist_ok=True)
        path = folder / "package.mo"
        path.write_text(source, encoding="utf-8")
        return path

    return _write


# --- end library / native fixtures ---------------------------------------------
