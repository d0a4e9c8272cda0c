"""Regressor expressions of the aerodynamic build-up.

A description writes each aerodynamic term as ``value * regressor``, the regressor being a small
arithmetic expression of named flight variables, e.g. ``"alpha"``, ``"(l_aileron + r_aileron)/2"``,
``"abs(elevator)"`` or ``"(CL - CL_minD)^2/(pi*AR*e_oswald)"``. This module parses such text into a
tree that the XML generator translates and that can be evaluated numerically. It knows nothing about
JSBSim.

Grammar: numbers, names, ``+ - * /``, ``^`` (or ``**``) with a constant exponent, unary minus,
parentheses and the functions ``abs``, ``sign``, ``sqrt``, ``sin``, ``cos``. Parsing uses Python's
:mod:`ast` and accepts nothing else (no attribute access, no calls to other functions).
"""

from __future__ import annotations

import ast
import math
from dataclasses import dataclass
from typing import Mapping, Union

__all__ = ["Expr", "Number", "Name", "Unary", "Binary", "Call", "parse_expression",
           "ExpressionError", "FUNCTIONS"]

FUNCTIONS = ("abs", "sign", "sqrt", "sin", "cos")
_BINARY = {ast.Add: "+", ast.Sub: "-", ast.Mult: "*", ast.Div: "/", ast.Pow: "^"}


class ExpressionError(ValueError):
    """Raised for text that is not a valid regressor expression."""


@dataclass(frozen=True)
class Number:
    value: float


@dataclass(frozen=True)
class Name:
    name: str


@dataclass(frozen=True)
class Unary:
    operand: "Expr"  # negation is the only unary operator kept


@dataclass(frozen=True)
class Binary:
    op: str  # one of + - * / ^
    left: "Expr"
    right: "Expr"


@dataclass(frozen=True)
class Call:
    function: str
    argument: "Expr"


Expr = Union[Number, Name, Unary, Binary, Call]


def parse_expression(text: str) -> Expr:
    """Parse a regressor expression.

    Parameters
    ----------
    text : str
        The expression, e.g. ``"(r_aileron - l_aileron)/2"``.

    Returns
    -------
    Expr
        The expression tree.

    Raises
    ------
    ExpressionError
        If the text uses anything outside the grammar of this module.
    """
    if not isinstance(text, str) or not text.strip():
        raise ExpressionError("an expression must be a non-empty string")
    try:
        tree = ast.parse(text.replace("^", "**"), mode="eval")
    except SyntaxError as exc:
        raise ExpressionError(f"cannot parse {text!r}: {exc.msg}") from None
    return _convert(tree.body, text)


def _convert(node: ast.AST, text: str) -> Expr:
    if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)) \
            and not isinstance(node.value, bool):
        return Number(float(node.value))
    if isinstance(node, ast.Name):
        return Name(node.id)
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
        operand = _convert(node.operand, text)
        return Unary(operand) if isinstance(node.op, ast.USub) else operand
    if isinstance(node, ast.BinOp) and type(node.op) in _BINARY:
        op = _BINARY[type(node.op)]
        left, right = _convert(node.left, text), _convert(node.right, text)
        if op == "^" and not isinstance(right, Number):
            raise ExpressionError(f"in {text!r}: the exponent must be a number")
        return Binary(op, left, right)
    if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) \
            and node.func.id in FUNCTIONS and len(node.args) == 1 and not node.keywords:
        return Call(node.func.id, _convert(node.args[0], text))
    raise ExpressionError(
        f"in {text!r}: {ast.unparse(node)!r} is not allowed; use numbers, names, + - * / ^, "
        f"parentheses and the functions {', '.join(FUNCTIONS)}")


def names_in(expr: Expr) -> set[str]:
    """Return the set of names an expression uses."""
    if isinstance(expr, Name):
        return {expr.name}
    if isinstance(expr, Unary):
        return names_in(expr.operand)
    if isinstance(expr, Binary):
        return names_in(expr.left) | names_in(expr.right)
    if isinstance(expr, Call):
        return names_in(expr.argument)
    return set()


def substitute(expr: Expr, constants: Mapping[str, float]) -> Expr:
    """Replace the names found in ``constants`` by numbers and fold constant sub-trees."""
    if isinstance(expr, Name):
        return Number(float(constants[expr.name])) if expr.name in constants else expr
    if isinstance(expr, Unary):
        operand = substitute(expr.operand, constants)
        return Number(-operand.value) if isinstance(operand, Number) else Unary(operand)
    if isinstance(expr, Binary):
        left, right = substitute(expr.left, constants), substitute(expr.right, constants)
        if isinstance(left, Number) and isinstance(right, Number):
            return Number(evaluate(Binary(expr.op, left, right), {}))
        return Binary(expr.op, left, right)
    if isinstance(expr, Call):
        argument = substitute(expr.argument, constants)
        if isinstance(argument, Number):
            return Number(evaluate(Call(expr.function, argument), {}))
        return Call(expr.function, argument)
    return expr


def evaluate(expr: Expr, variables: Mapping[str, float]) -> float:
    """Evaluate an expression with the given variable values."""
    if isinstance(expr, Number):
        return expr.value
    if isinstance(expr, Name):
        return float(variables[expr.name])
    if isinstance(expr, Unary):
        return -evaluate(expr.operand, variables)
    if isinstance(expr, Binary):
        a, b = evaluate(expr.left, variables), evaluate(expr.right, variables)
        if expr.op == "+":
            return a + b
        if expr.op == "-":
            return a - b
        if expr.op == "*":
            return a * b
        if expr.op == "/":
            return a / b
        return a ** b
    x = evaluate(expr.argument, variables)
    if expr.function == "abs":
        return abs(x)
    if expr.function == "sign":
        return math.copysign(1.0, x) if x != 0 else 0.0
    return getattr(math, expr.function)(x)
