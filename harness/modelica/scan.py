"""A light lexical scanner of Modelica source text.

It is not a Modelica parser: it finds class definitions (their full dotted
names, kinds, prefixes, description strings and spans) and reads a few
annotations that the compilers used here ignore (``experiment``). Comments are
removed and string contents blanked first (:func:`mask`), so keywords inside
documentation or comments never confuse it. Offsets in the masked text equal
offsets in the original, which is how description strings are recovered.
"""

from __future__ import annotations

import ast
import operator
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from harness.errors import HarnessError

BOM = "\ufeff"
CLASS_KINDS = ("model", "block", "class", "package", "function", "record", "connector", "type")

_PREFIX_WORDS = (
    "encapsulated|partial|final|replaceable|redeclare|inner|outer|expandable|pure|impure|operator"
)
# An identifier of the masked text: plain, or quoted (its characters masked to '_').
_IDENT = r"(?:[A-Za-z_]\w*|'_+')"
_TOKEN = re.compile(
    r"(?P<open>[(\[{])|(?P<close>[)\]}])"
    rf"|(?P<header>\b(?P<prefixes>(?:(?:{_PREFIX_WORDS})\s+)*)"
    rf"(?P<kind>{'|'.join(CLASS_KINDS)})\s+(?P<ext>extends\s+)?(?P<name>{_IDENT}))"
    # 'end B;', or 'end B constrainedby A;' of a replaceable long class definition
    rf"|(?P<end>\bend\s+(?P<endname>{_IDENT})\s*(?:;|(?=constrainedby\b)))"
    r"|(?P<section>\b(?:public|protected)\b)"
)
_WITHIN = re.compile(rf"^\s*within\b\s*(?P<name>{_IDENT}(?:\s*\.\s*{_IDENT})*)?\s*;")


def read_source(path: Path | str) -> str:
    """The text of a Modelica file (UTF-8, as the specification requires; a byte-order mark is kept
    and masked as a space, so that offsets stay those of the file)."""
    return Path(path).read_text(encoding="utf-8")


class LibraryScanError(HarnessError):
    """The scanner could not make sense of a Modelica source file."""

    def __init__(self, path: Path | str, problem: str, line: int | None = None) -> None:
        self.path = str(path)
        self.problem = problem
        self.line = line
        where = f"{self.path}:{line}" if line is not None else self.path
        super().__init__(f"cannot scan Modelica file {where}: {problem}")


@dataclass(frozen=True)
class Experiment:
    """The ``experiment`` annotation of a model.

    Fields hold what the annotation says; ``None`` means "not given". The
    Modelica defaults (specification, section 18.4) are StartTime = 0 and
    StopTime = 1; the specification leaves Interval and Tolerance to the tool,
    and the harness uses Interval = (StopTime - StartTime)/500 and
    Tolerance = 1e-6 (the tolerance the MSL reference results are made at),
    see :attr:`output_interval` and :attr:`rtol`.
    """

    start_time: float = 0.0
    stop_time: float = 1.0
    interval: float | None = None
    tolerance: float | None = None

    DEFAULT_TOLERANCE = 1e-6
    DEFAULT_INTERVALS = 500

    @property
    def output_interval(self) -> float:
        """The output interval, defaulting to (stop - start)/500."""
        if self.interval is not None:
            return self.interval
        return (self.stop_time - self.start_time) / self.DEFAULT_INTERVALS

    @property
    def rtol(self) -> float:
        """The relative tolerance, defaulting to 1e-6."""
        return self.tolerance if self.tolerance is not None else self.DEFAULT_TOLERANCE

    def resolve(self, start_time: float | None = None, stop_time: float | None = None,
                interval: float | None = None, tolerance: float | None = None) -> tuple[float, float, float, float]:
        """(start, stop, output interval, tolerance): overrides where given, else this annotation.

        Without an Interval in the annotation the output interval is
        (stop - start)/500 of the span actually simulated. Raises ValueError for
        an empty span or a non-positive interval or tolerance.
        """
        t0 = self.start_time if start_time is None else float(start_time)
        t1 = self.stop_time if stop_time is None else float(stop_time)
        if not t1 > t0:
            raise ValueError(f"stop time {t1:g} is not after start time {t0:g}")
        dt = float(interval) if interval is not None else (
            self.interval if self.interval is not None else (t1 - t0) / self.DEFAULT_INTERVALS)
        rtol = self.rtol if tolerance is None else float(tolerance)
        if not (dt > 0 and rtol > 0):
            raise ValueError(f"interval ({dt:g}) and tolerance ({rtol:g}) must be positive")
        return t0, t1, dt, rtol


@dataclass(frozen=True)
class ModelicaClass:
    """One class definition found in the library sources.

    ``body`` is the masked text of the class's own definition (comments
    removed, string contents blanked, nested classes blanked out), for
    further light analysis such as connector balance; ``offset`` is where it
    starts in the file, so ``offset + i`` in the file is ``body[i]``.
    """

    name: str
    kind: str
    partial: bool
    path: Path
    experiment: Experiment | None
    description: str
    protected: bool = False
    short: bool = False
    prefixes: tuple[str, ...] = ()
    body: str = field(default="", repr=False, compare=False)
    offset: int = field(default=0, compare=False)
    extends_class: bool = False  # 'model extends B ... end B;' (a class-extends of an inherited class)

    @property
    def short_name(self) -> str:
        """The last component of the dotted name."""
        return self.name.rsplit(".", 1)[-1]

    @property
    def parent(self) -> str:
        """The dotted name of the enclosing class ('' at top level)."""
        return self.name.rpartition(".")[0]

    def annotation_text(self) -> str:
        """The concatenated contents of this class's own ``annotation(...)`` clauses."""
        return " ".join(annotations(self.body))


def mask(text: str) -> str:
    """Return *text* with comments replaced by spaces and string contents by spaces.

    Newlines are kept, quotes are kept, and every other offset is unchanged,
    so positions in the result are positions in *text*.  The characters of a
    quoted identifier become ``_`` (its name is read from *text* at the same
    offsets), and a byte-order mark at the start becomes a space.
    """
    out = list(text)
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if c == '"':
            i += 1
            while i < n and text[i] != '"':
                if text[i] == "\\" and i + 1 < n:
                    out[i] = " "
                    i += 1
                if text[i] != "\n":
                    out[i] = " "
                i += 1
            i += 1
        elif text.startswith("//", i):
            while i < n and text[i] != "\n":
                out[i] = " "
                i += 1
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            for k in range(i, j):
                if text[k] != "\n":
                    out[k] = " "
            i = j
        elif c == "'":
            # A quoted identifier ('x y', '\\'' with escapes): its characters become
            # '_', so that nothing inside it reads as a keyword, a bracket or a string.
            i += 1
            while i < n and text[i] != "'":
                if text[i] == "\\" and i + 1 < n:
                    out[i] = "_"
                    i += 1
                out[i] = "_" if text[i] != "\n" else "\n"
                i += 1
            i += 1
        elif c == BOM and i == 0:
            out[i] = " "  # a UTF-8 byte-order mark before the within clause
            i += 1
        else:
            i += 1
    return "".join(out)


def matching_paren(masked: str, start: int) -> int:
    """Index just past the bracket that closes the one at *start* in masked text."""
    pairs = {"(": ")", "[": "]", "{": "}"}
    depth = 0
    for i in range(start, len(masked)):
        c = masked[i]
        if c in pairs:
            depth += 1
        elif c in ")]}":
            depth -= 1
            if depth == 0:
                return i + 1
    raise ValueError("unbalanced brackets")


def annotations(masked: str) -> list[str]:
    """Contents of the depth-0 ``annotation(...)`` clauses in a masked text."""
    found = []
    for m in re.finditer(r"\bannotation\s*\(", masked):
        depth = masked.count("(", 0, m.start()) - masked.count(")", 0, m.start())
        if depth != 0:
            continue
        close = matching_paren(masked, m.end() - 1)
        found.append(masked[m.end() : close - 1])
    return found


def strip_annotations(masked: str) -> str:
    """Remove every ``annotation(...)`` clause from a masked text."""
    out, pos = [], 0
    for m in re.finditer(r"\bannotation\s*\(", masked):
        if m.start() < pos:
            continue  # nested inside a clause already removed
        out.append(masked[pos : m.start()])
        pos = matching_paren(masked, m.end() - 1)
    out.append(masked[pos:])
    return " ".join(out)


def _string_at(text: str, masked: str, pos: int) -> tuple[str, int] | None:
    """If a string literal starts at *pos* (after spaces), return (its value, end)."""
    while pos < len(masked) and masked[pos].isspace():
        pos += 1
    if pos >= len(masked) or masked[pos] != '"':
        return None
    end = masked.index('"', pos + 1)
    raw = text[pos + 1 : end]
    value = re.sub(r"\\(.)", r"\1", raw)
    return value, end + 1


_BINOPS: dict[type, Callable[[float, float], float]] = {
    ast.Add: operator.add,
    ast.Sub: operator.sub,
    ast.Mult: operator.mul,
    ast.Div: operator.truediv,
    ast.Pow: operator.pow,
}


def eval_number(expr: str, names: dict[str, float] | None = None) -> float:
    """Evaluate a numeric Modelica expression of literals, names and + - * / ^.

    Raises ``ValueError`` for anything else (function calls, unknown names).
    """
    env = names or {}
    try:
        tree = ast.parse(expr.strip().replace("^", "**"), mode="eval")
    except SyntaxError as exc:
        raise ValueError(f"not a number: {expr!r}") from exc

    def ev(node: ast.AST) -> float:
        if isinstance(node, ast.Expression):
            return ev(node.body)
        if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)):
            return float(node.value)
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
            v = ev(node.operand)
            return -v if isinstance(node.op, ast.USub) else v
        if isinstance(node, ast.BinOp) and type(node.op) in _BINOPS:
            return _BINOPS[type(node.op)](ev(node.left), ev(node.right))
        if isinstance(node, ast.Name) and node.id in env:
            return env[node.id]
        raise ValueError(f"cannot evaluate {expr!r}")

    return ev(tree)


def parse_experiment(text: str) -> Experiment | None:
    """Read the ``experiment(...)`` annotation from Modelica text, or None if absent.

    *text* may be a whole class, an ``annotation(...)`` clause or just the
    ``experiment(...)`` call; comments and strings are ignored.
    """
    masked = mask(text)
    m = re.search(r"\bexperiment\s*\(", masked)
    if m is None:
        return None
    close = matching_paren(masked, m.end() - 1)
    args = masked[m.end() : close - 1]
    values: dict[str, float] = {}
    for part in _split_top(args, ","):
        key, eq, value = part.partition("=")
        key = key.strip()
        if not eq or key not in ("StartTime", "StopTime", "Interval", "Tolerance"):
            continue  # vendor entries such as __Dymola_Algorithm
        values[key] = eval_number(value)
    return Experiment(
        start_time=values.get("StartTime", 0.0),
        stop_time=values.get("StopTime", 1.0),
        interval=values.get("Interval"),
        tolerance=values.get("Tolerance"),
    )


def split_spans(text: str, start: int, end: int, sep: str) -> list[tuple[int, int]]:
    """The (start, end) spans of *text*[start:end] split at *sep* characters outside brackets."""
    spans, depth, last = [], 0, start
    for i in range(start, end):
        c = text[i]
        if c in "([{":
            depth += 1
        elif c in ")]}":
            depth -= 1
        elif c == sep and depth == 0:
            spans.append((last, i))
            last = i + 1
    spans.append((last, end))
    return spans


def _split_top(text: str, sep: str) -> list[str]:
    """Split *text* at *sep* characters outside brackets."""
    return [text[a:b] for a, b in split_spans(text, 0, len(text), sep)]


def split_top(text: str, sep: str = ",") -> list[str]:
    """Public form of the bracket-aware splitter (used by the connector counter)."""
    return _split_top(text, sep)


@dataclass
class _Open:
    """A long class definition whose ``end`` has not been seen yet."""

    name: str
    full: str
    kind: str
    prefixes: tuple[str, ...]
    start: int
    description: str
    protected: bool
    section_protected: bool = False
    children: list[tuple[int, int]] = field(default_factory=list)
    extends_class: bool = False


def scan_source(text: str, path: Path | str = "<string>") -> list[ModelicaClass]:
    """Find every class defined in one Modelica source text (nested ones too).

    Full names start from the file's ``within`` clause. Classes are returned
    in source order of their headers.
    """
    path = Path(path)
    masked = mask(text)
    wm = _WITHIN.match(masked)
    within = re.sub(r"\s+", "", _original(text, wm, "name")) if wm and wm.group("name") else ""
    found: list[tuple[int, ModelicaClass]] = []
    stack: list[_Open] = []
    depth = 0
    pos = 0
    while True:
        m = _TOKEN.search(masked, pos)
        if m is None:
            break
        pos = m.end()
        if m.group("open"):
            depth += 1
        elif m.group("close"):
            depth -= 1
        elif m.group("section"):
            if depth == 0 and stack:
                stack[-1].section_protected = m.group("section") == "protected"
        elif m.group("end"):
            if depth != 0 or not stack or _original(text, m, "endname") != stack[-1].name:
                continue
            top = stack.pop()
            start, end = top.start, m.end()
            body = list(masked[start:end])
            for c0, c1 in top.children:
                body[c0 - start : c1 - start] = " " * (c1 - c0)
            own = "".join(body)
            found.append((start, _make_class(top, path, own)))
            if stack:
                stack[-1].children.append((start, end))
        elif m.group("header"):
            if depth != 0:
                continue  # e.g. redeclare model X = Y inside a modifier
            prefixes = tuple(m.group("prefixes").split())
            name = _original(text, m, "name")
            scope = stack[-1].full if stack else within
            full = f"{scope}.{name}" if scope else name
            protected = bool(stack and stack[-1].section_protected)
            after = m.end()
            if m.group("ext"):  # 'model extends Base(...)': skip the modifier
                k = after
                while k < len(masked) and masked[k].isspace():
                    k += 1
                if k < len(masked) and masked[k] == "(":
                    after = matching_paren(masked, k)
            k = after
            while k < len(masked) and masked[k].isspace():
                k += 1
            if k < len(masked) and masked[k] == "=":
                end = _statement_end(masked, k)
                defn = masked[m.start() : end]
                desc = _short_description(text, masked, k + 1, end)
                cls = ModelicaClass(
                    name=full,
                    kind=m.group("kind"),
                    partial="partial" in prefixes,
                    path=path,
                    experiment=_experiment_of(defn, full, path),
                    description=desc,
                    protected=protected,
                    short=True,
                    prefixes=prefixes,
                    body=defn,
                    offset=m.start(),
                )
                found.append((m.start(), cls))
                if stack:
                    stack[-1].children.append((m.start(), end))
                pos = end
                continue
            s = _string_at(text, masked, after)
            stack.append(
                _Open(
                    name=name,
                    full=full,
                    kind=m.group("kind"),
                    prefixes=prefixes,
                    start=m.start(),
                    description=s[0] if s else "",
                    protected=protected,
                    extends_class=bool(m.group("ext")),
                )
            )
    if stack:
        raise LibraryScanError(path, f"class {stack[-1].full} has no matching 'end {stack[-1].name};'",
                               line=text.count("\n", 0, stack[-1].start) + 1)
    found.sort(key=lambda item: item[0])
    return [cls for _, cls in found]


def _original(text: str, m: re.Match[str], group: str) -> str:
    """What a group of a match in the masked text says in the original (quoted names are masked)."""
    return text[m.start(group):m.end(group)]


def _statement_end(masked: str, start: int) -> int:
    """Index just past the ';' that ends the statement containing *start*."""
    depth = 0
    for i in range(start, len(masked)):
        c = masked[i]
        if c in "([{":
            depth += 1
        elif c in ")]}":
            depth -= 1
        elif c == ";" and depth == 0:
            return i + 1
    raise ValueError("statement without ';'")


def _short_description(text: str, masked: str, start: int, end: int) -> str:
    """The description string of a short class definition (first string at depth 0)."""
    depth = 0
    for i in range(start, end):
        c = masked[i]
        if c in "([{":
            depth += 1
        elif c in ")]}":
            depth -= 1
        elif c == '"' and depth == 0:
            s = _string_at(text, masked, i)
            return s[0] if s else ""
        elif masked.startswith("annotation", i) and depth == 0:
            break
    return ""


def _make_class(top: _Open, path: Path, own: str) -> ModelicaClass:
    """Build the ModelicaClass of a closed long definition from its own text."""
    return ModelicaClass(
        name=top.full,
        kind=top.kind,
        partial="partial" in top.prefixes,
        path=path,
        experiment=_experiment_of(" ".join(annotations(own)), top.full, path),
        description=top.description,
        protected=top.protected,
        short=False,
        prefixes=top.prefixes,
        body=own,
        offset=top.start,
        extends_class=top.extends_class,
    )


def _experiment_of(text: str, name: str, path: Path) -> Experiment | None:
    """parse_experiment, with a scan error naming the class when a value is not a number."""
    try:
        return parse_experiment(text)
    except ValueError as exc:
        raise LibraryScanError(path, f"experiment annotation of {name}: {exc}") from exc
