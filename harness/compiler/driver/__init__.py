"""The cs route's output loop in C (``ow_drive.c``), compiled once per source version into ``build/driver``.

:func:`load` returns the loaded library, or ``None`` where no C compiler is at
hand (the cs route then steps from Python, as before).
"""

from __future__ import annotations

import ctypes
import hashlib
import subprocess
from pathlib import Path

import fmpy

from harness import locks
from harness.modelica import library

SOURCE = Path(__file__).parent / "ow_drive.c"
_loaded: dict[str, ctypes.CDLL | None] = {}


def _path() -> Path:
    digest = hashlib.sha256(SOURCE.read_bytes()).hexdigest()[:12]
    return library.REPO_ROOT / "build" / "driver" / f"ow_drive-{digest}.so"


def load() -> ctypes.CDLL | None:
    """The compiled driver (built on first use), or None when it cannot be built."""
    path = _path()
    key = str(path)
    if key in _loaded:
        return _loaded[key]
    lib = None
    try:
        with locks.exclusive(path):
            if not path.exists():
                tmp = locks.private_temporary(path, ".so")
                headers = Path(fmpy.__file__).parent / "c-code"
                subprocess.run(["gcc", "-O2", "-shared", "-fPIC", "-std=c99", "-I", str(headers), str(SOURCE), "-o",
                                str(tmp)], check=True, capture_output=True, text=True)
                tmp.replace(path)
        lib = ctypes.CDLL(str(path))
        for name in ("ow_drive_fmi3", "ow_drive_fmi2"):
            fn = getattr(lib, name)
            fn.restype = ctypes.c_int
            fn.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_double, ctypes.c_double,
                           ctypes.c_double, ctypes.c_long, ctypes.c_void_p, ctypes.c_size_t, ctypes.c_void_p,
                           ctypes.POINTER(ctypes.c_long)]
    except (OSError, subprocess.CalledProcessError):
        lib = None
    _loaded[key] = lib
    return lib
