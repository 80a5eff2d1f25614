"""What each example of the library plots and compares: one listing per example.

The one source is the example's ``comparisonSignals.txt`` in
``ReferenceResults/<model path>/`` (the Modelica Standard Library's layout:
``time``, then one signal per line, as the FMU result spells them).  The
regression run compares those signals (:mod:`harness.checks.regress`), the demo plots
them (:mod:`harness.outputs.report`, :func:`signals_of`), and the example's
documentation says in words which of them to look at.  ``harness lint`` (rule
``example-signals``) requires a listing for every example of a library that
has reference results; ``python -m harness regress --update MODEL`` makes one.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from harness.modelica.library import REPO_ROOT, ModelicaClass

__all__ = ["DEFAULT_SIGNALS", "LISTING", "REFERENCE_ROOT", "is_example", "listing_path", "read_listing",
           "reference_dir", "signals_of"]

REFERENCE_ROOT = REPO_ROOT / "ReferenceResults"
LISTING = "comparisonSignals.txt"

# An example without a listing shows this many of its states.
DEFAULT_SIGNALS = 6


def is_example(cls: ModelicaClass) -> bool:
    """Whether a class is an example: a simulatable model in an ``Examples`` package (Verification models have
    closed forms instead)."""
    return (".Examples." in cls.name and cls.kind in ("model", "block") and not cls.partial
            and cls.experiment is not None)


def reference_dir(model: str, root: Path | None = None) -> Path:
    """``<root>/<model path>/``: where an example's listing and reference result are."""
    return (root or REFERENCE_ROOT) / Path(*model.split("."))


def listing_path(model: str, root: Path | None = None) -> Path:
    return reference_dir(model, root) / LISTING


def read_listing(path: Path) -> list[str]:
    """The signals of a listing; ValueError (naming the file and line) when it is malformed."""
    names = [line.strip() for line in path.read_text(encoding="utf-8").splitlines() if line.strip()]
    if not names or names[0] != "time" or len(names) < 2:
        raise ValueError(f"{path}:1: malformed {LISTING}: the first line must be 'time', then one signal per line")
    return names[1:]


def signals_of(model: str, states: Sequence[str], root: Path | None = None) -> tuple[str, ...]:
    """The signals to plot for *model*: its listing, else its first *states* (at most DEFAULT_SIGNALS)."""
    path = listing_path(model, root)
    if path.is_file():
        return tuple(read_listing(path))
    return tuple(states[:DEFAULT_SIGNALS])
