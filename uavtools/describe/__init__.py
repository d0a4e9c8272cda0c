"""Describe aircraft: typed, validated aircraft descriptions loaded from data files."""

from .expressions import ExpressionError, parse_expression
from .loader import (
    DescriptionError,
    builtin_descriptions,
    builtin_names,
    load_builtin,
    load_description,
    loads_description,
)
from .model import AircraftDescription

__all__ = ["AircraftDescription", "DescriptionError", "ExpressionError", "builtin_descriptions",
           "builtin_names", "load_builtin", "load_description", "loads_description",
           "parse_expression"]
