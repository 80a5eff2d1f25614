"""Parse the text of a Modelica annotation into Python values.

Annotations are class modifications: ``Placement(transformation(extent={{-10,-10},{10,10}},
rotation=90))``, ``Icon(coordinateSystem(...), graphics={Rectangle(...), Text(...)})``. This
module reads that syntax into :class:`Call` objects (a name, positional and named arguments),
lists (``{...}``), floats, strings, booleans and :class:`Name` (enumeration literals such as
``FillPattern.Solid`` or references to parameters). Arithmetic on literals (``-2*10``) is
evaluated; ``DynamicSelect(static, dynamic)`` is read as its static part.
"""

from __future__ import annotations

import operator
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from harness.errors import HarnessError

__all__ = ["AnnotationError", "Call", "Name", "parse_arguments", "parse_value"]


class AnnotationError(HarnessError):
    """An annotation that cannot be read; the message names the problem and where it is."""


@dataclass(frozen=True)
class Name:
    """A name that is not a literal: an enumeration literal or a reference (``FillPattern.Solid``)."""

    name: str

    @property
    def last(self) -> str:
        """The last part of a dotted name (``Solid`` of ``FillPattern.Solid``)."""
        return self.name.rsplit(".", 1)[-1]

    def __str__(self) -> str:  # the source text, inside a larger expression kept as a Name
        return self.name


@dataclass
class Call:
    """``name(args..., key=value...)``: a record constructor or a modification."""

    name: str
    args: list[Any] = field(default_factory=list)
    kwargs: dict[str, Any] = field(default_factory=dict)

    def get(self, key: str, default: Any = None) -> Any:
        """The named argument *key*, or the first positional :class:`Call` named *key*, or *default*."""
        if key in self.kwargs:
            return self.kwargs[key]
        for a in self.args:
            if isinstance(a, Call) and a.name == key:
                return a
        return default


_TOKEN = re.compile(
    r"\s*(?:(?P<num>(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)"
    r"|(?P<str>\"(?:[^\"\\]|\\.)*\")"
    r"|(?P<name>\.?[A-Za-z_]\w*(?:\.[A-Za-z_]\w*)*|'[^']*')"
    r"|(?P<op><=|>=|==|<>|[(){}\[\],=+\-*/^:;<>]))",
    re.DOTALL,
)
# Modelica's precedence, loosest first: or, and, (not), relations, + -, * /, ^.
_BINARY: dict[str, tuple[int, Callable[[Any, Any], Any]]] = {
    "or": (1, lambda a, b: bool(a) or bool(b)), "and": (2, lambda a, b: bool(a) and bool(b)),
    "<": (4, operator.lt), "<=": (4, operator.le), ">": (4, operator.gt), ">=": (4, operator.ge),
    "==": (4, operator.eq), "<>": (4, operator.ne),
    "+": (5, operator.add), "-": (5, operator.sub), "*": (6, operator.mul), "/": (6, operator.truediv),
    "^": (7, operator.pow),
}
_NOT_OPERAND = 3  # ``not`` applies to a relation: ``not a < b`` is ``not (a < b)``


class _Parser:
    def __init__(self, text: str, where: str) -> None:
        self.text = text
        self.where = where
        self.tokens: list[tuple[str, str, int]] = []
        pos = 0
        while pos < len(text):
            m = _TOKEN.match(text, pos)
            if m is None:
                if text[pos:].strip() == "":
                    break
                self.fail(f"unexpected character {text[pos]!r}", pos)
            kind = m.lastgroup or ""
            self.tokens.append((kind, m.group(kind), m.start(kind)))
            pos = m.end()
        self.i = 0

    def fail(self, problem: str, pos: int | None = None) -> None:
        if pos is None:
            pos = self.tokens[self.i][2] if self.i < len(self.tokens) else len(self.text)
        line = self.text.count("\n", 0, pos)
        extra = f" (line {line + 1} of the annotation)" if line else ""
        raise AnnotationError(f"{self.where}: cannot read annotation: {problem}{extra}")

    def peek(self, value: str | None = None) -> bool:
        if self.i >= len(self.tokens):
            return False
        return value is None or self.tokens[self.i][1] == value

    def take(self, value: str | None = None) -> tuple[str, str, int]:
        if self.i >= len(self.tokens):
            self.fail("unexpected end" + (f", expected {value!r}" if value else ""))
        tok = self.tokens[self.i]
        if value is not None and tok[1] != value:
            self.fail(f"expected {value!r}, found {tok[1]!r}")
        self.i += 1
        return tok

    def arguments(self, closing: str | None) -> tuple[list[Any], dict[str, Any]]:
        args: list[Any] = []
        kwargs: dict[str, Any] = {}
        if closing is not None and self.peek(closing):
            return args, kwargs
        while True:
            while self.peek() and self.tokens[self.i][1] in ("each", "final", "redeclare", "replaceable"):
                self.i += 1
            if (self.i + 1 < len(self.tokens) and self.tokens[self.i][0] == "name"
                    and self.tokens[self.i + 1][1] == "="):
                key = self.take()[1]
                self.take("=")
                kwargs[key] = self.expression()
            else:
                value = self.expression()
                if isinstance(value, Call):
                    kwargs.setdefault(value.name, value)
                args.append(value)
            if self.peek(","):
                self.take(",")
                continue
            break
        return args, kwargs

    def expression(self, min_prec: int = 0) -> Any:
        left = self.unary()
        while self.peek() and self.tokens[self.i][1] in _BINARY:
            op = self.tokens[self.i][1]
            prec, fn = _BINARY[op]
            if prec < min_prec:
                break
            self.i += 1
            right = self.expression(prec + (0 if op == "^" else 1))
            if isinstance(left, (int, float)) and isinstance(right, (int, float)):
                value = fn(left, right)
                left = value if isinstance(value, bool) else float(value)
            else:  # a parameter's name in it (Dialog(enable=not exact)): kept as text, as tools show it
                left = Name(f"({left} {op} {right})")
        return left

    def unary(self) -> Any:
        if self.peek("not"):
            self.take()
            v = self.expression(_NOT_OPERAND + 1)
            return not v if isinstance(v, (bool, int, float)) else Name(f"not {v}")
        # A sign applies to a term: -2^2 is -(2^2), -a*b is -(a*b) (Modelica's precedence).
        if self.peek("-"):
            self.take()
            v = self.expression(_BINARY["*"][0])
            return -v if isinstance(v, (int, float)) else Name(f"-{v}")
        if self.peek("+"):
            self.take()
            return self.expression(_BINARY["*"][0])
        return self.primary()

    def primary(self) -> Any:
        kind, value, pos = self.take()
        if kind == "num":
            return float(value)
        if kind == "str":
            s = value[1:-1]
            s = re.sub(r'\\([\\"\'?abfnrtv])', lambda m: {"n": "\n", "t": "\t"}.get(m.group(1), m.group(1)), s)
            while self.peek("+") and self.i + 1 < len(self.tokens) and self.tokens[self.i + 1][0] == "str":
                self.take("+")
                s += self.primary()
            return s
        if value == "{":
            items: list[Any] = []
            if not self.peek("}"):
                while True:
                    items.append(self.expression())
                    if self.peek(","):
                        self.take(",")
                        continue
                    break
            self.take("}")
            return items
        if value == "(":
            v = self.expression()
            self.take(")")
            return v
        if kind == "name":
            if value in ("true", "false"):
                return value == "true"
            if value == "if":
                return self.conditional()
            if self.peek("("):
                self.take("(")
                args, kwargs = self.arguments(")")
                self.take(")")
                if value == "DynamicSelect" and args:
                    return args[0]
                return Call(value, args, kwargs)
            if self.peek("["):  # a subscripted reference: keep it as a name
                depth = 0
                start = self.i
                while self.i < len(self.tokens):
                    t = self.tokens[self.i][1]
                    depth += t == "["
                    depth -= t == "]"
                    self.i += 1
                    if depth == 0:
                        break
                return Name(value + "".join(t[1] for t in self.tokens[start:self.i]))
            return Name(value)
        self.fail(f"unexpected {value!r}", pos)
        return None

    def conditional(self) -> Any:
        """``if c then a else b``: the else branch (the static default of tools)."""
        depth = 0
        while self.i < len(self.tokens):
            t = self.tokens[self.i][1]
            if t in "({[":
                depth += 1
            elif t in ")}]":
                depth -= 1
            elif t == "else" and depth == 0:
                self.i += 1
                return self.expression()
            self.i += 1
        self.fail("'if' without 'else'")
        return None


def parse_arguments(text: str, where: str = "annotation") -> Call:
    """Parse the inside of ``annotation(...)`` (or of any modification) into a :class:`Call`."""
    p = _Parser(text, where)
    args, kwargs = p.arguments(None)
    if p.i != len(p.tokens):
        p.fail(f"unexpected {p.tokens[p.i][1]!r}")
    return Call("annotation", args, kwargs)


def parse_value(text: str, where: str = "expression") -> Any:
    """Parse one expression (a literal, array, name or call)."""
    p = _Parser(text, where)
    v = p.expression()
    if p.i != len(p.tokens):
        p.fail(f"unexpected {p.tokens[p.i][1]!r}")
    return v
