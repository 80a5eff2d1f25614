"""Values of the DAE translation: numbers, strings, CasADi expressions and object arrays of them.

The translator folds whatever it can to numbers at translation time (structural
parameters, constant conditions) and builds CasADi ``MX`` expressions for the
rest; these helpers apply an operation to either kind, elementwise over arrays.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import casadi as ca
import numpy as np

Value = Any  # float | int | bool | str | ca.MX | np.ndarray (dtype=object) of those


def is_num(v: Value) -> bool:
    return isinstance(v, (int, float, bool, np.integer, np.floating, np.bool_))


def fold(f: Callable[..., Any], *args: Value) -> Value:
    """Apply ``f`` numerically when every argument is a number, else symbolically."""
    if all(is_num(a) for a in args):
        return f(*[float(a) for a in args])
    return f(*[a if not is_num(a) else float(a) for a in args])


def map_elements(f: Callable[..., Any], *args: Value) -> Value:
    """Elementwise application with scalar broadcast over object arrays."""
    if not any(isinstance(a, np.ndarray) for a in args):
        return f(*args)
    shape = np.broadcast_shapes(*[a.shape for a in args if isinstance(a, np.ndarray)])
    spread = [np.broadcast_to(a, shape) if isinstance(a, np.ndarray) else a for a in args]
    out = np.empty(shape, dtype=object)
    for idx in np.ndindex(shape):
        out[idx] = f(*[a[idx] if isinstance(a, np.ndarray) else a for a in spread])
    return out


def mx(v: Value) -> ca.MX:
    if isinstance(v, ca.MX):
        return v
    if isinstance(v, (bool, np.bool_)):
        return ca.MX(1.0 if v else 0.0)
    return ca.MX(float(v))


def if_else(c: Value, a: Value, b: Value) -> Value:
    if is_num(c):
        return a if bool(c) else b
    return map_elements(lambda x, y: ca.if_else(c, mx(x), mx(y)), a, b)


def modelica_string(v: Value) -> str:
    """String(v) of a constant: Booleans as true/false, Integers without a point, Reals with 6 digits."""
    if isinstance(v, (bool, np.bool_)):
        return "true" if v else "false"
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    return f"{float(v):g}"


def logic_and(a: Value, b: Value) -> Value:
    if is_num(a) and is_num(b):
        return bool(a) and bool(b)
    if is_num(a):
        return b if bool(a) else False
    if is_num(b):
        return a if bool(b) else False
    return ca.logic_and(mx(a), mx(b))


def logic_not(a: Value) -> Value:
    return (not bool(a)) if is_num(a) else ca.logic_not(mx(a))


def depends(v: Value) -> bool:
    return isinstance(v, ca.MX) and not v.is_constant()
