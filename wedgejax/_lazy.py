"""Public names of a package imported from their modules on first use (PEP 562).

``import wedgejax`` then loads neither JAX nor matplotlib: the command line's ``--version`` and
``--help`` answer without them, and the first use of a name imports what it needs.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Iterable
from typing import Any

__all__ = ["attach"]


def attach(package: str, names: dict[str, str], public: Iterable[str]
           ) -> tuple[Callable[[str], Any], Callable[[], list[str]]]:
    """``__getattr__`` and ``__dir__`` for ``package``.

    Args:
        package: the package's ``__name__``.
        names: each lazy name → the module that defines it (a name equal to the module's last
            part is the module itself, e.g. ``"krobots": "wedgejax.krobots"``).
        public: the package's ``__all__``.

    Returns:
        ``(__getattr__, __dir__)``: the first imports the name's module and caches the value in
        the package's namespace; the second lists the loaded and the public names.
    """
    namespace = importlib.import_module(package).__dict__
    exported = sorted(set(public))

    def __getattr__(name: str) -> Any:
        module = names.get(name)
        if module is None:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value: Any = importlib.import_module(module)
        if module != f"{package}.{name}":
            value = getattr(value, name)
        namespace[name] = value                # later look-ups skip __getattr__
        return value

    def __dir__() -> list[str]:
        return sorted({*namespace, *exported})

    return __getattr__, __dir__
