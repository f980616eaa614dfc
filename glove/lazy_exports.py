"""Lazy re-exports for a package ``__init__`` (PEP 562): a name is imported from its module at first use.

A package that re-exports many names (``from assessment.metrics import sparc, success_rate``) would otherwise
import every one of its modules, and what they import (scipy, numba), as soon as any one name or submodule is
wanted: ``glove-rehab history`` needs the success rate, not the filters. With :func:`lazy_exports` the
package's ``__init__`` lists ``name -> module`` and the name's module is imported when the name is first read
(then kept in the package's namespace, so the lookup runs once).

A name that is also the name of one of the package's submodules (``assessment.metrics.sparc``, both a module
and a function) cannot be lazy: importing the submodule binds the module to that name in the package, and the
package's ``__getattr__`` is never asked. Such names are imported eagerly by the ``__init__`` (before any
submodule of that name is bound, as the eager ``__init__`` did), and :func:`lazy_exports` refuses them.
"""

from __future__ import annotations

import importlib
import sys
from collections.abc import Callable, Iterable, Mapping


def lazy_exports(package: str, exports: Mapping[str, str | Iterable[str]]
                 ) -> tuple[Callable[[str], object], Callable[[], list[str]]]:
    """A package's module-level ``__getattr__`` and ``__dir__`` that import each name from its module.

    Parameters
    ----------
    package : str
        The package's ``__name__``.
    exports : mapping
        ``module -> names`` (a module's dotted name and the names it gives the package), or for one name
        ``module -> name``.

    Returns
    -------
    (__getattr__, __dir__)
        Assign them to the package's ``__getattr__`` and ``__dir__``.

    Raises
    ------
    ValueError
        When a name is given twice, or is the last part of one of the modules listed (a submodule of the
        package: its import would bind the module to the name, see the module docstring).
    """
    where: dict[str, str] = {}
    for module, names in exports.items():
        for name in [names] if isinstance(names, str) else names:
            if name in where:
                raise ValueError(f"{package}: {name!r} is exported from both {where[name]} and {module}")
            where[name] = module
    clash = sorted(set(where) & {m.rpartition(".")[2] for m in exports})
    if clash:
        raise ValueError(f"{package}: {clash} name submodules too; import them eagerly")

    def __getattr__(name: str) -> object:
        try:
            module = where[name]
        except KeyError:
            raise AttributeError(f"module {package!r} has no attribute {name!r}") from None
        value = getattr(importlib.import_module(module), name)
        setattr(sys.modules[package], name, value)  # the next read is an ordinary attribute
        return value

    def __dir__() -> list[str]:
        return sorted(set(vars(sys.modules[package])) | set(where))

    return __getattr__, __dir__
