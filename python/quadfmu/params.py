"""``NAME=VALUE`` assignments to FMU variables: parsing, name resolution, typed values.

A name is looked up on both FMUs. ``controller.NAME`` / ``plant.NAME`` pick the FMU explicitly; a
name found on both without a prefix is an error that asks for the prefix. The value is converted
by the variable's declared type (Real, Integer, Boolean, String).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping

from .errors import ParameterError
from .fmu import Variable

#: Target keys, in lookup order.
TARGETS: tuple[str, ...] = ("controller", "plant")

_TRUE = frozenset({"1", "true", "yes", "on"})
_FALSE = frozenset({"0", "false", "no", "off"})


@dataclass(frozen=True)
class Assignment:
    """A resolved assignment: which FMU, which variable, the typed value."""

    target: str
    variable: Variable
    value: Any

    @property
    def label(self) -> str:
        """``target.name`` for messages and results files."""
        return f"{self.target}.{self.variable.name}"


def split_assignment(text: str) -> tuple[str, str]:
    """Split ``NAME=VALUE`` at the first ``=`` (ParameterError when malformed)."""
    name, sep, value = text.partition("=")
    name, value = name.strip(), value.strip()
    if not sep or not name or not value:
        raise ParameterError(f"malformed assignment {text!r}; expected NAME=VALUE")
    return name, value


def resolve_name(name: str, tables: Mapping[str, Mapping[str, Variable]]) -> tuple[str, Variable]:
    """Find ``name`` on the FMUs ``tables`` (target -> name -> Variable)."""
    target, sep, rest = name.partition(".")
    if sep and target in tables and rest in tables[target]:
        return target, tables[target][rest]
    found = [(key, tables[key][name]) for key in TARGETS if key in tables and name in tables[key]]
    if len(found) == 1:
        return found[0]
    if len(found) > 1:
        options = " or ".join(f"{key}.{name}" for key, _ in found)
        raise ParameterError(f"variable {name!r} exists on both FMUs; write {options}")
    if sep and target in tables:
        raise ParameterError(f"unknown variable {rest!r} on the {target} FMU")
    raise ParameterError(f"unknown variable {name!r} (neither the controller nor the plant FMU has it)")


def coerce_value(variable: Variable, value: Any) -> Any:
    """Convert ``value`` (string or number) to the variable's declared type."""
    try:
        if variable.type == "Real":
            return float(value)
        if variable.type in ("Integer", "Enumeration"):
            return _to_int(value)
        if variable.type == "Boolean":
            return _to_bool(value)
        if variable.type == "String":
            return str(value)
    except ValueError:
        raise ParameterError(
            f"invalid value {value!r} for {variable.type} variable {variable.name!r}"
        ) from None
    raise ParameterError(f"variable {variable.name!r} has unsupported type {variable.type}")


def _to_int(value: Any) -> int:
    """Strict integer conversion ("3", 3 or 3.0, never 3.5)."""
    if isinstance(value, bool):
        raise ValueError(value)
    if isinstance(value, int):
        return value
    if isinstance(value, float):
        if not value.is_integer():
            raise ValueError(value)
        return int(value)
    return int(str(value).strip(), 0)


def _to_bool(value: Any) -> bool:
    """Boolean from true/false/1/0/yes/no/on/off."""
    if isinstance(value, bool):
        return value
    text = str(value).strip().lower()
    if text in _TRUE:
        return True
    if text in _FALSE:
        return False
    raise ValueError(value)


def resolve(name: str, value: Any, tables: Mapping[str, Mapping[str, Variable]]) -> Assignment:
    """Resolve a (name, value) pair into an :class:`Assignment`."""
    target, variable = resolve_name(name, tables)
    return Assignment(target, variable, coerce_value(variable, value))


def resolve_text(text: str, tables: Mapping[str, Mapping[str, Variable]]) -> Assignment:
    """Resolve a ``NAME=VALUE`` string."""
    return resolve(*split_assignment(text), tables)
