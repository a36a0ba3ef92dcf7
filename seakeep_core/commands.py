"""The contract of a plugin command: a ``seakeep <name>`` subcommand supplied by a plugin.

Built-in plugins (the onboard page) and third parties add commands the same way: a :class:`Command`
subclass returned by the ``seakeep_commands`` hook. The core CLI loads plugins only when the command
line names a command it does not know itself (or asks for help), so ``seakeep run`` pays nothing for them.
"""

from __future__ import annotations

import argparse
from typing import ClassVar

from .components import Component


class Command(Component):
    """A ``seakeep`` subcommand.

    Subclasses set ``name`` (the subcommand), ``description`` (its one-line help) and implement
    :meth:`add_arguments` and :meth:`run`. ``run`` raises :class:`seakeep_core.InputError` (or another
    :class:`seakeep_core.SeakeepError`) for bad input: the CLI prints it as one paragraph with exit code 2.
    """

    kind: ClassVar[str] = "command"

    @classmethod
    def add_arguments(cls, parser: argparse.ArgumentParser) -> None:
        """Add the command's arguments to its own ``parser``."""
        raise NotImplementedError

    @classmethod
    def run(cls, args: argparse.Namespace, progress) -> int:
        """Run with the parsed ``args``; ``progress`` is the CLI's reporter (``progress(step, done, total)``).

        Returns the exit code (0 success, 2 user error).
        """
        raise NotImplementedError
