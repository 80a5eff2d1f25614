"""The declarations of a translated model: its variables, their attributes (start, nominal, fixed), the
parameters' values as the translation folds them, the discrete variables' memory.

A part of :class:`harness.compiler.dae.Translator`, which holds the node pool and the flat model
these methods fill.
"""

from __future__ import annotations

import math
from typing import Any

import casadi as ca
import numpy as np

from harness.compiler.flat import Discrete, Scalar
from harness.compiler.values import Value
from harness.compiler.values import is_num as _is_num
from harness.compiler.values import mx as _mx
from harness.errors import CompileError

# FMI types of top-level inputs (enumerations as their ordinals)
_INPUT_TYPES = {"real": "Real", "integer": "Integer", "enumeration": "Integer", "boolean": "Boolean"}


def _element(value: Any, idx: tuple, shape: tuple) -> Any:
    """Element ``idx`` of an attribute's value for an array variable of ``shape`` (a scalar is every element's)."""
    if isinstance(value, np.ndarray):
        return value[idx] if value.shape == shape else value.flat[0]
    return value


class Declarations:
    """The declarations part of the Translator (its state lives in the Translator)."""

    def build_discrete_variable(self, i: int, var: dict[str, Any]) -> None:
        """Symbols of a discrete variable's elements: the value held between events and pre()."""
        kind = self.scalar_type(var)
        if kind == "string":
            self.string_vars.add(i)
            return
        if kind not in ("real", "integer", "boolean", "enumeration"):
            raise self.unsupported(f"discrete variable {var['name']} of type {kind}", [var["name"]],
                                   where=self.declared_at(var))
        shape = self.shape(var)
        attrs = var["attributes"]
        elems = np.empty(shape, dtype=object) if shape else None
        pres = np.empty(shape, dtype=object) if shape else None
        for idx, ename in self.element_names(var["name"], shape):
            d = Discrete(ename, kind, ca.MX.sym(ename), ca.MX.sym(f"pre({ename})"),
                         description=attrs.get("description"),
                         unit=attrs.get("unit") if isinstance(attrs.get("unit"), str) else None,
                         origin=self.declared_at(var))
            self.flat.discrete[ename] = d
            if elems is not None and pres is not None:
                elems[idx], pres[idx] = d.symbol, d.pre
            else:
                self.var_values[i], self.pre_values[i] = d.symbol, d.pre
        if elems is not None:
            self.var_values[i], self.pre_values[i] = elems, pres

    def _modifier_copies(self) -> dict[int, int]:
        """Parameters whose binding Rumoca copied from an enclosing component's modifier: {copy: original}.

        With ``Mid mid(a=5)`` and ``Inner inA(a=a)`` inside ``Mid``, Rumoca binds
        ``mid.inA.a`` to the literal ``5`` of the modifier instead of to
        ``mid.a``, so that a change of ``mid.a`` in the FMU would not reach
        ``mid.inA.a`` (Rumoca 0.10.2).  Such copies are recognised by their
        binding's source span, which is the modifier's: a parameter is a copy of
        another when both bindings stand at the same place in the source and
        the other parameter belongs to a component that contains it. The
        translator then binds the copy to the original, as the source says.
        """
        provenance = self.s["expressions"].get("provenance", [])
        by_span: dict[tuple[Any, ...], list[int]] = {}
        for i, var in enumerate(self.variables):
            node = var["attributes"].get("binding")
            if var["role"] != "parameter" or node is None or node >= len(provenance):
                continue
            span = (provenance[node] or {}).get("span")
            if span:
                by_span.setdefault((span.get("source"), span.get("start"), span.get("end")), []).append(i)
        copies: dict[int, int] = {}
        for group in by_span.values():
            if len(group) < 2:
                continue
            for q in group:
                name = self.variables[q]["name"]
                # the innermost strictly enclosing component's parameter with the same binding (the fields
                # of one record bound whole, ``inv(geometry=platform.geometry)``, share a span: no copies)
                inner = self._component_of(name)
                owners = [p for p in group if p != q and len(self._component_of(self.variables[p]["name"])) < len(inner)
                          and inner.startswith(self._component_of(self.variables[p]["name"]))]
                if owners:
                    copies[q] = max(owners, key=lambda p: len(self._component_of(self.variables[p]["name"])))
        return copies

    @staticmethod
    def _component_of(name: str) -> str:
        """The component path a variable belongs to, with its trailing dot ('' at the top level)."""
        head, dot, _ = name.rpartition(".")
        return head + dot

    def build_variables(self) -> None:
        # Parameters first (in declaration order, resolving bindings lazily), then the rest.
        self.param_state: dict[int, str] = {}
        for i, var in enumerate(self.variables):
            role = var["role"]
            if role in ("parameter", "constant"):
                continue
            if role in ("discrete_real", "discrete_value"):
                self.build_discrete_variable(i, var)
                continue
            if role not in ("state", "algebraic", "output", "input"):
                raise self.unsupported(f"variable role '{role}' of {var['name']} (clocked variables "
                                       "are not exported)", [var["name"]], where=self.declared_at(var))
            # a top-level input is a symbol the equations read like a parameter, set by the importer
            if self.scalar_type(var) != "real" and not (role == "input" and self.scalar_type(var) in _INPUT_TYPES):
                raise self.unsupported(f"non-Real {role} variable {var['name']}", [var["name"]],
                                       where=self.declared_at(var))
            shape = self.shape(var)
            attrs = var["attributes"]
            elems = np.empty(shape, dtype=object) if shape else None
            for idx, ename in self.element_names(var["name"], shape):
                sym = ca.MX.sym(ename)
                scalar = Scalar(ename, role if role in ("state", "input") else "algebraic", sym,
                                type=_INPUT_TYPES.get(self.scalar_type(var), "Real"),
                                unit=attrs.get("unit") if isinstance(attrs.get("unit"), str) else None,
                                description=attrs.get("description"),
                                is_output=attrs.get("causality") == "output",  # top level only (not role)
                                fixed=bool(attrs.get("fixed")) and all(bool(f) for f in attrs["fixed"]),
                                state_select=str(attrs.get("state_select") or "Default"))
                if role != "state" and scalar.state_select == "Always":
                    raise CompileError(model=self.model, compiler="harness", diagnostics=(
                        f"{ename} is declared stateSelect = StateSelect.always, but nothing differentiates it, so it "
                        f"cannot be a state (Modelica 3.4, section 4.8.7.1; {self.declared_at(var)})"))
                self.flat.scalars[ename] = scalar
                if role == "state":
                    self.flat.derivatives[ename] = ca.MX.sym(f"der({ename})")
                if elems is not None:
                    elems[idx] = sym
                else:
                    self.var_values[i] = sym
            if elems is not None:
                self.var_values[i] = elems
        for i, var in enumerate(self.variables):
            if var["role"] in ("parameter", "constant"):
                self.parameter_value(i)
        self._building_parameters = False
        # Start values may depend on parameters: keep the expression, default numerically.
        for i, var in enumerate(self.variables):
            if var["role"] in ("parameter", "constant") or i in self.string_vars:
                continue
            start_node = var["attributes"].get("start")
            if var["role"] == "input" and var["attributes"].get("binding") is not None:
                start_node = var["attributes"]["binding"]  # a top-level input's binding: its value until set
            if start_node is None:
                continue
            value = self.eval(start_node, {})
            shape = self.shape(var)
            for idx, ename in self.element_names(var["name"], shape):
                self.set_start(self.flat.scalars.get(ename) or self.flat.discrete[ename], _element(value, idx, shape))
        self.nominal_values()
        self.initial_discrete_values()

    def nominal_values(self) -> None:
        """The ``nominal`` attributes of the Real unknowns, as numbers at the parameters' defaults.

        A solver scales a state's absolute tolerance with it (FMI: the relative
        tolerance times the nominal); a non-positive or non-finite value keeps 1.
        """
        for var in self.variables:
            node = var["attributes"].get("nominal")
            if node is None or var["role"] in ("parameter", "constant"):
                continue
            value = self.eval(node, {})
            shape = self.shape(var)
            for idx, ename in self.element_names(var["name"], shape):
                scalar = self.flat.scalars.get(ename)
                if scalar is None:
                    continue
                v = abs(self.at_defaults(_element(value, idx, shape)))
                if v > 0 and math.isfinite(v):
                    scalar.nominal = v

    def initial_discrete_values(self) -> None:
        """``initial equation d = <expr>`` of a discrete variable: its value at the start (expr of parameters)."""
        for entry in self.s.get("initial_discrete_values", []):
            var = self.variables[entry["target"]]
            where = self.position((entry.get("provenance") or {}).get("span")) or self.declared_at(var)
            value = self.eval(entry["value"], {})
            shape = self.shape(var)
            params = {s.name for s in self.flat.of_role("parameter", "dependent")}
            for idx, ename in self.element_names(var["name"], shape):
                v = value[idx] if isinstance(value, np.ndarray) and value.shape == shape else value
                if isinstance(v, ca.MX) and any(str(x) not in params for x in ca.symvar(v)):
                    raise self.unsupported(f"an initial equation for {ename} in terms of the model's variables "
                                           "(only parameters are exported)", [ename], where=where)
                if ename not in self.flat.discrete:
                    raise self.unsupported(f"an initial value for {ename}", [ename], where=where)
                self.set_start(self.flat.discrete[ename], v)
        if self.s.get("initial_parameter_values"):
            raise self.unsupported("parameters computed by initial equations (fixed = false)")

    def set_start(self, scalar: Scalar | Discrete, v: Value) -> None:
        if not _is_num(v):
            scalar.start_expr = _mx(v)
        scalar.start = self.at_defaults(v)

    def at_defaults(self, v: Value) -> float:
        """A value as a number: an expression of the parameters evaluated at their defaults."""
        if _is_num(v):
            return float(v)
        expr = _mx(v)
        params = [s.symbol for s in self.flat.of_role("parameter")]
        values = [s.start for s in self.flat.of_role("parameter")]
        return float(ca.evalf(ca.substitute(expr, ca.vertcat(*params), ca.DM(values)))) if params \
            else float(ca.evalf(expr))

    def parameter_value(self, i: int) -> Value:
        if i in self.var_values:
            return self.var_values[i]
        if self.param_state.get(i) == "busy":
            name = self.variables[i]["name"]
            raise self.unsupported(f"cyclic parameter binding of {name}", [name])
        self.param_state[i] = "busy"
        var = self.variables[i]
        attrs = var["attributes"]
        shape = self.shape(var)
        node = attrs.get("binding")
        if node is None:
            node = attrs.get("start")
        value: Value
        if var["name"] in self.overrides and not shape:
            # A modifier of the model replaces the parameter's binding (Rumoca's recompile
            # applies the structural ones only and keeps the binding of the others).
            override = self.overrides[var["name"]]
            value = float(override) if self.scalar_type(var) == "real" else int(override)
        elif i in self.copied_from and self.shape(self.variables[self.copied_from[i]]) == shape:
            value = self.parameter_value(self.copied_from[i])  # see _modifier_copies
        else:
            value = self.eval(node, {}) if node is not None else 0.0
        real = self.scalar_type(var) == "real"
        # Integer/Boolean parameters and constants fix the structure and are folded
        # to numbers; a Real parameter Rumoca calls non-tunable (final, or bound to
        # an expression) is folded when it is a number and kept as an expression
        # of the tunable parameters otherwise.
        structural = bool(attrs.get("evaluable")) and _is_num(value) or not real or var["role"] == "constant"
        result: Value
        if shape:
            arr = value if isinstance(value, np.ndarray) else np.full(shape, value, dtype=object)
            if arr.shape != shape:
                arr = np.broadcast_to(arr, shape).copy()
            result = np.empty(shape, dtype=object)
            for idx, ename in self.element_names(var["name"], shape):
                result[idx] = self._parameter_scalar(ename, arr[idx], structural, attrs, var["role"] == "constant")
        else:
            result = self._parameter_scalar(var["name"], value, structural, attrs, var["role"] == "constant")
        self.var_values[i] = result
        self.param_state[i] = "done"
        return result

    def numeric_value(self, value: Value, name: str) -> Value:
        """``value``, an expression of parameters, at the parameters' values (unchanged if it is more)."""
        if not isinstance(value, ca.MX):
            return value
        params = self.flat.of_role("parameter", "dependent")
        by_name = {s.name: s for s in params}
        if any(str(v) not in by_name for v in ca.symvar(value)):
            return value
        expr = value
        for _ in range(len(params) + 1):  # dependent parameters: resolve their bindings first
            deps = [v for v in ca.symvar(expr) if by_name[str(v)].role == "dependent"]
            if not deps:
                break
            expr = ca.substitute([expr], deps, [by_name[str(v)].start_expr for v in deps])[0]
        syms = ca.symvar(expr)
        if syms:
            expr = ca.substitute([expr], syms, [ca.MX(by_name[str(v)].start) for v in syms])[0]
        return float(ca.evalf(expr))

    def _parameter_scalar(self, name: str, value: Value, structural: bool, attrs: dict[str, Any],
                          constant: bool = False) -> Value:
        desc = attrs.get("description")
        unit = attrs.get("unit") if isinstance(attrs.get("unit"), str) else None
        if isinstance(value, str):
            return value
        if structural and not _is_num(value) and constant:
            # A constant bound to a parameter (a record constant whose field is a parameter):
            # a constant is fixed at translation, so it takes the parameter's value there.
            value = self.numeric_value(value, name)
        if structural:
            if not _is_num(value):
                raise self.unsupported(f"structural parameter {name} whose value depends on tunable parameters", [name])
            self.flat.scalars[name] = Scalar(name, "constant", None, start=float(value), unit=unit, description=desc)
            return value
        if _is_num(value):
            sym = ca.MX.sym(name)
            self.flat.scalars[name] = Scalar(name, "parameter", sym, start=float(value), unit=unit, description=desc)
            return sym
        # A binding in terms of other parameters: keep it an expression so that a
        # change of the independent parameter propagates, as Modelica requires.
        sym = ca.MX.sym(name)
        dep = Scalar(name, "dependent", sym, unit=unit, description=desc)
        dep.start_expr = _mx(value)
        self.flat.scalars[name] = dep
        return _mx(value)
