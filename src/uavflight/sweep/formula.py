"""Derived keys: simple arithmetic of other spec keys, so that a sweep can hold something fixed.

A formula is Python arithmetic on numbers and spec key paths written as they are in the sweep
file: ``wing.area_m2: "wing.span_m ** 2 / 8.96"`` keeps the aspect ratio while the span varies;
``mass.payload_kg: "50 - mass.fuel_kg"`` keeps the gross mass while fuel trades against payload.
Allowed: ``+ - * / **``, parentheses, numbers, key paths, ``pi`` and the functions
:data:`FUNCTIONS`. Nothing else is evaluated (the formula is parsed, never passed to ``eval``).
"""

from __future__ import annotations

import ast
import math
import operator
from collections.abc import Callable, Mapping

FUNCTIONS: dict[str, Callable[..., float]] = {"sqrt": math.sqrt, "min": min, "max": max, "abs": abs,
                                             "exp": math.exp, "log": math.log}
_BINARY = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul, ast.Div: operator.truediv,
           ast.Pow: operator.pow}
_UNARY = {ast.USub: operator.neg, ast.UAdd: operator.pos}
_NODES = (ast.Expression, ast.BinOp, ast.UnaryOp, ast.Call, ast.Load, ast.Attribute, ast.Name, *_BINARY, *_UNARY)
MAX_LENGTH = 400


class FormulaError(ValueError):
    """A formula that cannot be read or evaluated; the message says why."""


def _path(node: ast.AST) -> str | None:
    """``wing.span_m`` (an attribute chain of names) as its dotted text, else None."""
    parts = []
    while isinstance(node, ast.Attribute):
        parts.append(node.attr)
        node = node.value
    if isinstance(node, ast.Name):
        parts.append(node.id)
        return ".".join(reversed(parts))
    return None


def parse(text: str) -> ast.Expression:
    """The formula's syntax tree, once its every node is allowed."""
    if not isinstance(text, str) or not text.strip():
        raise FormulaError("must be a formula (text) such as \"wing.span_m ** 2 / 8\"")
    if len(text) > MAX_LENGTH:
        raise FormulaError(f"is longer than {MAX_LENGTH} characters")
    try:
        tree = ast.parse(text.strip(), mode="eval")
    except SyntaxError as exc:
        raise FormulaError(f"is not a formula: {exc.msg}") from None
    for node in ast.walk(tree):
        ok = isinstance(node, _NODES) or (
            isinstance(node, ast.Constant) and isinstance(node.value, int | float)
            and not isinstance(node.value, bool))
        if not ok:
            raise FormulaError(f"uses {type(node).__name__}, which a formula cannot "
                               "(numbers, key paths, + - * / **, pi and " + ", ".join(FUNCTIONS) + " only)")
        if isinstance(node, ast.Call) and not (isinstance(node.func, ast.Name) and node.func.id in FUNCTIONS
                                               and not node.keywords):
            raise FormulaError("calls something other than " + ", ".join(FUNCTIONS))
        if isinstance(node, ast.Attribute) and _path(node) is None:
            raise FormulaError("has a '.' that is not part of a key path")
    return tree


def names(tree: ast.Expression) -> set[str]:
    """The key paths a formula reads (outermost attribute chains; function names and pi aside)."""
    out: set[str] = set()
    calls = {id(n.func) for n in ast.walk(tree) if isinstance(n, ast.Call)}

    def visit(node: ast.AST) -> None:
        p = _path(node) if isinstance(node, ast.Attribute | ast.Name) else None
        if p is not None:
            if id(node) not in calls and p != "pi":
                out.add(p)
            return
        for child in ast.iter_child_nodes(node):
            visit(child)
    visit(tree)
    return out


def _real(x: float | complex) -> float:
    """``x`` when it is real: Python's ``(-4) ** 0.5`` is a complex number, which no spec value is,
    and which ``abs`` would make real again."""
    if isinstance(x, complex):
        raise FormulaError(f"gives the complex number {x:g} on the way (a negative number to a fractional power)")
    return x


def evaluate(tree: ast.Expression, values: Mapping[str, float]) -> float:
    """The formula's value with each key path from ``values``."""

    def ev(node: ast.AST) -> float:
        if isinstance(node, ast.Expression):
            return ev(node.body)
        if isinstance(node, ast.Constant):
            return float(node.value)
        if isinstance(node, ast.BinOp):
            return _real(_BINARY[type(node.op)](ev(node.left), ev(node.right)))
        if isinstance(node, ast.UnaryOp):
            return _UNARY[type(node.op)](ev(node.operand))
        if isinstance(node, ast.Call):
            return float(FUNCTIONS[node.func.id](*(ev(a) for a in node.args)))  # type: ignore[attr-defined]
        p = _path(node)
        if p == "pi":
            return math.pi
        if p is None or p not in values:
            raise FormulaError(f"reads {p}, which has no number in the design")
        return float(values[p])

    try:
        x = ev(tree)
    except (ZeroDivisionError, OverflowError, ValueError, TypeError) as exc:
        if isinstance(exc, FormulaError):
            raise
        raise FormulaError(f"cannot be evaluated: {exc}") from None
    if isinstance(x, complex) or not math.isfinite(x):
        raise FormulaError(f"gives {x}, not a finite number")
    return x
