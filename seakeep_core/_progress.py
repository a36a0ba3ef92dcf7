"""Progress reporting for the CLI: a rich progress bar on a terminal, plain periodic lines otherwise.

:class:`ProgressReporter` is the ``progress(step, done, total)`` callback the API takes
(``run_analysis``, ``hydro compute``). On a terminal it draws a `rich <https://rich.readthedocs.io>`_
bar on stderr; off a terminal (a log file, CI) it prints a line when a step starts and about every
10 % of it, with the elapsed time and an estimate of the time left; ``enabled=False`` (``--quiet``)
prints nothing. Use it as a context manager so the bar is closed before anything else is printed.
"""

from __future__ import annotations

import sys
import time


def _clock(seconds: float) -> str:
    seconds = max(0.0, seconds)
    return f"{seconds:.0f} s" if seconds < 90 else f"{seconds / 60:.1f} min"


class ProgressReporter:
    """Callable ``(step, done, total)`` reporting progress on ``stream`` (default stderr).

    Parameters
    ----------
    enabled : bool
        False: report nothing (``--quiet``).
    stream : file-like, optional
        Where to report; default ``sys.stderr``.
    bar : bool, optional
        Draw a bar (True) or print plain lines (False); default: a bar iff ``stream`` is a terminal.
    every : float
        Plain lines: report again after this fraction of a step's total [-].
    """

    def __init__(self, *, enabled: bool = True, stream=None, bar: bool | None = None, every: float = 0.1):
        self.stream = stream or sys.stderr
        self.enabled = enabled
        isatty = getattr(self.stream, "isatty", lambda: False)()
        self.bar = isatty if bar is None else bar
        self.every = every
        self._start = time.monotonic()
        self._step_start = self._start
        self._step: str | None = None
        self._reported = -1.0
        self._rich = None
        self._task = None

    # -- context manager: the bar is closed on exit ----------------------------------------------
    def __enter__(self) -> ProgressReporter:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def close(self) -> None:
        """Stop the bar (idempotent); later output is not mixed with it."""
        if self._rich is not None:
            self._rich.stop()
            self._rich = None

    def __call__(self, step: str, done: int, total: int) -> None:
        if not self.enabled:
            return
        if self.bar:
            self._draw(step, done, total)
        else:
            self._line(step, done, total)

    def _draw(self, step: str, done: int, total: int) -> None:
        if self._rich is None:
            from rich.console import Console
            from rich.progress import (
                BarColumn,
                MofNCompleteColumn,
                Progress,
                TextColumn,
                TimeElapsedColumn,
                TimeRemainingColumn,
            )

            console = Console(file=self.stream)
            self._rich = Progress(TextColumn("{task.description:<28}"), BarColumn(), MofNCompleteColumn(),
                                  TimeElapsedColumn(), TimeRemainingColumn(), console=console)
            self._rich.start()
            self._task = self._rich.add_task(step, total=total)
        self._rich.update(self._task, description=step[:28], completed=done, total=total)

    def _line(self, step: str, done: int, total: int) -> None:
        now = time.monotonic()
        fraction = 1.0 if total <= 0 else min(1.0, done / total)
        new_step = step != self._step
        if new_step:
            self._step, self._step_start, self._reported = step, now, -1.0
        if not new_step and fraction < self._reported + self.every and fraction < 1.0:
            return
        if fraction >= 1.0 and self._reported >= 1.0:
            return
        self._reported = fraction
        text = f"seakeep: {step}: {done}/{total} ({100 * fraction:.0f} %), {_clock(now - self._start)} elapsed"
        if 0 < fraction < 1 and not new_step:
            rate = (now - self._step_start) / fraction
            text += f", about {_clock(rate * (1 - fraction))} left"
        print(text, file=self.stream, flush=True)
