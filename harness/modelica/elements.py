"""Declarations, modifiers and connect equations of one scanned class, with source offsets.

:mod:`harness.modelica.scan` finds classes and masks comments and strings; this
module reads the elements of one class from that masked text: component
declarations (type, prefixes, array dimensions, modifiers, binding,
description, annotation, ``constrainedby``), ``extends`` clauses, the class
annotation, ``connect`` equations with their annotations, and where the
equation and algorithm sections are. Offsets are absolute offsets in the
file, so :meth:`Source.line` turns any of them into a line number, and
annotation and binding texts are cut from the original (unmasked) text, so
they keep their strings.

It is not a Modelica parser: it reads the declarations the library and the
MSL write (one clause per statement), not every corner of the grammar.
"""

from __future__ import annotations

import bisect
import re
from dataclasses import dataclass, replace
from pathlib import Path

from harness.modelica.scan import ModelicaClass, mask, matching_paren, split_spans

__all__ = ["Component", "Connect", "Elements", "Extends", "Modifier", "Source", "elements_of", "source_of"]


@dataclass(frozen=True)
class Source:
    """One Modelica file: its text, the masked text and a line index."""

    path: Path
    text: str
    masked: str
    newlines: tuple[int, ...]

    def line(self, offset: int) -> int:
        """The 1-based line number of an absolute offset."""
        return bisect.bisect_right(self.newlines, offset - 1) + 1 if self.newlines else 1


_sources: dict[Path, tuple[tuple[int, int], Source]] = {}


def source_of(path: Path | str) -> Source:
    """The :class:`Source` of a file, cached until it changes."""
    path = Path(path)
    st = path.stat()
    key = (st.st_mtime_ns, st.st_size)
    hit = _sources.get(path)
    if hit is not None and hit[0] == key:
        return hit[1]
    text = path.read_text(encoding="utf-8")
    src = Source(path, text, mask(text), tuple(i for i, c in enumerate(text) if c == "\n"))
    _sources[path] = (key, src)
    return src


@dataclass(frozen=True)
class Modifier:
    """One argument of a modification, ``[each] [final] name[(args)] [= binding]``.

    For ``redeclare Type name(args)`` ``redeclare`` is set and ``type_name``
    names the new type. ``binding`` is the original text after ``=``.
    """

    name: str
    offset: int
    each: bool = False
    final: bool = False
    redeclare: bool = False
    type_name: str = ""
    binding: str | None = None
    args: tuple[Modifier, ...] = ()
    has_args: bool = False


@dataclass(frozen=True)
class Component:
    """One component declaration of a class."""

    name: str
    type_name: str
    prefixes: frozenset[str]
    dims: tuple[str, ...]
    modifiers: tuple[Modifier, ...]
    binding: str | None
    description: str
    annotation: str | None
    constrainedby: str | None
    offset: int
    protected: bool
    conditional: bool = False
    end: int = 0  # end of the declaration statement

    def modifier(self, name: str) -> Modifier | None:
        """The top-level modifier of that name, if any."""
        return next((m for m in self.modifiers if m.name == name), None)


@dataclass(frozen=True)
class Extends:
    """An ``extends`` clause (or the base of a short class definition)."""

    type_name: str
    modifiers: tuple[Modifier, ...]
    annotation: str | None
    offset: int


@dataclass(frozen=True)
class Connect:
    """A ``connect(a, b)`` equation and its annotation."""

    a: str
    b: str
    annotation: str | None
    offset: int


@dataclass(frozen=True)
class Elements:
    """What one class declares, with absolute offsets into ``source``."""

    cls: ModelicaClass
    source: Source
    components: tuple[Component, ...]
    extends: tuple[Extends, ...]
    connects: tuple[Connect, ...]
    annotation: str | None
    annotation_offset: int
    sections: tuple[tuple[str, int, int], ...]  # ("equation" | "algorithm", start, end)

    def line(self, offset: int) -> int:
        """Line number of an absolute offset in this class's file."""
        return self.source.line(offset)


_PREFIXES = frozenset({"redeclare", "final", "inner", "outer", "replaceable", "flow", "stream", "discrete",
                       "parameter", "constant", "input", "output", "encapsulated", "partial", "expandable"})
_CLASS_KINDS = frozenset({"model", "block", "class", "package", "function", "record", "connector", "type",
                          "operator"})
_NAME = re.compile(r"\.?[A-Za-z_]\w*(?:\s*\.\s*[A-Za-z_]\w*)*")
_WORD = re.compile(r"[A-Za-z_]\w*")
_SECTION = re.compile(r"\s*(?P<kw>initial\s+equation|initial\s+algorithm|equation|algorithm|public|protected)\b")


def _skip_ws(m: str, i: int, end: int) -> int:
    while i < end and m[i].isspace():
        i += 1
    return i


def _word_at(m: str, i: int, end: int) -> str:
    w = _WORD.match(m, i, end)
    return w.group(0) if w else ""


def _strip(m: str, s: int, e: int) -> tuple[int, int]:
    while s < e and m[s].isspace():
        s += 1
    while e > s and m[e - 1].isspace():
        e -= 1
    return s, e


_OPERAND_AFTER = frozenset("+-*/^=<>([{,:")
_OPERAND_WORDS = frozenset({"then", "else", "elseif", "if", "and", "or", "not", "in"})


def _expr_end(m: str, i: int, end: int) -> int:
    """End of an expression starting at *i* in masked text.

    It ends at a depth-0 ',', a closing bracket of the enclosing level,
    ``annotation``, ``constrainedby``, or a string where no operand is
    expected (a description string); a string where an operand is expected
    (``unit="m"``, ``"a" + "b"``) is part of the expression.
    """
    depth, expect = 0, True
    while i < end:
        c = m[i]
        if c.isspace():
            i += 1
            continue
        if c == '"':
            if depth == 0 and not expect:
                return i
            i = m.index('"', i + 1) + 1
            expect = False
            continue
        if c in "([{":
            depth += 1
            expect = True
        elif c in ")]}":
            if depth == 0:
                return i
            depth -= 1
            expect = False
        elif c == "," and depth == 0:
            return i
        elif c.isalpha() or c == "_":
            w = _WORD.match(m, i, end)
            word = w.group(0) if w else c
            if depth == 0 and word in ("annotation", "constrainedby"):
                return i
            expect = word in _OPERAND_WORDS
            i += len(word)
            continue
        elif c.isdigit() or c == ".":
            num = re.match(r"\d*\.?\d*(?:[eE][+-]?\d+)?", m[i:end])
            i += max(len(num.group(0)) if num else 1, 1)
            expect = False
            continue
        else:
            expect = c in _OPERAND_AFTER
        i += 1
    return i


class _Reader:
    """Reads the elements of one class body (masked text with absolute offsets)."""

    def __init__(self, cls: ModelicaClass, src: Source) -> None:
        self.cls = cls
        self.src = src
        self.base = cls.offset
        # The body with nested classes blanked, positioned as in the file.
        self.m = " " * cls.offset + cls.body
        self.end = cls.offset + len(cls.body)

    def text(self, s: int, e: int) -> str:
        return self.src.text[s:e].strip()

    # --- small pieces ----------------------------------------------------
    def string(self, i: int) -> tuple[str, int]:
        """A description string (with '+' concatenation) at *i*, or ('', i)."""
        m, parts = self.m, []
        j = _skip_ws(m, i, self.end)
        while j < self.end and m[j] == '"':
            close = m.index('"', j + 1)
            parts.append(re.sub(r"\\(.)", r"\1", self.src.text[j + 1:close]))
            i = close + 1
            j = _skip_ws(m, i, self.end)
            if j < self.end and m[j] == "+":
                j = _skip_ws(m, j + 1, self.end)
                if j < self.end and m[j] == '"':
                    continue
            break
        return "".join(parts), i

    def annotation(self, i: int) -> tuple[str | None, int]:
        """``annotation(...)`` at *i*: (its original inner text, end), or (None, i)."""
        j = _skip_ws(self.m, i, self.end)
        if _word_at(self.m, j, self.end) != "annotation":
            return None, i
        k = _skip_ws(self.m, j + len("annotation"), self.end)
        if k >= self.end or self.m[k] != "(":
            return None, i
        close = matching_paren(self.m, k)
        return self.src.text[k + 1:close - 1], close

    def modifiers(self, s: int, e: int) -> tuple[Modifier, ...]:
        """The arguments of a modification whose inner text is *m*[s:e]."""
        out = []
        for a, b in split_spans(self.m, s, e, ","):
            a, b = _strip(self.m, a, b)
            if a < b:
                mod = self.modifier(a, b)
                if mod is not None:
                    out.append(mod)
        return tuple(out)

    def modifier(self, s: int, e: int) -> Modifier | None:
        m = self.m
        flags = {"each": False, "final": False, "redeclare": False}
        i = s
        while True:
            w = _word_at(m, i, e)
            if w in ("each", "final", "redeclare", "replaceable"):
                if w in flags:
                    flags[w] = True
                i = _skip_ws(m, i + len(w), e)
                continue
            break
        type_name = ""
        if flags["redeclare"]:
            w = _word_at(m, i, e)
            if w in _CLASS_KINDS:
                name = _word_at(m, _skip_ws(m, i + len(w), e), e)
                return Modifier(name, s, redeclare=True, **{k: v for k, v in flags.items() if k != "redeclare"})
            n = _NAME.match(m, i, e)
            if n is None:
                return None
            type_name = re.sub(r"\s+", "", n.group(0))
            i = _skip_ws(m, n.end(), e)
            if i < e and m[i] == "[":
                i = _skip_ws(m, matching_paren(m, i), e)
        n = _NAME.match(m, i, e)
        if n is None:
            return None
        name = re.sub(r"\s+", "", n.group(0))
        offset = n.start()
        i = _skip_ws(m, n.end(), e)
        if i < e and m[i] == "[":  # subscripted redeclared component
            i = _skip_ws(m, matching_paren(m, i), e)
        args: tuple[Modifier, ...] = ()
        has_args = False
        if i < e and m[i] == "(":
            close = matching_paren(m, i)
            args, has_args = self.modifiers(i + 1, close - 1), True
            i = _skip_ws(m, close, e)
        binding = None
        if i < e and m[i] == "=":
            j = _expr_end(m, i + 1, e)
            binding = self.text(i + 1, j)
        return Modifier(name, offset, flags["each"], flags["final"], flags["redeclare"], type_name, binding,
                        args, has_args)

    # --- statements ------------------------------------------------------
    def body_start(self) -> int:
        """Offset just past the header, its modification (``model extends X(...)``) and description."""
        m = self.m
        h = re.compile(rf"(?:[A-Za-z_]\w*\s+)*?(?:{'|'.join(sorted(_CLASS_KINDS))})\s+(?P<ext>extends\s+)?"
                       rf"{re.escape(self.cls.short_name)}\b")
        hm = h.match(m, self.base)
        i = hm.end() if hm else self.base
        j = _skip_ws(m, i, self.end)
        if hm and hm.group("ext") and j < self.end and m[j] == "(":
            i = matching_paren(m, j)
        _, i = self.string(i)
        return i

    def body_end(self) -> int:
        tail = re.search(rf"\bend\s+{re.escape(self.cls.short_name)}\s*;\s*$", self.m[self.base:self.end])
        return self.base + tail.start() if tail else self.end

    def read(self) -> Elements:
        if self.cls.short:
            return self.read_short()
        comps: list[Component] = []
        exts: list[Extends] = []
        conns: list[Connect] = []
        sections: list[tuple[str, int, int]] = []
        annotation, annotation_offset = None, -1
        section, protected = "elements", False
        start, stop = self.body_start(), self.body_end()
        for s, e in split_spans(self.m, start, stop, ";"):
            while True:
                kw = _SECTION.match(self.m, s, e)
                if kw is None:
                    break
                word = kw.group("kw").split()[-1]
                if word in ("public", "protected"):
                    section, protected = "elements", word == "protected"
                else:
                    section = word
                s = kw.end()
            s, e = _strip(self.m, s, e)
            if s >= e:
                continue
            if _word_at(self.m, s, e) == "annotation":
                annotation, _ = self.annotation(s)
                annotation_offset = s
                continue
            if section != "elements":
                if sections and sections[-1][0] == section and sections[-1][2] <= s:
                    sections[-1] = (section, sections[-1][1], e + 1)
                else:
                    sections.append((section, s, e + 1))
                c = re.search(r"\bconnect\s*\(", self.m[s:e])
                if c is not None and section == "equation":
                    conns.append(self.connect(s + c.start(), s + c.end() - 1, e))
                continue
            w = _word_at(self.m, s, e)
            if w == "extends":
                exts.append(self.extends(s + len(w), e, s))
            elif w in ("import", "external"):
                continue
            else:
                comps.extend(self.components(s, e, protected))
        return Elements(self.cls, self.src, tuple(comps), tuple(exts), tuple(conns), annotation,
                        annotation_offset, tuple(sections))

    def read_short(self) -> Elements:
        m = self.m
        eq = m.index("=", self.base)
        i = _skip_ws(m, eq + 1, self.end)
        while _word_at(m, i, self.end) in _PREFIXES:
            i = _skip_ws(m, i + len(_word_at(m, i, self.end)), self.end)
        ext = self.extends(i, self.end - 1, i)
        annotation = None
        a = re.search(r"\bannotation\s*\(", m[self.base:self.end])
        if a is not None:
            annotation, _ = self.annotation(self.base + a.start())
        return Elements(self.cls, self.src, (), (ext,), (), annotation,
                        self.base + a.start() if a else -1, ())

    def extends(self, s: int, e: int, offset: int) -> Extends:
        m = self.m
        i = _skip_ws(m, s, e)
        n = _NAME.match(m, i, e)
        name = re.sub(r"\s+", "", n.group(0)) if n else ""
        i = _skip_ws(m, n.end() if n else i, e)
        if i < e and m[i] == "[":
            i = _skip_ws(m, matching_paren(m, i), e)
        mods: tuple[Modifier, ...] = ()
        if i < e and m[i] == "(":
            close = matching_paren(m, i)
            mods = self.modifiers(i + 1, close - 1)
            i = close
        _, i = self.string(i)
        annotation, _ = self.annotation(i)
        return Extends(name, mods, annotation, offset)

    def connect(self, s: int, open_paren: int, e: int) -> Connect:
        close = matching_paren(self.m, open_paren)
        parts = split_spans(self.m, open_paren + 1, close - 1, ",")
        a = re.sub(r"\s+", "", self.m[parts[0][0]:parts[0][1]])
        b = re.sub(r"\s+", "", self.m[parts[1][0]:parts[1][1]]) if len(parts) > 1 else ""
        annotation, _ = self.annotation(close)
        return Connect(a, b, annotation, s)

    def components(self, s: int, e: int, protected: bool) -> list[Component]:
        m = self.m
        prefixes = set()
        i = s
        while True:
            w = _word_at(m, i, e)
            if w in _PREFIXES:
                prefixes.add(w)
                i = _skip_ws(m, i + len(w), e)
                continue
            break
        if _word_at(m, i, e) in _CLASS_KINDS:
            return []  # a class definition left in place (e.g. inside a redeclaration)
        n = _NAME.match(m, i, e)
        if n is None:
            return []
        type_name = re.sub(r"\s+", "", n.group(0))
        i = _skip_ws(m, n.end(), e)
        type_dims: tuple[str, ...] = ()
        if i < e and m[i] == "[":
            close = matching_paren(m, i)
            type_dims = tuple(self.text(a, b) for a, b in split_spans(m, i + 1, close - 1, ","))
            i = _skip_ws(m, close, e)
        out: list[Component] = []
        constrained: str | None = None
        while i < e:
            c = _WORD.match(m, i, e)
            if c is None:
                break
            if c.group(0) == "constrainedby":
                j = _skip_ws(m, c.end(), e)
                cn = _NAME.match(m, j, e)
                constrained = re.sub(r"\s+", "", cn.group(0)) if cn else ""
                i = _skip_ws(m, cn.end() if cn else j, e)
                if i < e and m[i] == "(":
                    i = _skip_ws(m, matching_paren(m, i), e)
                desc, i = self.string(i)
                annotation, i = self.annotation(i)
                if out:  # the clause's comment describes the (last) component
                    last = out[-1]
                    out[-1] = replace(last, description=desc or last.description, constrainedby=constrained,
                                      annotation=annotation if annotation is not None else last.annotation, end=e)
                i = _skip_ws(m, i, e)
                continue
            name, offset = c.group(0), c.start()
            i = _skip_ws(m, c.end(), e)
            dims = type_dims
            if i < e and m[i] == "[":
                close = matching_paren(m, i)
                dims = type_dims + tuple(self.text(a, b) for a, b in split_spans(m, i + 1, close - 1, ","))
                i = _skip_ws(m, close, e)
            mods: tuple[Modifier, ...] = ()
            if i < e and m[i] == "(":
                close = matching_paren(m, i)
                mods = self.modifiers(i + 1, close - 1)
                i = _skip_ws(m, close, e)
            binding = None
            conditional = False
            if i < e and m[i] == "=":
                j = _expr_end(m, i + 1, e)
                binding = self.text(i + 1, j)
                i = _skip_ws(m, j, e)
            elif _word_at(m, i, e) == "if":
                j = _expr_end(m, i + 2, e)
                conditional = True
                i = _skip_ws(m, j, e)
            desc, i = self.string(i)
            annotation, i = self.annotation(i)
            out.append(Component(name, type_name, frozenset(prefixes), dims, mods, binding, desc, annotation,
                                 None, offset, protected, conditional, e))
            i = _skip_ws(m, i, e)
            if i < e and m[i] == ",":
                i = _skip_ws(m, i + 1, e)
        return out


_elements: dict[tuple[str, Path, int], Elements] = {}


def elements_of(cls: ModelicaClass) -> Elements:
    """The :class:`Elements` of a scanned class (cached per file version)."""
    src = source_of(cls.path)
    key = (cls.name, cls.path, id(src))
    hit = _elements.get(key)
    if hit is None or hit.source is not src:
        hit = _Reader(cls, src).read()
        _elements[key] = hit
    return hit
