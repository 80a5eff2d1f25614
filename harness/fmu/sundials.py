"""SUNDIALS CVODE for the compiled FMUs: fetched from Debian on first use, cached under ``build/``.

The Co-Simulation FMUs link CVODE statically, so that their binaries need
nothing beyond libc and libm.  Debian's ``libsundials-dev`` (SUNDIALS 6.4.1,
BSD-3-Clause) ships ``libsundials_cvode.a``, which already holds the serial
vector, the dense matrix and the dense linear solver.  Installing the package
would pull MPI and PETSc, so the harness only downloads it (``apt-get
download``) and unpacks it (``dpkg -x``) into ``build/sundials``: nothing of it
is installed on the machine or committed to the repository.
"""

from __future__ import annotations

import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

from harness.errors import HarnessError

PACKAGE = "libsundials-dev"
VERSION = "6.4.1"  # the headers and the runtime are written against this API
REPO_ROOT = Path(__file__).resolve().parents[2]
DEFAULT_DIR = REPO_ROOT / "build" / "sundials"
_TRIPLET = "x86_64-linux-gnu"


class SundialsUnavailableError(HarnessError):
    """CVODE could not be fetched; the message says what was tried and how to provide it."""


@dataclass(frozen=True)
class Sundials:
    include: Path
    cvode_library: Path
    version: str


def _located(root: Path) -> Sundials | None:
    include = root / "usr" / "include"
    lib = root / "usr" / "lib" / _TRIPLET / "libsundials_cvode.a"
    config = include / "sundials" / "sundials_config.h"
    if not (lib.is_file() and config.is_file()):
        return None
    text = config.read_text(errors="replace")
    version = next((line.split('"')[1] for line in text.splitlines()
                    if line.startswith("#define SUNDIALS_VERSION ")), "")
    return Sundials(include, lib, version)


def _run(cmd: list[str], cwd: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=300)


def ensure(directory: Path | None = None) -> Sundials:
    """Headers and static CVODE library, downloading them once if they are not cached."""
    root = Path(directory or DEFAULT_DIR)
    found = _located(root)
    if found is None:
        _fetch(root)
        found = _located(root)
    if found is None:
        raise SundialsUnavailableError(f"{PACKAGE} was unpacked into {root}, but libsundials_cvode.a or "
                                       "sundials_config.h is missing from it")
    if found.version != VERSION:
        raise SundialsUnavailableError(f"{root} holds SUNDIALS {found.version}; the FMU runtime is written for "
                                       f"{VERSION} (delete {root} to fetch it again)")
    return found


def _fetch(root: Path) -> None:
    if shutil.which("apt-get") is None or shutil.which("dpkg") is None:
        raise SundialsUnavailableError(
            f"the Co-Simulation FMUs need CVODE from Debian's {PACKAGE} {VERSION}, and this machine has no "
            "apt-get/dpkg to fetch it: unpack the package's files into " + str(root))
    with tempfile.TemporaryDirectory(prefix="omniwheels-sundials-") as tmp:
        work = Path(tmp)
        download = _run(["apt-get", "download", PACKAGE], work)
        if download.returncode != 0:
            # A fresh machine has no package lists yet.
            update = _run(["apt-get", "update"], work)
            download = _run(["apt-get", "download", PACKAGE], work)
            if download.returncode != 0:
                raise SundialsUnavailableError(
                    f"could not download {PACKAGE} (needed for the CVODE inside the Co-Simulation FMUs):\n"
                    f"apt-get update: {update.stderr.strip()[-800:]}\n"
                    f"apt-get download: {download.stderr.strip()[-800:]}")
        debs = sorted(work.glob(f"{PACKAGE}_*.deb"))
        if not debs:
            raise SundialsUnavailableError(f"apt-get download {PACKAGE} reported success but left no .deb file")
        staging = root.with_name(root.name + ".partial")
        shutil.rmtree(staging, ignore_errors=True)
        staging.parent.mkdir(parents=True, exist_ok=True)  # a fresh clone has no build/ yet
        unpack = _run(["dpkg", "-x", str(debs[0]), str(staging)], work)
        if unpack.returncode != 0:
            raise SundialsUnavailableError(f"dpkg -x {debs[0].name} failed: {unpack.stderr.strip()[-800:]}")
        shutil.rmtree(root, ignore_errors=True)
        staging.rename(root)
