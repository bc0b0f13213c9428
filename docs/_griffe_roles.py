"""Griffe extension of the wedgejax site (``extensions:`` of the mkdocstrings handler, mkdocs.yml).

The docstrings cross-reference with Sphinx roles (``:func:`plan` ``, ``:class:`~wedgejax.Config` ``,
``:attr:`Layout.planned` ``, ``:mod:`wedgejax.krobots` ``), the convention that ``help()`` readers
know. mkdocstrings renders docstrings as Markdown and would show those roles raw, so once the
package is loaded this extension rewrites every role in the docstrings griffe holds (the source
files are not touched):

- the target is looked up the way the docstring's code sees the name: the object's own members,
  its class, its module's definitions and imports; then the top-level namespace of the package
  (``wedgejax``); then as a full dotted path; ``.name`` is relative to the enclosing package, as
  in a relative import. Failing these, the one object of the package whose path ends in the
  name, if there is exactly one;
- a target found there becomes an *optional* mkdocs-autorefs cross-reference to the object,
  under its shortest public name. When the site is built, autorefs turns it into a link if the
  object is documented on some page and into plain code if it is not, without a warning, so
  ``mkdocs build --strict`` never meets a reference it cannot resolve (a Markdown
  ``[name][path]`` reference would be an error there, and which objects end up documented is
  only known once every page is built);
- a target found nowhere (a built-in, another library) becomes plain code.

The text shown follows Sphinx: ``~a.b.c`` shows ``c``, ``text <a.b.c>`` shows ``text``, a leading
``!`` shows the name without a link, leading dots are dropped. Fenced code blocks and inline code
spans are left as they are.
"""

from __future__ import annotations

import contextlib
import functools
import html
import re
from typing import Any

import griffe

# the roles of Sphinx's Python domain, and the label reference of its standard domain
PYTHON_ROLES = ("func", "class", "meth", "mod", "data", "attr", "exc", "obj", "const", "type")
ROLE = re.compile(
    r"(?P<fence>^[ \t]*(?P<mark>`{3,}|~{3,}).*?^[ \t]*(?P=mark)[ \t]*$)"   # fenced code block
    r"|(?P<span>(?P<ticks>``+)(?!`).+?(?<!`)(?P=ticks)(?!`))"             # ``inline code``
    r"|(?<!\w):(?:py:)?(?P<role>" + "|".join(PYTHON_ROLES) + r"|ref)"  # :role:`content`
    r":`(?P<content>[^`]+)`(?!`)",
    flags=re.M | re.S,
)
EXPLICIT_TITLE = re.compile(r"^(?P<title>.+?)\s*<(?P<target>[^<>]+)>$", flags=re.S)
_LOOKUP_ERRORS = (KeyError, ValueError, griffe.AliasResolutionError, griffe.CyclicAliasError)


class SphinxRoles(griffe.Extension):
    """Rewrite the Sphinx cross-reference roles of a loaded package's docstrings."""

    def on_package(self, *, pkg: griffe.Module, **kwargs: Any) -> None:
        """Rewrite the docstrings of every object defined in the package."""
        self._by_suffix: dict[str, list[str]] | None = None
        _note_public_names(pkg)
        for obj in _defined(pkg):
            if obj.docstring is not None and ":`" in obj.docstring.value:
                replace = functools.partial(self._replace, obj=obj, pkg=pkg)
                obj.docstring.value = ROLE.sub(replace, obj.docstring.value)
                obj.docstring.__dict__.pop("parsed", None)   # parse again from the new text

    def _replace(self, match: re.Match, obj: griffe.Object, pkg: griffe.Module) -> str:
        if match["role"] is None:                           # code: leave it as written
            return match[0]
        content = " ".join(match["content"].split())
        explicit = EXPLICIT_TITLE.match(content)
        if explicit:
            title, target = explicit["title"], explicit["target"].strip()
        else:
            title = target = content
        if match["role"] == "ref":                          # a label: no Python object to link
            return title
        if target.startswith("!"):                          # Sphinx's "no link" mark
            return _code(title.removeprefix("!"))
        target = target.removeprefix("~")
        if not explicit:
            title = title.lstrip(".")
            if title.startswith("~"):
                title = title[1:].rsplit(".", 1)[-1]
        path = self._resolve(target, obj, pkg)
        if path is None:
            return _code(title)
        return f'<autoref identifier="{html.escape(path)}" optional>{_code(title)}</autoref>'

    def _resolve(self, target: str, obj: griffe.Object, pkg: griffe.Module) -> str | None:
        """The path to link for the object that ``target`` names in the scope of ``obj``."""
        collection = pkg.modules_collection
        if target.startswith("."):
            name = target.lstrip(".")
            package = obj.module if obj.module.is_init_module else obj.module.parent
            for _ in range(len(target) - len(name) - 1):
                package = package.parent if package is not None else None
            if package is not None and (found := _link_path(collection,
                                                            f"{package.path}.{name}")):
                return found
        else:
            name = target
            head, _, rest = target.partition(".")
            bases = []
            try:
                bases.append(obj.resolve(head))
            except griffe.NameResolutionError:
                pass
            if head in pkg.members:
                bases.append(f"{pkg.path}.{head}")
            bases.append(head)
            for base in bases:
                if found := _link_path(collection, f"{base}.{rest}" if rest else base):
                    return found
        matches = self._suffixes(pkg).get(name, [])
        return _link_path(collection, matches[0]) if len(matches) == 1 else None

    def _suffixes(self, pkg: griffe.Module) -> dict[str, list[str]]:
        """Every dotted tail of the paths of the package's objects → those paths."""
        if self._by_suffix is None:
            self._by_suffix = {}
            for obj in _defined(pkg):
                parts = obj.path.split(".")
                for k in range(1, len(parts)):
                    self._by_suffix.setdefault(".".join(parts[k:]), []).append(obj.path)
        return self._by_suffix


def _defined(obj: griffe.Object):
    """``obj`` and every object defined (not imported) inside it."""
    yield obj
    for member in obj.members.values():
        if not member.is_alias:
            yield from _defined(member)


def _note_public_names(pkg: griffe.Module) -> None:
    """Resolve the package's public imports of its own objects (``wedgejax.Config``, ...).

    A resolved alias is listed in its target's ``aliases``, so every public name of an object
    is known before the first docstring is rewritten, whatever the order of the lookups.
    """
    for obj in _defined(pkg):
        for member in obj.members.values():
            if (member.is_alias and not member.resolved
                    and member.target_path.startswith(f"{pkg.path}.")
                    and not any(map(_private, member.path.split(".")))):
                with contextlib.suppress(*_LOOKUP_ERRORS):
                    member.resolve_target()


def _link_path(collection: griffe.ModulesCollection, path: str) -> str | None:
    """The path to link for the object at ``path``: its shortest public name, else its own.

    Every name of the object in the package (its canonical path and the paths that import it)
    is an identifier that autorefs knows as soon as the object is documented under any of them;
    a public one is what the link's tooltip shows.
    """
    try:
        target = collection[path]
        if target.is_alias:
            target = target.final_target
        if target.parent is not None and target.parent.is_class:   # named after its class
            owner = _link_path(collection, target.parent.path)
            member = f"{owner}.{target.name}"
            if owner is not None and owner != target.parent.path:
                collection[member]                 # the lookup records that name as an alias
                if member in target.aliases:
                    return member
        paths = [target.path, *target.aliases]
    except _LOOKUP_ERRORS:
        return None
    public = [p for p in paths if not any(map(_private, p.split(".")))]
    return min(public, key=lambda p: p.count(".")) if public else target.path


def _private(name: str) -> bool:
    return name.startswith("_") and not (name.startswith("__") and name.endswith("__"))


def _code(text: str) -> str:
    return f"`{text}`"
