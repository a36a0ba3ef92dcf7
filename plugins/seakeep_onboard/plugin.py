"""Entry point of the onboard plugin: the ``seakeep onboard`` command (the page itself loads lazily)."""

from seakeep_core import hookimpl


@hookimpl
def seakeep_commands():
    """The ``onboard`` subcommand."""
    from .cli import OnboardCommand

    return [OnboardCommand]
