"""A user's own Modelica libraries beside OmniWheels: what a Rumoca Session loads for a model.

A user names libraries with ``--library FILE|FOLDER`` (a ``.mo`` file, or a
package folder with ``package.mo``; repeatable) or puts them on the
``MODELICAPATH`` (directories holding ``Name/package.mo`` or ``Name.mo``), as
Modelica tools do.  :func:`resolve` turns a model name and those paths into a
:class:`Sources`: the one file the Session loads (the library that defines the
model's top-level package) and the other libraries as Session roots, each
loaded only when a source loaded names it (``OmniWheels`` comes from this
repository, unless a given library is a modified copy of it).

A Session scans the directory of the file it loads, so a single user file is
loaded from a copy in a folder of its own (content-addressed, under the
system's temporary directory): files that happen to lie beside it stay out.
The other libraries become one Session root, a folder of links to them.
:meth:`Sources.original` maps the copy's path in a compiler message back to
the user's file.
"""

from __future__ import annotations

import contextlib
import hashlib
import os
import re
import shutil
import tempfile
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from harness.errors import HarnessError
from harness.modelica import library
from harness.modelica.scan import LibraryScanError, ModelicaClass, read_source, scan_source

__all__ = ["LibraryPathError", "LibraryPaths", "Sources", "UserLibrary", "classes", "compiler_environment",
           "modelicapath", "open_library", "owner", "paths", "resolve"]

LibraryPaths = Path | str | Sequence[Path | str] | None
"""What the harness's functions accept as ``library_file``: nothing, one user library, or several."""

COPIES = Path(tempfile.gettempdir()) / "omniwheels-user-sources"


class LibraryPathError(HarnessError):
    """A user library path that does not exist or is not Modelica."""

    def __init__(self, path: Path, problem: str) -> None:
        self.path = path
        super().__init__(f"library {path}: {problem}")


@dataclass(frozen=True)
class UserLibrary:
    """One library: its top-level class names, the file a Session loads, and the path the user gave."""

    path: Path  # the user's file or package folder
    names: tuple[str, ...]  # top-level classes it defines
    tree: Path  # the folder of a package, or the file itself

    @property
    def package_file(self) -> Path:
        return self.tree / "package.mo" if self.tree.is_dir() else self.tree


@dataclass(frozen=True)
class Sources:
    """What a Session loads for one model."""

    load_file: Path  # the file Session.load reads (a copy, for a single user file)
    roots: tuple[Path, ...]  # the other libraries the loaded sources name (folders or files)
    user: tuple[UserLibrary, ...]  # the user's libraries among them, the loaded one first
    copies: dict[str, str] = field(default_factory=dict)  # copy path -> the user's path

    def original(self, text: str) -> str:
        """*text* with the copies' paths replaced by the user's."""
        for copy, user in self.copies.items():
            text = text.replace(copy, user)
        return text

    def session_roots(self) -> list[str]:
        """The Session's roots: one folder of links to the libraries (rumoca 0.10.2 resolves names in one
        root of several package folders, but not across several roots)."""
        if not self.roots:
            return []
        links = sorted((tree.name, str(tree)) for tree in self.roots)
        folder = COPIES / ("roots-" + hashlib.sha256(repr(links).encode()).hexdigest()[:20])
        if not folder.is_dir():
            COPIES.mkdir(parents=True, exist_ok=True)
            partial = Path(tempfile.mkdtemp(prefix=".roots-", dir=COPIES))
            for name, target in links:
                (partial / name).symlink_to(target)
            try:
                os.rename(partial, folder)
            except OSError:  # another process made it first
                shutil.rmtree(partial)
        return [str(folder)]

    def key(self) -> str:
        """A hash over every source file the Session may read (the cache key of a build)."""
        h = hashlib.sha256()
        for tree in (self.load_file, *self.roots):
            root = tree.parent if tree.name == "package.mo" else tree
            digest = library.source_hash(root) if root.is_dir() else hashlib.sha256(root.read_bytes()).hexdigest()
            h.update(f"{root.name}\0{digest}\n".encode())  # not where it lies: a moved library needs no rebuild
        return h.hexdigest()


@contextlib.contextmanager
def compiler_environment() -> Iterator[None]:
    """Hide the MODELICAPATH from the compiler while it runs.

    Rumoca looks names up on the MODELICAPATH itself, and would find a
    user's file there beside the copy it loads (a duplicate class); the
    harness has resolved the path already (:func:`resolve`).
    """
    saved = os.environ.pop("MODELICAPATH", None)
    try:
        yield
    finally:
        if saved is not None:
            os.environ["MODELICAPATH"] = saved


def paths(library_file: LibraryPaths) -> tuple[Path, ...]:
    """*library_file* as a tuple of paths."""
    if library_file is None:
        return ()
    if isinstance(library_file, (str, Path)):
        return (Path(library_file),)
    return tuple(Path(p) for p in library_file)


_TOP_CLASS = re.compile(r"\b(?:package|model|block|connector|record|type|function|class|operator)\s+(\w+)")


def open_library(path: Path) -> UserLibrary:
    """The library at *path*; raises LibraryPathError when it does not exist or is not Modelica."""
    path = Path(path)
    if not path.exists():
        raise LibraryPathError(path, "no such file or folder")
    tree = path.parent if path.name == "package.mo" else path
    if tree.is_dir():
        if not (tree / "package.mo").is_file():
            raise LibraryPathError(path, "not a Modelica package folder (it holds no package.mo)")
        return UserLibrary(path, (tree.name,), tree.resolve())
    if path.suffix != ".mo":
        raise LibraryPathError(path, "not a Modelica file (a library is a .mo file or a folder with package.mo)")
    try:
        names = tuple(c.name for c in scan_source(read_source(path), path) if "." not in c.name)
    except UnicodeDecodeError:
        raise LibraryPathError(path, "not a Modelica file (not UTF-8 text)") from None
    except (LibraryScanError, ValueError):
        # The compiler will say where the file is broken; the class names are still worth knowing.
        names = tuple(dict.fromkeys(_TOP_CLASS.findall(read_source(path))))
    if not names:
        raise LibraryPathError(path, "not a Modelica file (it defines no class)")
    return UserLibrary(path, names, path.resolve())


def modelicapath() -> dict[str, Path]:
    """Top-level name -> its file or package folder, for every library on the MODELICAPATH (first one wins)."""
    found: dict[str, Path] = {}
    for entry in os.environ.get("MODELICAPATH", "").split(os.pathsep):
        folder = Path(entry)
        if not entry or not folder.is_dir():
            continue
        for child in sorted(folder.iterdir()):
            if child.is_dir() and (child / "package.mo").is_file():
                found.setdefault(child.name, child)
            elif child.is_file() and child.suffix == ".mo":
                found.setdefault(child.stem, child)
    return found


def classes(lib: UserLibrary, *, skipped: list[LibraryScanError] | None = None) -> list[ModelicaClass]:
    """The classes of a user library, as :func:`harness.modelica.library.find_classes` scans them."""
    if lib.tree.is_dir():
        return library.find_classes(lib.tree, skipped=skipped)
    return scan_source(read_source(lib.tree), lib.tree)


def _text(tree: Path) -> str:
    files = library.source_files(tree) if tree.is_dir() else [tree]
    return "\n".join(read_source(p) for p in files if p.suffix == ".mo")


def _copy(path: Path) -> Path:
    """A copy of the single file *path* in a folder of its own (named by its content)."""
    data = path.read_bytes()
    folder = COPIES / hashlib.sha256(path.name.encode() + b"\0" + data).hexdigest()[:20]
    copy = folder / path.name
    if not copy.exists():
        folder.mkdir(parents=True, exist_ok=True)
        partial = folder / f".{path.name}.{os.getpid()}"
        partial.write_bytes(data)
        os.replace(partial, copy)
    return copy


def owner(model: str, library_file: LibraryPaths) -> UserLibrary | None:
    """The user library (given, or found on the MODELICAPATH) that defines *model*'s top-level class.

    None for an OmniWheels model or one that no user library defines.
    """
    top = model.split(".", 1)[0]
    given = [open_library(p) for p in paths(library_file)]  # a bad path is an error even for a library model
    for lib in given:  # a modified copy of OmniWheels among them replaces this repository's
        if top in lib.names:
            return lib
    if top == library.LIBRARY_ROOT.name:
        return None
    found = modelicapath().get(top)
    return open_library(found) if found is not None else None


def resolve(model: str, library_file: LibraryPaths) -> Sources:
    """What a Session loads for *model*: the library of its top-level class, and what its sources name.

    An OmniWheels model (or a name no user library defines, which the
    caller reports as unknown) loads the OmniWheels ``package.mo`` as before.
    """
    main = owner(model, library_file)
    if main is None:
        return Sources(library.LIBRARY_FILE, (), ())
    available: dict[str, UserLibrary | Path] = {}
    for lib in map(open_library, paths(library_file)):
        for name in lib.names:
            available.setdefault(name, lib)
    available.setdefault(library.LIBRARY_ROOT.name, library.LIBRARY_ROOT)
    for name, found in modelicapath().items():
        available.setdefault(name, found)
    for name in main.names:
        available.pop(name, None)
    # The libraries the loaded sources name, and those that theirs name, ...
    wanted: list[UserLibrary | Path] = []
    texts = [_text(main.tree)]
    while texts:
        text = texts.pop()
        for name in [n for n in available if re.search(rf"(?<![\w.]){re.escape(n)}\b", text)]:
            item = available.pop(name)
            if isinstance(item, Path):
                item = library.LIBRARY_ROOT if item == library.LIBRARY_ROOT else open_library(item)
            if item not in wanted:
                wanted.append(item)
                if isinstance(item, UserLibrary):
                    texts.append(_text(item.tree))
    roots = tuple(item.tree if isinstance(item, UserLibrary) else item for item in wanted)
    user = (main, *(item for item in wanted if isinstance(item, UserLibrary)))
    if main.tree.is_dir():
        return Sources(main.package_file, roots, user)
    copy = _copy(main.tree)
    return Sources(copy, roots, user, {str(copy): str(main.path)})
