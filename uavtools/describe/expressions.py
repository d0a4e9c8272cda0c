"""Regressor expressions of the aerodynamic build-up.

A description writes each aerodynamic term as ``value * regressor``, the regressor being a small
arithmetic expression of named flight variables, e.g. ``"alpha"``, ``"(l_aileron + r_aileron)/2"``,
``"abs(elevator)"`` or ``"(CL - CL_minD)^2/(pi*AR*e_oswald)"``. This module parses such text into a
tree that the XML generator translates and that can be evaluated numerically. It knows nothing about
JSBSim.

Grammar: numbers, names, ``+ - * /``, ``^`` (or ``**``) with a constant exponent, unary minus,
parentheses, the functions of :data:`FUNCTIONS` (``abs sign sqrt sin cos deg rad`` of one argument,
``min max`` of two) and table look-ups ``TABLE.OUTPUT(x1, ..., xn)``: output ``OUTPUT`` of the
description's table ``TABLE`` at the given arguments, one per table axis, in the axis units.
Parsing uses Python's :mod:`ast` and accepts nothing else. An expression is at most
:data:`MAX_LENGTH` characters and :data:`MAX_DEPTH` operations deep; every number in it is finite,
an exponent is at most :data:`MAX_EXPONENT` in size, and a constant part that cannot be computed
(``1/0``, ``sqrt(-1)``, ``(-1)^0.5``, an overflow) is refused where it is folded.
"""

from __future__ import annotations

import ast
import math
from dataclasses import dataclass
from typing import Callable, Mapping, Optional, Union

from ..errors import InputError

__all__ = ["Expr", "Number", "Name", "Unary", "Binary", "Call", "Lookup", "parse_expression",
           "ExpressionError", "FUNCTIONS", "names_in", "lookups_in", "substitute", "evaluate", "to_text",
           "MAX_LENGTH", "MAX_DEPTH", "MAX_EXPONENT"]

#: function name -> number of arguments
FUNCTIONS = {"abs": 1, "sign": 1, "sqrt": 1, "sin": 1, "cos": 1, "deg": 1, "rad": 1, "min": 2,
             "max": 2}
_BINARY = {ast.Add: "+", ast.Sub: "-", ast.Mult: "*", ast.Div: "/", ast.Pow: "^"}
#: longest expression text (characters)
MAX_LENGTH = 1000
#: deepest nesting of operations, calls and look-ups
MAX_DEPTH = 40
#: largest |exponent| of ``^``
MAX_EXPONENT = 16.0


class ExpressionError(InputError):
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
    arguments: tuple["Expr", ...]


@dataclass(frozen=True)
class Lookup:
    """Output ``output`` of table ``table`` at ``arguments`` (one per table axis, in its unit)."""

    table: str
    output: str
    arguments: tuple["Expr", ...]


Expr = Union[Number, Name, Unary, Binary, Call, Lookup]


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

    Examples
    --------
    >>> from uavtools.describe import parse_expression
    >>> from uavtools.describe.expressions import evaluate
    >>> expr = parse_expression("(r_aileron - l_aileron)/2")
    >>> evaluate(expr, {"r_aileron": 0.1, "l_aileron": -0.1})
    0.1
    >>> parse_expression("__import__('os')")
    Traceback (most recent call last):
        ...
    uavtools.describe.expressions.ExpressionError: in "__import__('os')": "'os'" is not allowed; ...
    """
    if not isinstance(text, str) or not text.strip():
        raise ExpressionError("an expression must be a non-empty string")
    if len(text) > MAX_LENGTH:
        raise ExpressionError(f"{len(text)} characters long; an expression has at most {MAX_LENGTH} "
                              "(split it into auxiliary quantities)")
    try:
        tree = ast.parse(text.replace("^", "**"), mode="eval")
    except SyntaxError as exc:
        raise ExpressionError(f"cannot parse {_short(text)}: {exc.msg}") from None
    except (RecursionError, MemoryError, ValueError):
        raise ExpressionError(f"cannot parse {_short(text)}: nested too deeply") from None
    return _convert(tree.body, text, 0)


def _short(text: str) -> str:
    return repr(text) if len(text) <= 60 else repr(text[:57] + "...")


def _convert(node: ast.AST, text: str, depth: int) -> Expr:
    if depth > MAX_DEPTH:
        raise ExpressionError(f"in {_short(text)}: nested more than {MAX_DEPTH} operations deep "
                              "(split it into auxiliary quantities)")
    depth += 1
    if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)) \
            and not isinstance(node.value, bool):
        try:
            value = float(node.value)
        except OverflowError:
            value = math.inf
        if not math.isfinite(value):
            raise ExpressionError(f"in {_short(text)}: the number {ast.unparse(node)[:20]} is not "
                                  "a finite double")
        return Number(value)
    if isinstance(node, ast.Name):
        return Name(node.id)
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
        operand = _convert(node.operand, text, depth)
        return Unary(operand) if isinstance(node.op, ast.USub) else operand
    if isinstance(node, ast.BinOp) and type(node.op) in _BINARY:
        op = _BINARY[type(node.op)]
        left, right = _convert(node.left, text, depth), _convert(node.right, text, depth)
        if op == "^":
            exponent = right.value if isinstance(right, Number) else (
                -right.operand.value if isinstance(right, Unary) and isinstance(right.operand, Number)
                else None)
            if exponent is None:
                raise ExpressionError(f"in {_short(text)}: the exponent must be a number")
            if abs(exponent) > MAX_EXPONENT:
                raise ExpressionError(f"in {_short(text)}: exponent {exponent:g} is beyond "
                                      f"+-{MAX_EXPONENT:g}")
            right = Number(exponent)
        return Binary(op, left, right)
    if isinstance(node, ast.Call) and not node.keywords and not any(
            isinstance(a, ast.Starred) for a in node.args):
        arguments = tuple(_convert(a, text, depth) for a in node.args)
        if isinstance(node.func, ast.Name) and node.func.id in FUNCTIONS:
            if len(arguments) != FUNCTIONS[node.func.id]:
                raise ExpressionError(
                    f"in {_short(text)}: {node.func.id}() takes {FUNCTIONS[node.func.id]} argument(s), "
                    f"got {len(arguments)}")
            return Call(node.func.id, arguments)
        if isinstance(node.func, ast.Attribute) and isinstance(node.func.value, ast.Name) \
                and arguments:
            return Lookup(node.func.value.id, node.func.attr, arguments)
    raise ExpressionError(
        f"in {_short(text)}: {ast.unparse(node)[:40]!r} is not allowed; use numbers, names, + - * / ^, "
        f"parentheses, the functions {', '.join(f'{k}()' for k in FUNCTIONS)} and table "
        "look-ups TABLE.OUTPUT(arguments)")


def names_in(expr: Expr) -> set[str]:
    """Return the set of names an expression uses."""
    if isinstance(expr, Name):
        return {expr.name}
    if isinstance(expr, Unary):
        return names_in(expr.operand)
    if isinstance(expr, Binary):
        return names_in(expr.left) | names_in(expr.right)
    if isinstance(expr, (Call, Lookup)):
        return set().union(*(names_in(a) for a in expr.arguments))
    return set()


def lookups_in(expr: Expr) -> list[Lookup]:
    """Every table look-up in an expression, outermost first, in reading order."""
    if isinstance(expr, Unary):
        return lookups_in(expr.operand)
    if isinstance(expr, Binary):
        return lookups_in(expr.left) + lookups_in(expr.right)
    if isinstance(expr, (Call, Lookup)):
        inner = [x for a in expr.arguments for x in lookups_in(a)]
        return ([expr] if isinstance(expr, Lookup) else []) + inner
    return []


def substitute(expr: Expr, constants: Mapping[str, float]) -> Expr:
    """Replace the names found in ``constants`` by numbers and fold constant sub-trees.

    Raises
    ------
    ExpressionError
        If a constant sub-tree has no finite real value (``1/0``, ``sqrt(-1)``, an overflow).
    """
    if isinstance(expr, Name):
        return Number(float(constants[expr.name])) if expr.name in constants else expr
    if isinstance(expr, Unary):
        operand = substitute(expr.operand, constants)
        return Number(-operand.value) if isinstance(operand, Number) else Unary(operand)
    if isinstance(expr, Binary):
        left, right = substitute(expr.left, constants), substitute(expr.right, constants)
        if isinstance(left, Number) and isinstance(right, Number):
            return _fold(Binary(expr.op, left, right))
        return Binary(expr.op, left, right)
    if isinstance(expr, Call):
        arguments = tuple(substitute(a, constants) for a in expr.arguments)
        if all(isinstance(a, Number) for a in arguments):
            return _fold(Call(expr.function, arguments))
        return Call(expr.function, arguments)
    if isinstance(expr, Lookup):
        return Lookup(expr.table, expr.output, tuple(substitute(a, constants) for a in expr.arguments))
    return expr


def _fold(expr: Expr) -> Number:
    """The number of a constant expression; an error if it has no finite real value."""
    try:
        value = evaluate(expr, {})
    except (ZeroDivisionError, OverflowError, ValueError):
        value = None
    if not isinstance(value, float) or not math.isfinite(value):
        raise ExpressionError(f"{to_text(expr)[:60]} has no finite real value")
    return Number(value)


def evaluate(expr: Expr, variables: Mapping[str, float],
             tables: Optional[Mapping[str, Callable[..., float]]] = None) -> float:
    """Evaluate an expression.

    Parameters
    ----------
    expr : Expr
        The expression.
    variables : mapping
        Value of every name the expression uses.
    tables : mapping, optional
        ``tables[name](output, *arguments)`` evaluates a table look-up.

    Returns
    -------
    float
    """
    if isinstance(expr, Number):
        return expr.value
    if isinstance(expr, Name):
        return float(variables[expr.name])
    if isinstance(expr, Unary):
        return -evaluate(expr.operand, variables, tables)
    if isinstance(expr, Binary):
        a, b = evaluate(expr.left, variables, tables), evaluate(expr.right, variables, tables)
        if expr.op == "+":
            return a + b
        if expr.op == "-":
            return a - b
        if expr.op == "*":
            return a * b
        if expr.op == "/":
            return a / b
        return a ** b
    args = [evaluate(a, variables, tables) for a in expr.arguments]
    if isinstance(expr, Lookup):
        if tables is None or expr.table not in tables:
            raise KeyError(f"no table {expr.table!r} to evaluate {expr.table}.{expr.output}()")
        return float(tables[expr.table](expr.output, *args))
    x = args[0]
    if expr.function == "abs":
        return abs(x)
    if expr.function == "sign":
        return math.copysign(1.0, x) if x != 0 else 0.0
    if expr.function == "deg":
        return math.degrees(x)
    if expr.function == "rad":
        return math.radians(x)
    if expr.function == "min":
        return min(args)
    if expr.function == "max":
        return max(args)
    return getattr(math, expr.function)(x)


def to_text(expr: Expr) -> str:
    """Readable text of an expression (fully parenthesised)."""
    if isinstance(expr, Number):
        return repr(expr.value) if expr.value != int(expr.value) else str(int(expr.value))
    if isinstance(expr, Name):
        return expr.name
    if isinstance(expr, Unary):
        return f"-{to_text(expr.operand)}"
    if isinstance(expr, Binary):
        return f"({to_text(expr.left)} {expr.op} {to_text(expr.right)})"
    head = expr.function if isinstance(expr, Call) else f"{expr.table}.{expr.output}"
    return f"{head}({', '.join(to_text(a) for a in expr.arguments)})"
