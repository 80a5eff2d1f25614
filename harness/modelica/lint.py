"""The library check, ``python -m harness lint``: rules every class of the library keeps.

Each rule returns :class:`Finding` objects that name the file and line
(``path:line: rule: message``). The rules:

``documentation``
    every public class has a description string and ``Documentation(info=...)``
    (unit types, short ``type`` definitions as in ``Modelica.Units.SI``, need
    the description only);
``unit``
    every ``Real`` parameter and variable (and every ``RealInput``/``RealOutput``
    component) has a unit or is declared with a type from ``OmniWheels.Units``.
    Exempt are constants and what is unit-polymorphic as in the MSL: the
    inputs and outputs of functions (``Modelica.Math``) and the generic signal
    blocks of ``OmniWheels.Blocks`` (``Modelica.Blocks``), whose values take
    the unit of what they are called with or connected to;
``placement``
    every component of a model or block whose type is a model, block or
    connector has a ``Placement``; every ``connect`` has a ``Line``; a model
    built from components has (or inherits) a ``Diagram(coordinateSystem(...))``;
``experiment``
    every example (a non-partial model in an ``Examples`` package, or any
    model with an ``experiment`` annotation) gives StartTime, StopTime,
    Interval and Tolerance;
``package-order``
    every ``package.order`` lists exactly the classes of its folder, once each;
``constrainedby``
    every ``replaceable`` component or class has a ``constrainedby`` clause;
``connector-balance``
    every physical connector has as many flow as potential variables;
``record-binding``
    no record parameter has both a whole-record binding and field-by-field
    modifications (OpenModelica and Rumoca read that differently);
``event-condition``
    no event condition (``if``/``elseif``/``when`` outside ``noEvent`` and
    outside functions) combines relations with ``and``/``or``, unless it
    depends on parameters only;
``example-signals``
    every example of a library with reference results (``ReferenceResults``
    beside it) has its ``comparisonSignals.txt``, the one listing of what it
    plots and compares (:mod:`harness.modelica.examples`).
``diagram-text``
    no two texts of a model's diagram overlap (its own texts, and the
    labels of its components' icons: two components' labels, or a label and
    a text of the diagram's own); an overlap is told where it first appears,
    not again in every class that extends it;
``matrix-derivative``
    no equation multiplies ``der(...)`` by a matrix parameter (``I*der(w) =
    ...``) unless it is bound to ``diagonal(...)`` or ``identity(...)``: solve
    for ``der(w)`` with the inverse computed once as a parameter.

See ``OmniWheels.UsersGuide.ToolNeutralModelica`` for the last three.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path

from harness.errors import HarnessError
from harness.modelica import examples, library
from harness.modelica.annotations import AnnotationError
from harness.modelica.connectors import connector_balance
from harness.modelica.draw import Drawer, Placed
from harness.modelica.elements import Component, Elements, Modifier
from harness.modelica.graphics import Text
from harness.modelica.index import LibraryIndex
from harness.modelica.scan import (
    LibraryScanError,
    ModelicaClass,
    mask,
    matching_paren,
    read_source,
    scan_source,
    split_top,
)

__all__ = ["Finding", "RULES", "lint", "main"]

EXPERIMENT_KEYS = ("StartTime", "StopTime", "Interval", "Tolerance")
GENERIC_SIGNAL_PACKAGE = "OmniWheels.Blocks."


@dataclass(frozen=True, order=True)
class Finding:
    """One violated rule at one place."""

    path: Path
    line: int
    rule: str
    message: str = field(compare=False)

    def __str__(self) -> str:
        """``path:line: rule: message`` with the path relative to the working directory when inside it."""
        try:
            shown = self.path.resolve().relative_to(Path.cwd().resolve())
        except ValueError:
            shown = self.path
        return f"{shown}:{self.line}: {self.rule}: {self.message}"


class _Context:
    """What the rules share: the classes, the index and line lookup."""

    def __init__(self, root: Path) -> None:
        self.root = root
        self.unreadable: list[Finding] = []
        classes: list[ModelicaClass] = []
        for path in library.source_files(root):
            if path.suffix != ".mo":
                continue
            try:
                classes.extend(scan_source(path.read_text(encoding="utf-8"), path))
            except LibraryScanError as exc:
                self.unreadable.append(Finding(path, exc.line or 1, "syntax", exc.problem))
        self.index = LibraryIndex(classes)
        self.classes = []
        for cls in classes:
            try:
                self.index.elements(cls.name)
            except ValueError as exc:  # unbalanced brackets, a string without its end, ...
                line = cls.path.read_text(encoding="utf-8").count("\n", 0, cls.offset) + 1
                self.unreadable.append(Finding(cls.path, line, "syntax",
                                               f"cannot read the declarations of {cls.name}: {exc}"))
                continue
            self.classes.append(cls)

    def at(self, cls: ModelicaClass, offset: int | None = None) -> tuple[Path, int]:
        """(file, line) of an offset in a class's file (its header when None)."""
        el = self.index.elements(cls.name)
        return cls.path, el.line(cls.offset if offset is None else offset)

    def finding(self, cls: ModelicaClass, offset: int | None, rule: str, message: str) -> Finding:
        path, line = self.at(cls, offset)
        return Finding(path, line, rule, message)


# --- documentation -------------------------------------------------------------------------


def rule_documentation(ctx: _Context) -> Iterable[Finding]:
    for cls in ctx.classes:
        if cls.protected:
            continue
        if not cls.description.strip():
            yield ctx.finding(cls, None, "documentation", f"class {cls.name} has no description string")
        if cls.short and cls.kind == "type":
            continue
        text = cls.annotation_text()
        if not re.search(r"\bDocumentation\s*\(\s*info\s*=", text):
            yield ctx.finding(cls, None, "documentation", f"class {cls.name} has no Documentation(info=...)")
        for info in _info_strings(cls):
            problem = html_problem(info)
            if problem:
                yield ctx.finding(cls, None, "documentation", f"class {cls.name}: Documentation(info=...) is not "
                                  f"valid HTML: {problem}")


def _info_strings(cls: ModelicaClass) -> list[str]:
    """The texts of the class's ``info="..."`` strings, read from its file at the masked body's offsets."""
    raw = read_source(cls.path)
    found = []
    for m in re.finditer(r'\binfo\s*=\s*"', cls.body):
        end = cls.body.find('"', m.end())
        if end > 0:
            found.append(raw[cls.offset + m.end(): cls.offset + end].replace('\\"', '"'))
    return found


# Elements whose end tag HTML requires here (a browser would repair the rest differently per tool).
_CLOSED = {"p", "ul", "ol", "li", "h1", "h2", "h3", "h4", "h5", "h6", "table", "tr", "td", "th", "pre", "code",
           "b", "i", "em", "strong", "a", "blockquote", "html"}
_BLOCKS = {"p", "ul", "ol", "h1", "h2", "h3", "h4", "h5", "h6", "table", "pre", "blockquote"}


def html_problem(html: str) -> str:
    """The first nesting error of the documentation's HTML ('' if none): an element left open, an end tag
    that closes another element, or a block (a list, a heading, a paragraph) inside a paragraph, which HTML
    does not allow (the paragraph ends before it, and its end tag is left over)."""
    from html.parser import HTMLParser

    problems: list[str] = []
    stack: list[str] = []

    class Checker(HTMLParser):
        def handle_starttag(self, tag: str, attrs: list) -> None:
            if tag in _BLOCKS and "p" in stack:
                problems.append(f"<{tag}> inside <p> (line {self.getpos()[0]} of the text)")
            if tag in _CLOSED:
                stack.append(tag)

        def handle_endtag(self, tag: str) -> None:
            if tag not in _CLOSED:
                return
            if not stack or stack[-1] != tag:
                open_ = f"<{stack[-1]}>" if stack else "nothing"
                problems.append(f"</{tag}> closes {open_} (line {self.getpos()[0]} of the text)")
                if tag in stack:
                    del stack[len(stack) - 1 - stack[::-1].index(tag):]
            else:
                stack.pop()

    checker = Checker()
    checker.feed(html)
    checker.close()
    if not problems and stack:
        problems.append(f"<{stack[-1]}> is not closed")
    return problems[0] if problems else ""


# --- units -----------------------------------------------------------------------------------


def _has_unit(comp: Component) -> bool:
    return comp.modifier("unit") is not None


def rule_unit(ctx: _Context) -> Iterable[Finding]:
    for cls in ctx.classes:
        if cls.short or (cls.kind == "block" and cls.name.startswith(GENERIC_SIGNAL_PACKAGE)):
            continue
        for comp in ctx.index.elements(cls.name).components:
            if "constant" in comp.prefixes or (cls.kind == "function" and comp.prefixes & {"input", "output"}):
                continue
            full = ctx.index.resolve(comp.type_name, cls.name)
            is_real = comp.type_name == "Real" or ctx.index.is_real_connector(full)
            if is_real and not _has_unit(comp):
                what = "parameter" if "parameter" in comp.prefixes else "variable"
                yield ctx.finding(cls, comp.offset, "unit",
                                  f"Real {what} {cls.short_name}.{comp.name} has no unit: use a type from "
                                  f"OmniWheels.Units or give unit=... (unit=\"1\" if dimensionless)")


# --- placements and lines ----------------------------------------------------------------------


def rule_placement(ctx: _Context) -> Iterable[Finding]:
    for cls in ctx.classes:
        if cls.short or cls.kind not in ("model", "block"):
            continue
        el = ctx.index.elements(cls.name)
        # An outer component (the world) refers to the model's inner one; it is not drawn, as in the MSL.
        drawn = [c for c in el.components if "outer" not in c.prefixes]
        for comp in drawn:
            full = ctx.index.resolve(comp.type_name, cls.name)
            kind = ctx.index.kind(full)
            if kind not in ("model", "block", "connector"):
                continue
            if comp.annotation is None or not re.search(r"\bPlacement\s*\(", mask(comp.annotation)):
                yield ctx.finding(cls, comp.offset, "placement",
                                  f"component {cls.short_name}.{comp.name} has no Placement annotation")
        placed = [c for c in drawn
                  if ctx.index.kind(ctx.index.resolve(c.type_name, cls.name)) in ("model", "block")]
        if placed and not any(re.search(r"\bDiagram\s*\(\s*coordinateSystem\s*\(",
                                        mask(ctx.index.elements(n).annotation or ""))
                              for n in ctx.index.ancestry(cls.name)):
            yield ctx.finding(cls, None, "placement",
                              f"{cls.short_name} is built from components but has no Diagram(coordinateSystem(...))")
        for conn in el.connects:
            if conn.annotation is None or not re.search(r"\bLine\s*\(", mask(conn.annotation)):
                yield ctx.finding(cls, conn.offset, "placement",
                                  f"connect({conn.a}, {conn.b}) in {cls.short_name} has no Line annotation")


# --- experiments -------------------------------------------------------------------------------


def experiment_keys(annotation: str | None) -> set[str] | None:
    """The argument names of the ``experiment(...)`` of an annotation text (None: no experiment)."""
    if annotation is None:
        return None
    masked = mask(annotation)
    m = re.search(r"\bexperiment\s*\(", masked)
    if m is None:
        return None
    close = matching_paren(masked, m.end() - 1)
    return {part.partition("=")[0].strip() for part in split_top(masked[m.end():close - 1], ",") if "=" in part}


def rule_experiment(ctx: _Context) -> Iterable[Finding]:
    for cls in ctx.classes:
        if cls.kind not in ("model", "block") or cls.partial:
            continue
        el = ctx.index.elements(cls.name)
        keys = experiment_keys(el.annotation)
        in_examples = cls.parent.rsplit(".", 1)[-1] == "Examples"
        if keys is None and not in_examples:
            continue
        if keys is None:
            yield ctx.finding(cls, None, "experiment", f"example {cls.name} has no experiment annotation")
            continue
        missing = [k for k in EXPERIMENT_KEYS if k not in keys]
        if missing:
            where = el.annotation_offset if el.annotation_offset >= 0 else None
            yield ctx.finding(cls, where, "experiment",
                              f"experiment annotation of {cls.name} does not give {', '.join(missing)}")


# --- package.order -------------------------------------------------------------------------------


def rule_package_order(ctx: _Context) -> Iterable[Finding]:
    by_file: dict[Path, list[ModelicaClass]] = {}
    for cls in ctx.classes:
        by_file.setdefault(cls.path.resolve(), []).append(cls)
    for package_mo in sorted(ctx.root.rglob("package.mo")):
        folder = package_mo.parent
        order_file = folder / "package.order"
        own = by_file.get(package_mo.resolve(), [])
        if not own:
            continue
        package = own[0]
        expected: dict[str, tuple[Path, int]] = {}
        for cls in own[1:]:
            if cls.parent == package.name:
                expected[cls.short_name] = ctx.at(cls)
        for mo in sorted(folder.glob("*.mo")):
            if mo.name != "package.mo":
                expected[mo.stem] = (mo, 1)
        for sub in sorted(folder.iterdir()):
            if sub.is_dir() and (sub / "package.mo").is_file():
                expected[sub.name] = (sub / "package.mo", 1)
        if not order_file.is_file():
            yield Finding(package_mo, 1, "package-order", f"package {package.name} has no package.order")
            continue
        listed: dict[str, int] = {}
        for n, line in enumerate(order_file.read_text(encoding="utf-8").splitlines(), 1):
            name = line.strip()
            if not name:
                continue
            if name in listed:
                yield Finding(order_file, n, "package-order", f"{name} is listed twice (also on line {listed[name]})")
                continue
            listed[name] = n
            if name not in expected:
                yield Finding(order_file, n, "package-order",
                              f"{name} is listed but {folder.name} has no such class")
        for name, (path, line) in expected.items():
            if name not in listed:
                yield Finding(path, line, "package-order", f"{name} is not listed in {order_file}")


# --- constrainedby -------------------------------------------------------------------------------


def rule_constrainedby(ctx: _Context) -> Iterable[Finding]:
    for cls in ctx.classes:
        if "replaceable" in cls.prefixes and not re.search(r"\bconstrainedby\b", cls.body):
            yield ctx.finding(cls, None, "constrainedby",
                              f"replaceable class {cls.name} has no constrainedby clause")
        if cls.short:
            continue
        for comp in ctx.index.elements(cls.name).components:
            if "replaceable" in comp.prefixes and comp.constrainedby is None:
                yield ctx.finding(cls, comp.offset, "constrainedby",
                                  f"replaceable component {cls.short_name}.{comp.name} has no constrainedby clause")


# --- connector balance -------------------------------------------------------------------------


def rule_connector_balance(ctx: _Context) -> Iterable[Finding]:
    by_name = {c.name: c for c in ctx.classes}
    try:
        balance = connector_balance(by_name)
    except ValueError as exc:
        first = next((c for c in ctx.classes if c.kind == "connector"), ctx.classes[0])
        yield ctx.finding(first, None, "connector-balance", f"cannot count connector variables: {exc}")
        return
    for name, b in balance.items():
        if not b.balanced:
            yield ctx.finding(by_name[name], None, "connector-balance",
                              f"connector {name} is unbalanced: {b.flows} flow and {b.potentials} potential "
                              f"variables")


# --- record parameters: binding and field modifiers ---------------------------------------------


@dataclass
class _RecordSites:
    bindings: list[tuple[Path, int]] = field(default_factory=list)
    fields: list[tuple[Path, int]] = field(default_factory=list)


class _RecordWalk:
    """Collects, per record parameter declaration, where it is bound whole and where field by field."""

    def __init__(self, ctx: _Context) -> None:
        self.ctx = ctx
        self.sites: dict[tuple[str, str], _RecordSites] = {}

    def is_record_parameter(self, owner: str, comp: Component) -> bool:
        if self.ctx.index.kind(self.ctx.index.type_of(owner, comp)) != "record":
            return False
        return bool(comp.prefixes & {"parameter", "constant"}) or self.ctx.index.kind(owner) == "record"

    def add(self, key: tuple[str, str], binding: bool, where: tuple[Path, int]) -> None:
        sites = self.sites.setdefault(key, _RecordSites())
        (sites.bindings if binding else sites.fields).append(where)

    def declarations(self) -> None:
        for cls in self.ctx.classes:
            el = self.ctx.index.elements(cls.name)
            for comp in el.components:
                if self.is_record_parameter(cls.name, comp):
                    if comp.binding is not None:
                        self.add((cls.name, comp.name), True, (cls.path, el.line(comp.offset)))
                    if comp.modifiers:
                        self.add((cls.name, comp.name), False, (cls.path, el.line(comp.offset)))
                self.modifiers(comp.modifiers, self.ctx.index.type_of(cls.name, comp), cls, el)
            scope = cls.parent if cls.short else cls.name
            for ext in el.extends:
                self.modifiers(ext.modifiers, self.ctx.index.resolve(ext.type_name, scope), cls, el)

    def modifiers(self, mods: Iterable[Modifier], target: str | None, cls: ModelicaClass, el: Elements) -> None:
        """Follow the modifiers written in *cls* that apply to an instance of class *target*."""
        if target is None:
            return
        for mod in mods:
            owner_cls: str | None = target
            parts = mod.name.split(".")
            for part in parts[:-1]:
                hit = self.ctx.index.find_component(owner_cls, part) if owner_cls else None
                owner_cls = self.ctx.index.type_of(*hit) if hit else None
            hit = self.ctx.index.find_component(owner_cls, parts[-1]) if owner_cls else None
            if hit is None:
                continue
            owner, comp = hit
            comp_type = (self.ctx.index.resolve(mod.type_name, cls.name) if mod.redeclare and mod.type_name
                         else self.ctx.index.type_of(owner, comp))
            where = (cls.path, el.line(mod.offset))
            if self.is_record_parameter(owner, comp):
                if mod.binding is not None:
                    self.add((owner, comp.name), True, where)
                if mod.args:
                    self.add((owner, comp.name), False, where)
            if mod.args:
                self.modifiers(mod.args, comp_type, cls, el)


def _places(sites: list[tuple[Path, int]], root: Path) -> str:
    shown = []
    for path, line in sorted(set(sites))[:3]:
        try:
            rel = path.resolve().relative_to(root.resolve().parent)
        except ValueError:
            rel = path
        shown.append(f"{rel}:{line}")
    more = f" and {len(set(sites)) - 3} more" if len(set(sites)) > 3 else ""
    return ", ".join(shown) + more


def rule_record_binding(ctx: _Context) -> Iterable[Finding]:
    walk = _RecordWalk(ctx)
    walk.declarations()
    for (owner, name), sites in sorted(walk.sites.items()):
        if sites.bindings and sites.fields:
            cls = ctx.index.get(owner)
            assert cls is not None
            comp = next(c for c in ctx.index.elements(owner).components if c.name == name)
            yield ctx.finding(cls, comp.offset, "record-binding",
                              f"record parameter {cls.short_name}.{name} is bound whole "
                              f"({_places(sites.bindings, ctx.root)}) and modified field by field "
                              f"({_places(sites.fields, ctx.root)}): OpenModelica keeps the binding, Rumoca the "
                              f"field modifiers; give defaults as field modifiers and pass records on field by field")


# --- event conditions ------------------------------------------------------------------------------

_RELATION = re.compile(r"<=|>=|<>|==|<|>")
_LOGIC = re.compile(r"\b(?:and|or)\b")
_KEYWORDS = frozenset({"and", "or", "not", "true", "false", "if", "then", "else", "elseif", "end", "der", "pre",
                       "initial", "terminal", "noEvent", "smooth", "sample", "edge", "change"})


def _blank_calls(text: str, name: str) -> str:
    """*text* with every ``name(...)`` call replaced by spaces."""
    out = text
    for m in reversed(list(re.finditer(rf"\b{name}\s*\(", text))):
        close = matching_paren(text, m.end() - 1)
        out = out[:m.start()] + " " * (close - m.start()) + out[close:]
    return out


def _parameter_names(ctx: _Context, cls: ModelicaClass) -> set[str]:
    names = {c.name for _, c in ctx.index.components(cls.name) if c.prefixes & {"parameter", "constant"}}
    names |= set(re.findall(r"\bfor\s+(\w+)\s+in\b", cls.body))
    return names


def _conditions(masked: str, start: int, end: int) -> Iterable[tuple[int, str]]:
    """(offset, condition) of the if/elseif/when conditions in masked[start:end]."""
    for m in re.finditer(r"\b(if|elseif|when)\b", masked[start:end]):
        s = start + m.end()
        depth = 0
        for i in range(s, end):
            c = masked[i]
            if c in "([{":
                depth += 1
            elif c in ")]}":
                depth -= 1
                if depth < 0:
                    break
            elif depth == 0 and masked.startswith("then", i) and not masked[i - 1].isalnum() \
                    and not masked[i + 4:i + 5].isalnum():
                yield start + m.start(), masked[s:i]
                break


def rule_event_condition(ctx: _Context) -> Iterable[Finding]:
    for cls in ctx.classes:
        if cls.short or cls.kind in ("function", "package", "record", "type", "connector"):
            continue
        el = ctx.index.elements(cls.name)
        masked = el.source.masked
        params = _parameter_names(ctx, cls)
        regions = [(s, e) for _, s, e in el.sections]
        regions += [(c.offset, c.end) for c in el.components
                    if c.binding is not None and not c.prefixes & {"parameter", "constant"}]
        seen: set[int] = set()
        for s, e in regions:
            region = _blank_calls(masked[s:e], "noEvent")
            for offset, cond in _conditions(region, 0, len(region)):
                if s + offset in seen:
                    continue
                seen.add(s + offset)
                if not _LOGIC.search(cond) or len(_RELATION.findall(cond)) < 2:
                    continue
                names = {n.split(".")[0] for n in re.findall(r"\b[A-Za-z_][\w.]*\b(?!\s*\()", cond)}
                varying = sorted(n for n in names - _KEYWORDS if n not in params and not n[0].isdigit())
                if varying:
                    yield ctx.finding(cls, s + offset, "event-condition",
                                      f"condition '{' '.join(cond.split())}' in {cls.short_name} combines relations "
                                      f"with and/or on {', '.join(varying)}: nest the ifs so that every relation is "
                                      f"located on its own")


# --- what an example plots and compares --------------------------------------------------------


def rule_example_signals(ctx: _Context) -> Iterable[Finding]:
    """Every example of a library with reference results (a ReferenceResults folder beside it) has its listing."""
    references = ctx.root.resolve().parent / "ReferenceResults"
    if not references.is_dir():
        return
    for cls in ctx.classes:
        if not examples.is_example(cls):
            continue
        listing = examples.listing_path(cls.name, references)
        if not listing.is_file():
            yield ctx.finding(cls, None, "example-signals",
                              f"example {cls.name} has no {listing.relative_to(references.parent)}, which says what "
                              f"it plots and compares (make it: python -m harness regress --update {cls.name})")
            continue
        try:
            examples.read_listing(listing)
        except ValueError as exc:
            yield ctx.finding(cls, None, "example-signals", str(exc))


# --- matrix-derivative -----------------------------------------------------------------------

_MATRIX_TIMES_DER = re.compile(r"(?<![\w.])([A-Za-z_]\w*)\s*\*\s*der\s*\(")
_STRUCTURED = re.compile(r"^\s*(diagonal|identity)\s*\(")


def rule_matrix_derivative(ctx: _Context) -> Iterable[Finding]:
    """``M*der(x)`` in an equation, with M a matrix parameter whose zeros are not exact by construction.

    A tool that solves such an equation for der(x) picks pivots among M's
    entries, and an entry that symmetry makes zero is round-off (1e-18) where M
    is computed from sines and cosines: it divides by it. A matrix bound to
    ``diagonal(...)`` or ``identity(...)`` is structured (its zeros are exact);
    any other is solved for der(x) with its inverse computed once as a
    parameter, ``der(x) = MInv*(...)``.
    """
    for cls in ctx.classes:
        if cls.short or cls.kind in ("function", "package", "record", "type", "connector"):
            continue
        matrices = {c.name: c for _, c in ctx.index.components(cls.name)
                    if c.prefixes & {"parameter", "constant"} and len(c.dims) == 2}
        if not matrices:
            continue
        el = ctx.index.elements(cls.name)
        masked = el.source.masked
        for section, s, e in el.sections:
            if section != "equation":
                continue
            for m in _MATRIX_TIMES_DER.finditer(masked, s, e):
                comp = matrices.get(m.group(1))
                if comp is None or (comp.binding is not None and _STRUCTURED.match(comp.binding)):
                    continue
                yield ctx.finding(cls, m.start(), "matrix-derivative",
                                  f"'{comp.name}*der(...)' in {cls.short_name}: the matrix parameter {comp.name} is "
                                  f"not diagonal by construction, and a tool that solves this equation for der() may "
                                  f"divide by an entry of it that round-off makes 1e-18 instead of 0; write "
                                  f"der(...) = {comp.name}Inv*(...) with the inverse as a final parameter")


# --- outer-in-array ----------------------------------------------------------------------------


def _constructors(masked: str, start: int, end: int) -> Iterable[tuple[int, int]]:
    """(start, end) of the outermost array constructors ``{...}`` in masked[start:end]."""
    i = start
    while True:
        i = masked.find("{", i, end)
        if i < 0:
            return
        close = matching_paren(masked, i)
        yield i, close
        i = close


# 'end for', or the 'for' of a for-equation: one whose 'loop' comes before the next ';' or brace (a
# comprehension's 'for', as in {f(i) for i in 1:n}, has none and opens nothing)
_FOR_TOKENS = re.compile(r"\bend\s+for\b|\bfor\b(?=[^;{}]*\bloop\b)")


def _for_loops(masked: str, start: int, end: int) -> Iterable[tuple[int, int]]:
    """(start, end) of the outermost ``for ... end for`` equations in masked[start:end]."""
    depth, opened = 0, start
    for m in _FOR_TOKENS.finditer(masked, start, end):
        if m.group(0) == "for":
            if depth == 0:
                opened = m.start()
            depth += 1
        elif depth:
            depth -= 1
            if depth == 0:
                yield opened, m.end()


def rule_outer_in_array(ctx: _Context) -> Iterable[Finding]:
    """``{..., world.ground.direction, ...}`` or ``for ... world.ground.x ... end for``: a reference through an
    outer component in an array constructor or a for-equation.

    Rumoca 0.10.2 compiles such a reference inside an array constructor or a
    for-equation with the value of the inner component's default class
    (``cos(0)`` for a redeclared ground's heading; a periodic ground's class
    default position, not the example's, under every roller), while scalar
    equations and bindings get the real value; OpenModelica gets it right, so
    the two tools silently disagree. Take the value into a parameter of the
    class's own first (``final parameter ... = world.ground.direction``).
    """
    for cls in ctx.classes:
        if cls.short or cls.kind in ("function", "package", "record", "type", "connector"):
            continue
        outers = sorted({c.name for _, c in ctx.index.components(cls.name) if "outer" in c.prefixes})
        if not outers:
            continue
        through = re.compile(r"(?<![\w.])(" + "|".join(map(re.escape, outers)) + r")(?:\.\w+)+")
        el = ctx.index.elements(cls.name)
        masked = el.source.masked
        for section, s, e in el.sections:
            if section != "equation":
                continue
            seen: set[int] = set()
            for what, spans in (("a for-equation", _for_loops(masked, s, e)),
                                ("an array constructor of an equation", _constructors(masked, s, e))):
                for start, end in spans:
                    m = through.search(masked, start, end)
                    if m and m.start() not in seen:
                        seen.add(m.start())
                        yield ctx.finding(cls, m.start(), "outer-in-array",
                                          f"'{m.group(0)}' inside {what} in {cls.short_name}: Rumoca 0.10.2 "
                                          f"evaluates it with the inner component's default class (OpenModelica "
                                          f"with the real one); bind it to a final parameter of "
                                          f"{cls.short_name} and use that")


# --- diagrams -----------------------------------------------------------------------------------

# Two text boxes overlap when they share more than this share of the smaller one's area.
TEXT_OVERLAP = 0.05

_TextBox = tuple[str, str, tuple[float, float, float, float]]  # owner, text, (x0, y0, x1, y1)


def _text_box(placed: Placed) -> _TextBox:
    assert isinstance(placed.item, Text)
    (x1, y1), (x2, y2) = placed.item.extent
    (ax, ay), (bx, by) = placed.transform((x1, y1)), placed.transform((x2, y2))
    text = placed.text if placed.text is not None else placed.item.text
    return placed.owner, text, (min(ax, bx), min(ay, by), max(ax, bx), max(ay, by))


def _overlap(a: tuple[float, float, float, float], b: tuple[float, float, float, float]) -> float:
    """The area two boxes share, as a share of the smaller one's (0 for a box without area)."""
    width, height = min(a[2], b[2]) - max(a[0], b[0]), min(a[3], b[3]) - max(a[1], b[1])
    smaller = min((a[2] - a[0]) * (a[3] - a[1]), (b[2] - b[0]) * (b[3] - b[1]))
    return width * height / smaller if width > 0 and height > 0 and smaller > 0 else 0.0


def _overlapping_texts(drawer: Drawer, name: str) -> set[tuple[_TextBox, _TextBox]]:
    """The pairs of overlapping texts in the diagram of *name* (one component's own texts are its icon's affair)."""
    try:
        scene = drawer.diagram(name)
    except (AnnotationError, HarnessError, ValueError):
        return set()  # an annotation that cannot be read: the placement rule and draw say so
    boxes = [_text_box(p) for p in scene.items if isinstance(p.item, Text)]
    boxes = [b for b in boxes if b[1].strip()]
    pairs = set()
    for i, a in enumerate(boxes):
        for b in boxes[i + 1:]:
            if a[0] and a[0].split(".")[0] == b[0].split(".")[0]:
                continue  # one component's icon with its connectors
            if _overlap(a[2], b[2]) > TEXT_OVERLAP:
                pairs.add((a, b) if a <= b else (b, a))
    return pairs


def rule_diagram_text(ctx: _Context) -> Iterable[Finding]:
    drawer = Drawer(ctx.root, ctx.index)
    seen: dict[str, set[tuple[_TextBox, _TextBox]]] = {}

    def overlaps(name: str) -> set[tuple[_TextBox, _TextBox]]:
        if name not in seen:
            seen[name] = _overlapping_texts(drawer, name) if name in drawer.index.classes else set()
        return seen[name]

    for cls in ctx.classes:
        if cls.short or cls.kind not in ("model", "block"):
            continue
        inherited = set().union(*(overlaps(n) for n in ctx.index.ancestry(cls.name) if n != cls.name))
        for a, b in sorted(overlaps(cls.name) - inherited):
            def label(box: _TextBox) -> str:
                return f"'{box[1]}' ({'the diagram' if not box[0] else box[0]})"
            yield ctx.finding(cls, None, "diagram-text",
                              f"in the diagram of {cls.short_name} the texts {label(a)} and {label(b)} overlap: "
                              f"move one of them")


RULES: dict[str, Callable[[_Context], Iterable[Finding]]] = {
    "documentation": rule_documentation,
    "unit": rule_unit,
    "placement": rule_placement,
    "experiment": rule_experiment,
    "package-order": rule_package_order,
    "constrainedby": rule_constrainedby,
    "connector-balance": rule_connector_balance,
    "record-binding": rule_record_binding,
    "event-condition": rule_event_condition,
    "example-signals": rule_example_signals,
    "matrix-derivative": rule_matrix_derivative,
    "outer-in-array": rule_outer_in_array,
    "diagram-text": rule_diagram_text,
}


def lint(root: Path | None = None, rules: Iterable[str] | None = None) -> list[Finding]:
    """Every finding of the chosen rules (all by default) on the library at *root*, sorted by place."""
    ctx = _Context(Path(root or library.LIBRARY_ROOT))
    chosen = list(rules) if rules is not None else list(RULES)
    unknown = [r for r in chosen if r not in RULES]
    if unknown:
        raise HarnessError(f"unknown lint rule(s) {', '.join(unknown)}; the rules are {', '.join(RULES)}")
    found: list[Finding] = list(ctx.unreadable)
    for name in chosen:
        found.extend(RULES[name](ctx))
    return sorted(set(found))


def main(root: Path | None = None, rules: Iterable[str] | None = None) -> int:
    """Print the findings, one per line, and a summary; 1 when there are any, else 0."""
    found = lint(root, rules)
    for f in found:
        print(f)
    files = len({f.path for f in found})
    if found:
        print(f"lint: {len(found)} problem(s) in {files} file(s)")
        return 1
    print("lint: no problems")
    return 0

