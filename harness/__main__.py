"""Entry point for ``python -m harness``: delegates to :func:`harness.cli.main`."""

from __future__ import annotations


def _run() -> None:
    """Import the command line lazily and exit with its return code."""
    from harness.cli import main

    raise SystemExit(main())


if __name__ == "__main__":
    _run()
