"""Modelica's built-in functions and operators on arrays, for the DAE translator (a mixin of it).

Mathematical functions fold to numbers where their arguments are numbers;
discontinuous ones (``abs``, ``sign``, ``min``, ``max``, ``floor``, ``mod``, ...)
register event indicators outside ``noEvent``; array functions work on the
translator's object arrays.  ``A^n`` of a matrix is a matrix power.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import casadi as ca
import numpy as np

from harness.compiler.values import Value
from harness.compiler.values import fold as _fold
from harness.compiler.values import is_num as _is_num
from harness.compiler.values import map_elements as _map
from harness.compiler.values import modelica_string as _modelica_string
from harness.compiler.values import mx as _mx

_UNARY_MATH: dict[str, Callable[[Any], Any]] = {
    "sin": ca.sin, "cos": ca.cos, "tan": ca.tan, "asin": ca.asin, "acos": ca.acos,
    "atan": ca.atan, "sinh": ca.sinh, "cosh": ca.cosh, "tanh": ca.tanh, "exp": ca.exp,
    "log": ca.log, "log10": ca.log10, "sqrt": ca.sqrt,
}
_INTEGER_PARTS = ("floor", "ceil", "integer", "div", "mod", "rem")


class Builtins:
    """The built-ins of :class:`harness.compiler.dae.Translator`, which supplies what they call back."""

    unsupported: Callable[..., Exception]  # the error naming the model and the construct
    add_crossing: Callable[[Value, Value, str], None]  # registers an event indicator x - y
    eval: Callable[..., Value]  # evaluates an expression node

    def builtin(self, name: str, args: list[Value], no_event: bool, env: dict[str, Any]) -> Value:
        events = not no_event and not env.get("__in_function__")
        if name in _UNARY_MATH:
            return _map(lambda x: _fold(_UNARY_MATH[name], x), args[0])
        if name == "atan2":
            return _map(lambda y, x: _fold(ca.atan2, y, x), args[0], args[1])
        if name in ("no_event", "no_event_"):
            return args[0]
        if name == "smooth":
            return args[1]
        if name == "abs":
            if events:
                _map(lambda x: self.add_crossing(x, 0.0, "abs"), args[0])
            return _map(lambda x: abs(x) if _is_num(x) else ca.fabs(x), args[0])
        if name == "sign":
            if events:
                _map(lambda x: self.add_crossing(x, 0.0, "sign"), args[0])
            return _map(lambda x: float(np.sign(x)) if _is_num(x) else ca.sign(x), args[0])
        if name in _INTEGER_PARTS:
            return self.integer_part(name, args, events)
        if name == "outer_product":
            a, b = (np.asarray(v, dtype=object).reshape(-1) for v in args)
            return np.array([[_fold(lambda p, q: p * q, x, y) for y in b] for x in a], dtype=object)
        if name == "diagonal":
            v = np.asarray(args[0], dtype=object).reshape(-1)
            return np.array([[v[r] if r == c else 0.0 for c in range(len(v))] for r in range(len(v))], dtype=object)
        if name == "linspace":
            x1, x2, n = args
            if not _is_num(n) or int(n) < 2:
                raise self.unsupported(f"linspace(x1, x2, n) with n = {n} (n must be a constant >= 2)")
            k = int(n)
            return np.array([_fold(lambda a, b, j=j: a + (b - a) * j / (k - 1), x1, x2) for j in range(k)],
                            dtype=object)
        if name == "skew":
            x = np.asarray(args[0], dtype=object).reshape(-1)
            return np.array([[0.0, -x[2], x[1]], [x[2], 0.0, -x[0]], [-x[1], x[0], 0.0]], dtype=object)
        if name == "symmetric":
            a = np.asarray(args[0], dtype=object)
            return np.array([[a[min(r, c), max(r, c)] for c in range(a.shape[1])] for r in range(a.shape[0])],
                            dtype=object)
        if name == "ndims":
            return int(np.asarray(args[0], dtype=object).ndim)
        if name in ("integer_of_enumeration", "Integer", "enum_to_integer"):
            return args[0]
        if name in ("min", "max"):
            pick = (ca.fmin if name == "min" else ca.fmax)
            pynum = (min if name == "min" else max)
            if len(args) == 1:
                items = list(np.asarray(args[0], dtype=object).flat)
            else:
                items = args
            result = items[0]
            for it in items[1:]:
                if events:
                    _map(lambda p, q: self.add_crossing(p, q, name), result, it)
                result = _map(lambda p, q: pynum(p, q) if _is_num(p) and _is_num(q) else pick(_mx(p), _mx(q)),
                              result, it)
            return result
        if name == "sum":
            items = list(np.asarray(args[0], dtype=object).flat)
            return sum(items[1:], items[0]) if items else 0.0
        if name == "product":
            items = list(np.asarray(args[0], dtype=object).flat)
            out: Value = 1.0
            for it in items:
                out = _fold(lambda p, q: p * q, out, it)
            return out
        if name == "size":
            arr = np.asarray(args[0], dtype=object)
            return int(arr.shape[int(args[1]) - 1]) if len(args) > 1 else np.array(arr.shape, dtype=object)
        if name == "transpose":
            return np.asarray(args[0], dtype=object).T.copy()
        if name == "cross":
            a, b = args
            return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]],
                            dtype=object)
        if name in ("zeros", "ones", "fill"):
            if name == "fill":
                value, dims = args[0], args[1:]
            else:
                value, dims = (0.0 if name == "zeros" else 1.0), args
            arr = np.empty(tuple(int(d) for d in dims), dtype=object)
            arr.fill(value)
            return arr
        if name == "identity":
            n = int(args[0])
            return np.array([[1.0 if r == c else 0.0 for c in range(n)] for r in range(n)], dtype=object)
        if name in ("vector", "scalar"):
            arr = np.asarray(args[0], dtype=object)
            return arr.reshape(-1).copy() if name == "vector" else arr.flat[0]
        if name in ("string", "String"):
            # Only assert messages use String(); a symbolic value is shown by name.
            v = args[0]
            return _modelica_string(v) if _is_num(v) else v if isinstance(v, str) else f"<{v}>"
        if name.startswith("promoted_cat") or name == "cat":
            return self.concatenate(name, args)
        if name == "homotopy":
            return args[0]
        if name == "der":
            raise self.unsupported("der() of an expression (only der of a variable is supported)")
        raise self.unsupported(f"built-in function '{name}'")

    def integer_part(self, name: str, args: list[Value], events: bool) -> Value:
        """floor, ceil, integer, div, mod, rem: discontinuous, so outside noEvent they are events.

        The event indicator ``sin(pi*u)`` changes sign wherever the quotient
        ``u`` crosses an integer, i.e. wherever the value jumps.
        """
        if name in ("div", "mod", "rem"):
            x, y = args
            u = _map(lambda p, q: _fold(lambda a, b: a / b, p, q), x, y)
        else:
            x, y, u = args[0], None, args[0]
        if events:
            _map(lambda v: None if _is_num(v) else self.add_crossing(ca.sin(np.pi * _mx(v)), 0.0, name), u)

        def part(v: Value) -> Value:
            if _is_num(v):
                f = float(v)
                return float(math.ceil(f) if name == "ceil" else math.trunc(f) if name in ("div", "rem")
                             else math.floor(f))
            if name == "ceil":
                return ca.ceil(v)
            if name in ("div", "rem"):
                return ca.if_else(v >= 0, ca.floor(v), ca.ceil(v))
            return ca.floor(v)

        whole = _map(part, u)
        if name in ("floor", "ceil", "integer", "div"):
            return whole
        return _map(lambda p, q, w: _fold(lambda a, b, c: a - c * b, p, q, w), x, y, whole)

    def concatenate(self, name: str, args: list[Value]) -> Value:
        """``cat(k, a, b, ...)`` and the matrix constructor ``[a, b; c, d]``.

        Rumoca spells them ``promoted_cat<k>``: every operand is promoted to
        at least ``k`` dimensions by trailing singleton dimensions (a vector
        becomes a column, a scalar a 1x1 matrix), then they are joined along
        dimension ``k``.
        """
        if name == "cat":
            dim, operands = int(args[0]), args[1:]
        else:
            dim, operands = int(name[len("promoted_cat"):]), args
        arrays = [np.asarray(a, dtype=object) if isinstance(a, np.ndarray) else np.array(a, dtype=object)
                  for a in operands]
        ndim = max([dim] + [a.ndim for a in arrays])
        arrays = [a.reshape(a.shape + (1,) * (ndim - a.ndim)) for a in arrays]
        try:
            return np.concatenate(arrays, axis=dim - 1)
        except ValueError as error:
            raise self.unsupported(f"concatenation along dimension {dim} of arrays of shapes "
                                   f"{[a.shape for a in arrays]} ({error})") from None

    def matrix_power(self, a: np.ndarray, n: Value) -> Value:
        """``A^n`` of a square matrix: the identity for n = 0, else the n-fold matrix product (not elementwise)."""
        if a.ndim != 2 or a.shape[0] != a.shape[1]:
            raise self.unsupported(f"'^' of an array of shape {a.shape} (only a square matrix has a power; "
                                   "use '.^' for elementwise powers)")
        if isinstance(n, np.ndarray) or not _is_num(n) or float(n) != int(n) or int(n) < 0:
            raise self.unsupported(f"matrix power A^{n} (the exponent must be a constant non-negative Integer)")
        size = a.shape[0]
        result: np.ndarray = np.array([[1.0 if r == c else 0.0 for c in range(size)] for r in range(size)],
                                      dtype=object)
        for _ in range(int(n)):
            result = self.matmul(result, a)
        return result

    def matmul(self, a: np.ndarray, b: np.ndarray) -> Value:
        if a.ndim == 1 and b.ndim == 1:
            terms = [_fold(lambda p, q: p * q, x, y) for x, y in zip(a, b, strict=False)]
            return sum(terms[1:], terms[0]) if terms else 0.0
        out = np.dot(a, b)  # object arrays: uses the elements' * and +
        return out

    def formatted(self, value: Value, body: dict[str, Any], env: dict[str, Any]) -> str:
        """String(v, significantDigits=, minimumLength=, leftJustified=) or String(v, format=) of a constant."""
        def option(key: str) -> Value:
            node = body.get(key)
            return None if node is None else self.eval(node, env, True)

        fmt, digits = option("format"), option("significant_digits")
        if isinstance(fmt, str):
            try:
                text = ("%" + fmt) % float(value)
            except (TypeError, ValueError):
                raise self.unsupported(f"String(x, format = \"{fmt}\") (not a C format of one number)") from None
        elif digits is not None and not isinstance(value, (bool, np.bool_, int, np.integer)):
            text = f"{float(value):.{int(digits)}g}"
        else:
            text = _modelica_string(value)
        width = option("minimum_length")
        if width is not None and len(text) < int(width):
            left = option("left_justified")
            text = text.ljust(int(width)) if left is None or bool(left) else text.rjust(int(width))
        return text
