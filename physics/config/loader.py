"""Reading config files: YAML parsing, where the shipped configs live, and composition.

A section of a config may hold either the mapping itself or the name of another YAML file
(``ship: ships/ropax.yaml``). A relative name is looked up next to the file that names it, then
in the configs root (:func:`config_root`): the top-level ``configs/`` folder of a checkout, or
the copy installed inside the distribution as ``physics._configs``. An included file must lie
inside the configs root, the including file's folder (or below it) or a folder listed in the
environment variable ``SHIPSIM_CONFIG_PATH`` (``os.pathsep``-separated): a config cannot pull
in arbitrary files by an absolute path or ``../``. The top-level file given by the user may be
anywhere.

The YAML is read with YAML 1.2 meanings where PyYAML's YAML 1.1 would silently differ, and
refused where a value is ambiguous: ``1e6`` is a float; octal (``012``) and sexagesimal
(``1:30``) numbers and the booleans ``yes``/``no``/``on``/``off`` are refused (write ``12``,
``90``, ``true``/``false``); a duplicate key is refused; a file larger than
:data:`MAX_FILE_BYTES` or whose aliases expand to more than :data:`MAX_NODES` nodes is refused.
"""

from __future__ import annotations

import importlib.resources
import os
import re
from pathlib import Path
from typing import Any

import yaml
from yaml.constructor import ConstructorError

from physics.config.base import ConfigError, from_mapping

__all__ = ["config_root", "resolve_config_path", "read_yaml", "parse_yaml", "load_section",
           "load", "include_roots", "MAX_FILE_BYTES", "MAX_NODES", "CONFIG_PATH_ENV"]

MAX_FILE_BYTES = 2_000_000
"""Largest config file read [bytes]."""
MAX_NODES = 200_000
"""Most YAML nodes a document may expand to, aliases counted at every use."""
CONFIG_PATH_ENV = "SHIPSIM_CONFIG_PATH"
"""Environment variable naming further folders that included config files may come from."""


class _Loader(yaml.SafeLoader):
    """Safe YAML loader with YAML 1.2 numbers and the refusals of the module docstring.

    PyYAML follows YAML 1.1, where an exponent needs a sign and a mantissa a dot, so ``1e6``
    would silently become the string '1e6'; this loader reads it as a float.
    """

    def compose_document(self):
        node = super().compose_document()
        _check_expansion(node)
        return node

    def construct_mapping(self, node, deep=False):
        if isinstance(node, yaml.MappingNode):
            seen = set()
            for key_node, _ in node.value:
                if isinstance(key_node, yaml.ScalarNode):
                    if key_node.value in seen:
                        raise ConstructorError(None, None, f"duplicate key {key_node.value!r}",
                                               key_node.start_mark)
                    seen.add(key_node.value)
        return super().construct_mapping(node, deep=deep)

    def construct_yaml_bool(self, node):
        if node.value.lower() not in ("true", "false"):
            raise ConstructorError(None, None, f"{node.value!r} is a boolean in YAML 1.1 and a "
                                   "string in YAML 1.2: write true or false (or quote it)",
                                   node.start_mark)
        return super().construct_yaml_bool(node)

    def construct_yaml_int(self, node):
        _refuse_ambiguous_number(node)
        return super().construct_yaml_int(node)

    def construct_yaml_float(self, node):
        _refuse_ambiguous_number(node)
        return super().construct_yaml_float(node)


_Loader.add_constructor("tag:yaml.org,2002:bool", _Loader.construct_yaml_bool)
_Loader.add_constructor("tag:yaml.org,2002:int", _Loader.construct_yaml_int)
_Loader.add_constructor("tag:yaml.org,2002:float", _Loader.construct_yaml_float)
_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
                |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
                |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
                |[-+]?\.(?:inf|Inf|INF)
                |\.(?:nan|NaN|NAN))$""", re.X),
    list("-+0123456789."),
)

_OCTAL_11 = re.compile(r"[-+]?0[0-9_]+")


def _refuse_ambiguous_number(node) -> None:
    text = node.value
    if ":" in text:
        raise ConstructorError(None, None, f"{text!r} is a base-60 number in YAML 1.1 and a "
                               "string in YAML 1.2: write the value (or quote it)",
                               node.start_mark)
    if _OCTAL_11.fullmatch(text):
        raise ConstructorError(None, None, f"{text!r} is octal in YAML 1.1 and decimal in YAML "
                               "1.2: write it without the leading zero", node.start_mark)


def _check_expansion(node) -> None:
    """Refuse a document whose aliases expand to more than :data:`MAX_NODES` nodes."""
    if node is None:
        return
    sizes: dict[int, int] = {}

    def size(n) -> int:
        key = id(n)
        if key in sizes:
            return sizes[key]
        sizes[key] = 1          # a recursive alias counts once (and PyYAML refuses it)
        if isinstance(n, yaml.SequenceNode):
            total = 1 + sum(size(c) for c in n.value)
        elif isinstance(n, yaml.MappingNode):
            total = 1 + sum(size(k) + size(v) for k, v in n.value)
        else:
            total = 1
        sizes[key] = min(total, MAX_NODES + 1)
        return sizes[key]

    if size(node) > MAX_NODES:
        raise ConstructorError(None, None, f"the document expands to more than {MAX_NODES} "
                               "values (aliases of aliases?); refused", node.start_mark)


def config_root() -> Path:
    """Folder holding the default configs (``ships/``, ``seastates/``, ``scenarios/`` ...)."""
    checkout = Path(__file__).resolve().parents[2] / "configs"
    if checkout.is_dir():
        return checkout
    try:
        return Path(importlib.resources.files("physics._configs"))
    except ModuleNotFoundError as exc:  # pragma: no cover - broken install
        raise FileNotFoundError("the default configs are not installed with the package") from exc


def include_roots(relative_to: str | Path) -> list[Path]:
    """Folders a file included from ``relative_to`` may lie in (see the module docstring)."""
    roots = [config_root().resolve(), Path(relative_to).resolve().parent]
    extra = os.environ.get(CONFIG_PATH_ENV, "")
    roots += [Path(p).expanduser().resolve() for p in extra.split(os.pathsep) if p]
    return roots


def resolve_config_path(name: str | Path, relative_to: str | Path | None = None) -> Path:
    """Find a config file by absolute path, path relative to a referencing file, or the root.

    A top-level file (``relative_to`` None) is looked up as given (absolute, or relative to the
    working directory), then in the configs root. A file included from ``relative_to`` is
    looked up next to it, then in the configs root, and must lie inside :func:`include_roots`.

    Raises
    ------
    FileNotFoundError
        Naming every place that was searched, or that a candidate is a folder.
    ConfigError
        If an included file lies outside the allowed folders.
    """
    name = Path(name)
    if name.is_absolute():
        candidates = [name]
    elif relative_to is not None:
        candidates = [Path(relative_to).parent / name, config_root() / name]
    else:
        candidates = [Path.cwd() / name, config_root() / name]
    for c in candidates:
        if c.is_file():
            found = c.resolve()
            if relative_to is not None:
                roots = include_roots(relative_to)
                if not any(found.is_relative_to(r) for r in roots):
                    raise ConfigError(
                        f"the included file {str(name)!r} ({found}) lies outside the folders "
                        f"configs may include from: {', '.join(str(r) for r in roots)}; add "
                        f"its folder to ${CONFIG_PATH_ENV} to allow it", file=relative_to)
            return found
    folders = [c for c in candidates if c.is_dir()]
    if folders:
        raise FileNotFoundError(f"config {str(name)!r}: {folders[0]} is a folder, not a file")
    raise FileNotFoundError(
        f"config file {str(name)!r} not found; looked in: " + ", ".join(str(c) for c in candidates)
    )


def parse_yaml(text: str, file: str | Path | None = None) -> Any:
    """Parse YAML text with the project's loader (module docstring); errors name ``file``."""
    try:
        return yaml.load(text, Loader=_Loader)  # noqa: S506 - a SafeLoader subclass
    except RecursionError:
        raise ConfigError("invalid YAML: nested too deeply", file=file) from None
    except yaml.YAMLError as exc:
        raise ConfigError(f"invalid YAML: {str(exc)[:1000]}", file=file) from None


def read_yaml(path: str | Path) -> Any:
    """Parse one YAML file, turning syntax errors into :class:`ConfigError` naming the file."""
    path = Path(path)
    size = path.stat().st_size
    if size > MAX_FILE_BYTES:
        raise ConfigError(f"the file has {size} bytes; a config may have at most "
                          f"{MAX_FILE_BYTES}", file=path)
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError as exc:
        raise ConfigError(f"not UTF-8 text ({exc.reason} at byte {exc.start})",
                          file=path) from None
    data = parse_yaml(text, path)
    if data is None:
        raise ConfigError("the file is empty", file=path)
    return data


def load_section(cls: type, name: str | Path, *, relative_to: str | Path | None = None,
                 key: str = "") -> Any:
    """Load the YAML file ``name`` as the config section ``cls`` (see :func:`from_mapping`)."""
    try:
        path = resolve_config_path(name, relative_to)
    except FileNotFoundError as exc:
        raise ConfigError(str(exc), file=relative_to, key=key) from None
    except ConfigError as exc:
        raise ConfigError(exc.message, file=relative_to, key=key) from None
    return from_mapping(cls, read_yaml(path), file=path)


def load(cls: type, path: str | Path) -> Any:
    """Load a top-level config file as ``cls``; the path may be relative to the configs root."""
    return load_section(cls, path)
