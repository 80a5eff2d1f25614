"""SUNDIALS CVODE for the compiled FMUs: built once from Debian's sources at -O2, cached under ``build/``.

The Co-Simulation FMUs link CVODE statically, so that their binaries need
nothing beyond libc and libm.  Debian's ``libsundials-dev`` (SUNDIALS 6.4.1,
BSD-3-Clause) ships ``libsundials_cvode.a`` with the serial vector, the dense,
band and sparse matrices and their solvers, but Debian builds it without
optimisation (its rules set ``CMAKE_C_FLAGS=-fcommon`` and no build type, which
drops the -O2 of its usual flags).  So :func:`ensure` builds the same archive
from Debian's source package of that release (``apt-get source
--download-only sundials``, through a private list of the ``deb-src``
counterparts of the machine's own ``deb`` entries, so that nothing of the
machine's apt set-up changes) with cmake, CVODE only, at ``-O2 -fcommon``,
position-independent, into ``build/sundials-O2`` (the same ``usr/...`` layout as
the unpacked package).  The library's CPU time to configure and build is kept in
``build/sundials-O2/BUILD.json``.

Where the source or cmake cannot be had, :func:`ensure` falls back to Debian's
unoptimised archive (:func:`debian_archive`: ``apt-get download`` and ``dpkg
-x`` into ``build/sundials``) with a :class:`SundialsFallbackWarning` saying
why.  Nothing is installed on the machine or committed to the repository.
"""

from __future__ import annotations

import json
import os
import resource
import shutil
import subprocess
import tarfile
import tempfile
import time
import warnings
from dataclasses import dataclass
from pathlib import Path

from harness import locks
from harness.errors import HarnessError
from harness.modelica import library

PACKAGE = "libsundials-dev"
SOURCE_PACKAGE = "sundials"
VERSION = "6.4.1"  # the headers and the runtime are written against this API
DEFAULT_DIR = library.REPO_ROOT / "build" / "sundials"
OPTIMISED_DIR = library.REPO_ROOT / "build" / "sundials-O2"
C_FLAGS = "-O2 -fcommon"  # Debian's -fcommon, plus the optimisation its build leaves out
BUILD_RECORD = "BUILD.json"
_TRIPLET = "x86_64-linux-gnu"
_LIBDIR = f"lib/{_TRIPLET}"
_APT_SOURCES = Path("/etc/apt")
# CVODE alone: the other packages, the examples and the Fortran interface are not needed by the runtime.
_CMAKE_OPTIONS = {
    "CMAKE_BUILD_TYPE": "None", "CMAKE_C_FLAGS": C_FLAGS, "CMAKE_POSITION_INDEPENDENT_CODE": "ON",
    "BUILD_SHARED_LIBS": "OFF", "BUILD_STATIC_LIBS": "ON", "BUILD_CVODE": "ON", "BUILD_CVODES": "OFF",
    "BUILD_ARKODE": "OFF", "BUILD_IDA": "OFF", "BUILD_IDAS": "OFF", "BUILD_KINSOL": "OFF",
    "BUILD_FORTRAN_MODULE_INTERFACE": "OFF", "EXAMPLES_ENABLE_C": "OFF", "EXAMPLES_ENABLE_CXX": "OFF",
    "EXAMPLES_INSTALL": "OFF", "SUNDIALS_INDEX_SIZE": "64", "SUNDIALS_PRECISION": "double",
    "CMAKE_INSTALL_LIBDIR": _LIBDIR,
}


class SundialsUnavailableError(HarnessError):
    """CVODE could not be fetched; the message says what was tried and how to provide it."""


class SundialsFallbackWarning(UserWarning):
    """The optimised CVODE could not be built: the FMUs link Debian's unoptimised archive."""


@dataclass(frozen=True)
class Sundials:
    include: Path
    cvode_library: Path
    version: str
    license: Path | None = None  # SUNDIALS' BSD-3-Clause licence text, to ship beside the binary
    optimised: bool = False  # built here at C_FLAGS (else Debian's -O0 archive)


def _located(root: Path) -> Sundials | None:
    include = root / "usr" / "include"
    lib = root / "usr" / _LIBDIR / "libsundials_cvode.a"
    config = include / "sundials" / "sundials_config.h"
    if not (lib.is_file() and config.is_file()):
        return None
    text = config.read_text(errors="replace")
    version = next((line.split('"')[1] for line in text.splitlines()
                    if line.startswith("#define SUNDIALS_VERSION ")), "")
    licence = next((p for p in (include / "sundials" / "LICENSE",
                                root / "usr" / "share" / "doc" / PACKAGE / "copyright") if p.is_file()), None)
    return Sundials(include, lib, version, licence, (root / BUILD_RECORD).is_file())


def _run(cmd: list[str], cwd: Path, timeout: float = 300) -> subprocess.CompletedProcess[str]:
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout)


def _checked(found: Sundials | None, root: Path, what: str) -> Sundials:
    if found is None:
        raise SundialsUnavailableError(f"{what} was put into {root}, but libsundials_cvode.a or "
                                       "sundials_config.h is missing from it")
    if found.version != VERSION:
        raise SundialsUnavailableError(f"{root} holds SUNDIALS {found.version}; the FMU runtime is written for "
                                       f"{VERSION} (delete {root} to fetch it again)")
    return found


def ensure(directory: Path | None = None) -> Sundials:
    """Headers, static CVODE library and licence: the -O2 build, made once (Debian's -O0 archive if it cannot be)."""
    root = Path(directory or OPTIMISED_DIR)
    found = _located(root)
    if found is None:
        with locks.exclusive(root):
            found = _located(root)
            if found is None:
                try:
                    _build_optimised(root)
                except SundialsUnavailableError as why:
                    warnings.warn(f"CVODE could not be built with optimisation, so the compiled FMUs link Debian's "
                                  f"unoptimised libsundials_cvode.a (slower, same results): {why}",
                                  SundialsFallbackWarning, stacklevel=2)
                    return debian_archive()
                found = _located(root)
    return _checked(found, root, f"SUNDIALS {VERSION} built from source")


def debian_archive(directory: Path | None = None) -> Sundials:
    """Debian's own ``libsundials-dev`` (built at -O0), downloading and unpacking it once."""
    root = Path(directory or DEFAULT_DIR)
    found = _located(root)
    if found is None:
        with locks.exclusive(root):
            found = _located(root)
            if found is None:
                _fetch(root)
                found = _located(root)
    return _checked(found, root, f"{PACKAGE} (unpacked)")


def build_record(directory: Path | None = None) -> dict:
    """What the -O2 build recorded: flags, CPU and wall seconds of configure + build + install."""
    path = Path(directory or OPTIMISED_DIR) / BUILD_RECORD
    return json.loads(path.read_text()) if path.is_file() else {}


def _apt_get(work: Path, *args: str) -> subprocess.CompletedProcess[str]:
    """apt-get with its lists and caches in ``work``: the machine's configuration and state stay as they are."""
    state = work / "apt"
    (state / "lists" / "partial").mkdir(parents=True, exist_ok=True)
    (state / "cache" / "archives" / "partial").mkdir(parents=True, exist_ok=True)
    options = [f"Dir::Etc::sourcelist={state / 'sources.list'}", f"Dir::Etc::sourceparts={state / 'parts'}",
               f"Dir::State::Lists={state / 'lists'}", f"Dir::Cache={state / 'cache'}",
               "APT::Sandbox::User=root" if os.geteuid() == 0 else "APT::Sandbox::User=_apt"]
    return _run(["apt-get", "-q", *[x for o in options for x in ("-o", o)], *args], work, timeout=600)


def _source_entries() -> tuple[str, str]:
    """The ``deb-src`` twins of the machine's enabled ``deb`` entries (one-line list, deb822 parts)."""
    lines = []
    listed = _APT_SOURCES / "sources.list"
    if listed.is_file():
        lines = [line.replace("deb ", "deb-src ", 1) for line in listed.read_text().splitlines()
                 if line.strip().startswith("deb ")]
    parts = []
    for path in sorted((_APT_SOURCES / "sources.list.d").glob("*.sources")):
        for stanza in path.read_text().split("\n\n"):
            fields = [line for line in stanza.splitlines() if not line.lstrip().startswith("#")]
            if any(line.split(":", 1)[0].strip() == "Types" and "deb" in line.split(":", 1)[1].split()
                   for line in fields):
                parts.append("\n".join("Types: deb-src" if line.split(":", 1)[0].strip() == "Types" else line
                                       for line in fields))
    for path in sorted((_APT_SOURCES / "sources.list.d").glob("*.list")):
        lines += [line.replace("deb ", "deb-src ", 1) for line in path.read_text().splitlines()
                  if line.strip().startswith("deb ")]
    return "\n".join(lines) + "\n", "\n\n".join(parts) + "\n"


def _fetch_source(work: Path) -> Path:
    """Download Debian's source package of SUNDIALS and unpack its upstream tarball; the source tree."""
    if shutil.which("apt-get") is None:
        raise SundialsUnavailableError("this machine has no apt-get to fetch Debian's source package of SUNDIALS")
    one_line, deb822 = _source_entries()
    if not one_line.strip() and not deb822.strip():
        raise SundialsUnavailableError(f"no enabled 'deb' entries in {_APT_SOURCES} to take the deb-src entries from")
    state = work / "apt"
    (state / "parts").mkdir(parents=True, exist_ok=True)
    (state / "sources.list").write_text(one_line)
    (state / "parts" / "omniwheels-src.sources").write_text(deb822)
    update = _apt_get(work, "update")
    if update.returncode != 0:
        raise SundialsUnavailableError(f"apt-get update (deb-src lists) failed: {update.stderr.strip()[-800:]}")
    download = _apt_get(work, "source", "--download-only", SOURCE_PACKAGE)
    if download.returncode != 0:
        raise SundialsUnavailableError(f"apt-get source --download-only {SOURCE_PACKAGE} failed: "
                                       f"{download.stderr.strip()[-800:]}")
    tarballs = sorted(work.glob(f"{SOURCE_PACKAGE}_{VERSION}*.orig.tar.*"))
    if not tarballs:
        found = ", ".join(p.name for p in work.glob(f"{SOURCE_PACKAGE}_*")) or "nothing"
        raise SundialsUnavailableError(f"Debian's source package {SOURCE_PACKAGE} is not release {VERSION} "
                                       f"(downloaded: {found})")
    with tarfile.open(tarballs[0]) as tar:
        tar.extractall(work / "src", filter="data")
    tops = [p for p in (work / "src").iterdir() if (p / "CMakeLists.txt").is_file()]
    if len(tops) != 1:
        raise SundialsUnavailableError(f"{tarballs[0].name} holds no single source tree with a CMakeLists.txt")
    return tops[0]


def _build_optimised(root: Path) -> None:
    cmake = shutil.which("cmake")
    if cmake is None:
        raise SundialsUnavailableError("cmake is not installed (apt-get install cmake)")
    with tempfile.TemporaryDirectory(prefix="omniwheels-sundials-src-") as tmp:
        work = Path(tmp)
        source = _fetch_source(work)
        staging = root.with_name(root.name + ".partial")
        shutil.rmtree(staging, ignore_errors=True)
        staging.parent.mkdir(parents=True, exist_ok=True)
        build = work / "build"
        jobs = str(max(1, min(4, os.cpu_count() or 1)))
        steps = [[cmake, "-S", str(source), "-B", str(build), f"-DCMAKE_INSTALL_PREFIX={staging / 'usr'}",
                  *[f"-D{k}={v}" for k, v in _CMAKE_OPTIONS.items()]],
                 [cmake, "--build", str(build), "--parallel", jobs],
                 [cmake, "--install", str(build)]]
        before, t0 = resource.getrusage(resource.RUSAGE_CHILDREN), time.perf_counter()
        for step in steps:
            done = _run(step, work, timeout=1800)
            if done.returncode != 0:
                raise SundialsUnavailableError(f"$ {' '.join(step)}\n{(done.stdout + done.stderr)[-2000:]}")
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
        record = {"version": VERSION, "source": sorted(p.name for p in work.glob(f"{SOURCE_PACKAGE}_*")),
                  "c_flags": C_FLAGS, "cmake": _CMAKE_OPTIONS, "cpu_seconds": round(cpu, 2),
                  "wall_seconds": round(time.perf_counter() - t0, 2),
                  "load_average": [round(x, 1) for x in os.getloadavg()]}
        (staging / BUILD_RECORD).write_text(json.dumps(record, indent=1) + "\n")
        if _located(staging) is None:
            raise SundialsUnavailableError(f"the build installed no libsundials_cvode.a/sundials_config.h in {staging}")
        shutil.rmtree(root, ignore_errors=True)
        staging.rename(root)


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
