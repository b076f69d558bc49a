"""Typed, frozen configuration objects loaded from YAML and validated on load.

Every config section is a frozen :func:`dataclasses.dataclass` whose fields are declared with
:func:`param`, which records the quantity's unit and its allowed range. :func:`from_mapping`
turns a parsed YAML mapping into such an object and refuses, with a :class:`ConfigError` that
names the file, the key path, the value, the unit and the allowed range:

- a key the section does not know,
- a key that is missing and has no default,
- a value of the wrong type,
- a value outside its range, or not among its allowed choices.

Units are SI inside. A key that takes another unit says so in its name (``speed_kn``,
``heading_deg``); the SI value is then a derived *property* of the section (never a default
computed once). Sections may nest (a field whose type is another config dataclass) and may be
optional (``X | None``).
"""

from __future__ import annotations

import dataclasses
import math
import reprlib
import types
import typing
from collections.abc import Mapping
from pathlib import Path
from typing import Any

__all__ = ["ConfigError", "param", "from_mapping", "to_mapping", "describe_range", "short"]


class ConfigError(ValueError):
    """A configuration value was refused.

    Attributes
    ----------
    file : str or None
        The YAML file the value came from (None for a mapping built in code).
    key : str
        Dotted key path, e.g. ``sea_state.hs``.
    """

    def __init__(self, message: str, *, file: str | Path | None = None, key: str = ""):
        self.file = None if file is None else str(file)
        self.key = key
        if len(message) > MAX_MESSAGE:
            message = message[:MAX_MESSAGE] + f"... ({len(message)} characters)"
        self.message = message
        where = f"{self.file}: " if self.file else ""
        at = f"'{key}': " if key else ""
        super().__init__(f"{where}{at}{message}")


_REPR = reprlib.Repr()
_REPR.maxlevel, _REPR.maxtuple, _REPR.maxlist, _REPR.maxdict, _REPR.maxset = 2, 6, 6, 6, 6
_REPR.maxstring, _REPR.maxother, _REPR.maxlong = 60, 60, 40
MAX_MESSAGE = 2000
"""Longest config error message [characters]; longer ones are cut."""


def short(value: Any) -> str:
    """A bounded ``repr`` of a config value for messages (long strings and lists cut)."""
    return _REPR.repr(value)


def param(
    default: Any = dataclasses.MISSING,
    *,
    unit: str = "-",
    ge: float | None = None,
    gt: float | None = None,
    le: float | None = None,
    lt: float | None = None,
    choices: tuple | None = None,
    doc: str = "",
) -> Any:
    """Declare a config field with its unit, its allowed range and a one-line description.

    Parameters
    ----------
    default
        Default value; omit for a required key.
    unit : str
        Unit of the value as written in the file (``"m"``, ``"s"``, ``"deg"``, ``"kn"``, ``"-"``).
    ge, gt, le, lt : float, optional
        Inclusive (``ge``/``le``) or exclusive (``gt``/``lt``) bounds on a numeric value.
    choices : tuple, optional
        The allowed values of a string (or other enumerated) field.
    doc : str
        What the quantity is.
    """
    meta = {"unit": unit, "ge": ge, "gt": gt, "le": le, "lt": lt, "choices": choices, "doc": doc}
    if default is dataclasses.MISSING:
        return dataclasses.field(metadata=meta)
    if isinstance(default, list | dict):
        raise TypeError("mutable defaults are not allowed; use a tuple")
    return dataclasses.field(default=default, metadata=meta)


def describe_range(meta: Mapping[str, Any]) -> str:
    """Human-readable allowed range of a field from its metadata, e.g. ``0 < x <= 30``."""
    if meta.get("choices"):
        return "one of " + ", ".join(repr(c) for c in meta["choices"])
    lo = hi = ""
    if meta.get("ge") is not None:
        lo = f"{meta['ge']:g} <= "
    elif meta.get("gt") is not None:
        lo = f"{meta['gt']:g} < "
    if meta.get("le") is not None:
        hi = f" <= {meta['le']:g}"
    elif meta.get("lt") is not None:
        hi = f" < {meta['lt']:g}"
    if not lo and not hi:
        return "any finite value"
    return f"{lo}value{hi}"


def _type_name(tp: Any) -> str:
    if isinstance(tp, type):
        return tp.__name__
    return str(tp).replace("typing.", "")


def _check_range(value: float, meta: Mapping[str, Any]) -> bool:
    if meta.get("ge") is not None and not value >= meta["ge"]:
        return False
    if meta.get("gt") is not None and not value > meta["gt"]:
        return False
    if meta.get("le") is not None and not value <= meta["le"]:
        return False
    if meta.get("lt") is not None and not value < meta["lt"]:
        return False
    return True


def _fail_value(value: Any, meta: Mapping[str, Any], key: str, file: Any, what: str) -> None:
    unit = meta.get("unit", "-")
    raise ConfigError(
        f"{what}: got {short(value)} [{unit}]; allowed: {describe_range(meta)} [{unit}]",
        file=file, key=key,
    )


def _convert_union(value: Any, tp: Any, meta: Mapping[str, Any], key: str, file: Any) -> Any:
    args = typing.get_args(tp)
    if value is None:
        if type(None) in args:
            return None
        raise ConfigError(f"a value is required, got null [{meta.get('unit', '-')}]",
                          file=file, key=key)
    errors = []
    for arg in args:
        if arg is type(None):
            continue
        try:
            return _convert(value, arg, meta, key, file)
        except ConfigError as exc:
            errors.append(exc)
    raise errors[0]


def _convert_section(value: Any, tp: type, key: str, file: Any) -> Any:
    if isinstance(value, tp):
        return value
    if isinstance(value, str) and value.endswith((".yaml", ".yml")):
        # composition: a section may name another YAML file instead of holding the mapping
        from physics.config.loader import load_section

        return load_section(tp, value, relative_to=file, key=key)
    if not isinstance(value, Mapping):
        raise ConfigError(f"expected a mapping (section {tp.__name__}), got {short(value)}",
                          file=file, key=key)
    return from_mapping(tp, value, file=file, key=key)


def _convert_tuple(value: Any, tp: Any, meta: Mapping[str, Any], key: str, file: Any) -> tuple:
    args = typing.get_args(tp)
    if not isinstance(value, list | tuple):
        raise ConfigError(f"expected a list, got {short(value)} [{meta.get('unit', '-')}]",
                          file=file, key=key)
    if len(args) == 2 and args[1] is Ellipsis:
        return tuple(_convert(v, args[0], meta, f"{key}[{i}]", file)
                     for i, v in enumerate(value))
    if len(args) != len(value):
        raise ConfigError(f"expected a list of {len(args)} values, got {short(value)}",
                          file=file, key=key)
    return tuple(_convert(v, a, meta, f"{key}[{i}]", file)
                 for i, (v, a) in enumerate(zip(value, args, strict=True)))


def _convert_number(value: Any, tp: type, meta: Mapping[str, Any], key: str, file: Any) -> Any:
    unit = meta.get("unit", "-")
    ok_types = (int | float) if tp is float else int
    if isinstance(value, bool) or not isinstance(value, ok_types):
        what = "a number" if tp is float else "an integer"
        raise ConfigError(
            f"expected {what} [{unit}], got {short(value)} ({type(value).__name__}); "
            f"allowed: {describe_range(meta)}",
            file=file, key=key,
        )
    if isinstance(value, int) and abs(value) >= 2**63:
        _fail_value(value, meta, key, file, "an integer beyond the 64-bit range")
    value = tp(value)
    if not math.isfinite(value):
        _fail_value(value, meta, key, file, "not a finite number")
    if not _check_range(value, meta):
        _fail_value(value, meta, key, file, "out of range")
    return value


def _convert(value: Any, tp: Any, meta: Mapping[str, Any], key: str, file: Any) -> Any:
    """Check ``value`` against the annotated type ``tp`` and the field's metadata."""
    origin = typing.get_origin(tp)
    if origin in (typing.Union, types.UnionType):
        return _convert_union(value, tp, meta, key, file)
    if dataclasses.is_dataclass(tp):
        return _convert_section(value, tp, key, file)
    if origin is tuple:
        return _convert_tuple(value, tp, meta, key, file)
    if tp in (float, int):
        return _convert_number(value, tp, meta, key, file)
    if tp is bool:
        if not isinstance(value, bool):
            raise ConfigError(f"expected true or false, got {short(value)}", file=file, key=key)
        return value
    if tp is str:
        if not isinstance(value, str):
            raise ConfigError(f"expected a string, got {short(value)} ({type(value).__name__})",
                              file=file, key=key)
        if meta.get("choices") and value not in meta["choices"]:
            _fail_value(value, meta, key, file, "not an allowed choice")
        return value
    raise TypeError(f"unsupported config field type {_type_name(tp)} at {key}")


def from_mapping(cls: type, data: Mapping[str, Any], *, file: Any = None, key: str = "") -> Any:
    """Build the frozen config dataclass ``cls`` from a mapping, validating every value.

    Parameters
    ----------
    cls : type
        A dataclass whose fields are declared with :func:`param` (or nested dataclasses).
    data : Mapping
        The parsed YAML section.
    file : str or Path, optional
        File the mapping came from, named in errors.
    key : str
        Key path of this section inside the file, named in errors.

    Raises
    ------
    ConfigError
        For an unknown key, a missing key, a wrong type or an out-of-range value. After the fields
        are checked, the class's optional ``_validate(self)`` hook may raise
        :class:`ValueError` for constraints between fields; it is re-raised as a
        :class:`ConfigError` with the file and key path. The hook may also raise a
        :class:`ConfigError` without a file whose ``key`` is relative to the section (a value
        deeper in it); it is re-raised with the file and the full key path.
    """
    if not isinstance(data, Mapping):
        raise ConfigError(f"expected a mapping, got {short(data)}", file=file, key=key)
    hints = typing.get_type_hints(cls)
    fields = {f.name: f for f in dataclasses.fields(cls) if f.init}
    prefix = f"{key}." if key else ""
    unknown = [k for k in data if k not in fields]
    if unknown:
        raise ConfigError(
            f"unknown key {short(unknown[0])} in section {cls.__name__}; known keys: "
            + ", ".join(sorted(fields)),
            file=file, key=f"{prefix}{unknown[0]}",
        )
    kwargs = {}
    for name, f in fields.items():
        path = f"{prefix}{name}"
        if name not in data:
            if f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING:
                meta = f.metadata
                raise ConfigError(
                    f"missing required key ({meta.get('doc') or name}) "
                    f"[{meta.get('unit', '-')}]; allowed: {describe_range(meta)}",
                    file=file, key=path,
                )
            continue
        kwargs[name] = _convert(data[name], hints[name], f.metadata, path, file)
    obj = cls(**kwargs)
    check = getattr(obj, "_validate", None)
    if check is not None:
        try:
            check()
        except ConfigError as exc:
            if exc.file is not None:
                raise
            raise ConfigError(exc.message, file=file,
                              key=f"{prefix}{exc.key}" if exc.key else key) from None
        except ValueError as exc:
            raise ConfigError(str(exc), file=file, key=key) from None
    return obj


def to_mapping(obj: Any) -> Any:
    """Turn a config object back into plain Python data (for YAML dumps and NetCDF attributes)."""
    if dataclasses.is_dataclass(obj):
        return {f.name: to_mapping(getattr(obj, f.name)) for f in dataclasses.fields(obj)
                if f.init}
    if isinstance(obj, tuple):
        return [to_mapping(v) for v in obj]
    return obj
