"""The base every plugin component derives from: a ``name``, a ``description`` and a kind."""

from __future__ import annotations

import re
from typing import ClassVar

NAME_PATTERN = re.compile(r"^[a-z][a-z0-9_-]*$")


class Component:
    """Base of every pluggable component class.

    Subclasses set the ClassVars ``name`` (lower case, ``^[a-z][a-z0-9_-]*$``; what users type)
    and ``description`` (one line, shown by ``seakeep plugins``). ``kind`` is set once per
    contract base class (``"response"``, ``"spectrum"``, …).
    """

    kind: ClassVar[str] = ""
    name: ClassVar[str] = ""
    description: ClassVar[str] = ""


class DataComponent:
    """Base of components registered as instances (data) rather than classes: criteria packs.

    An instance has a ``name`` (``^[a-z][a-z0-9_-]*$``) and a ``description``; the subclass sets the
    ClassVar ``kind``. The registry checks only this base, so it never depends on the packages that
    define the data (``seakeep_core.criteria`` builds :class:`~seakeep_core.CriteriaPack` instances).
    """

    kind: ClassVar[str] = ""
