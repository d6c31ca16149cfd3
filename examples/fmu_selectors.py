"""The selectors of both FMUs (`tether_model`, `gust_mode`, `cable_drag_law`, `uav_drag_projection`,
the controller's `controlled_variable`): FMI 2.0 Integer parameters with min 1 and max the number
of choices, whose description names each value, e.g. "Tether model. 1 = lumped: lumped-mass
segments with ground contact; 2 = galerkin: the paper's Galerkin model (no ground, no slack)"
(docs/model.md §12). They are Integers, not Enumerations, because libcosim and Ecos drop FMI 2.0
Enumeration variables at load. These helpers read the names back from an fmpy model variable.
"""

from __future__ import annotations

import re

# "N = name:" at the start of each value's text, after the description's first sentence.
_VALUE = re.compile(r"(?:\. |; )(\d+) = ([A-Za-z_][A-Za-z0-9_]*):")


def selector_items(variable) -> dict[str, int]:
    """{name: value} of a selector variable; empty for any other variable."""
    if variable.type != "Integer" or not variable.description:
        return {}
    return {name: int(value) for value, name in _VALUE.findall(variable.description)}


def selector_value(variable, text: str) -> int:
    """The Integer a command-line value stands for: a choice's name or its number."""
    items = selector_items(variable)
    return items[text] if text in items else int(text)


def selector_name(variable, value) -> str | None:
    """The name of a selector's value, or None when `variable` is no selector or `value` no choice."""
    names = {v: n for n, v in selector_items(variable).items()}
    try:
        return names.get(int(value))
    except (TypeError, ValueError):
        return None
