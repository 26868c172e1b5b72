"""A claim's prose as a template file: Markdown with named fields, edited without Python.

``data/prose/<name>.md`` holds one template per ``## KEY`` heading (the text
up to the next heading, lines joined by spaces; a blank line ends a paragraph). A
field is ``{name}`` or ``{name:FORMAT}`` (Python's format mini-language: ``{kd:.3f}``).
:func:`fill` refuses a field the caller does not give and a value no field uses, so the
template and the claim's numbers cannot drift apart silently.
"""

from __future__ import annotations

import functools
import re
import string

from brakelab.data import data_path

_HEAD = re.compile(r"^## (\S+)\s*$", re.M)


@functools.cache
def templates(name: str) -> dict[str, str]:
    """``{KEY: template}`` of ``data/prose/NAME.md``."""
    path = data_path(f"prose/{name}.md")
    text = path.read_text(encoding="utf-8")
    parts = _HEAD.split(text)
    out = {}
    for key, body in zip(parts[1::2], parts[2::2], strict=True):
        paras = [" ".join(p.split()) for p in body.strip().split("\n\n")]
        out[key] = "\n\n".join(p for p in paras if p)
    return out


def fields(template: str) -> set[str]:
    """The named fields a template uses."""
    return {f for _, f, _, _ in string.Formatter().parse(template) if f}


def fill(name: str, key: str, **values) -> str:
    """Template ``key`` of ``data/prose/NAME.md`` with ``values`` filled in."""
    t = templates(name).get(key)
    if t is None:
        raise KeyError(f"data/prose/{name}.md has no template ## {key}")
    need = fields(t)
    missing, unused = need - set(values), set(values) - need
    if missing or unused:
        raise ValueError(
            f"data/prose/{name}.md ## {key}: fields missing {sorted(missing)}, "
            f"values unused {sorted(unused)}"
        )
    return t.format(**values)
