"""Where seakeep writes: output folders and files that never delete or replace a user's own files.

Every command that writes goes through :func:`output_directory` (a results folder) or
:func:`output_file` (one file). Both build the output beside the target, under a hidden temporary
name, and move it into place only when the block succeeds, so a failed run leaves the previous
results untouched and no partial output. An existing target is replaced only when seakeep wrote it:

* a folder holding the marker file :data:`MARKER` (written into every folder seakeep produces), or
  an empty folder;
* a file for which the caller's ``ours(path)`` check is true (for netCDF: :func:`is_seakeep_netcdf`).

Anything else (a folder holding the user's files, a file where a folder is expected, a file seakeep
did not write) is refused with an :class:`~seakeep_core.errors.InputError` naming it, before any
work is done, unless ``overwrite=True`` (the CLI's ``--overwrite``).
"""

from __future__ import annotations

import contextlib
import os
import shutil
import tempfile
from collections.abc import Callable, Iterator
from pathlib import Path

from .errors import InputError

#: name of the marker file inside every output folder seakeep writes
MARKER = ".seakeep-output"


def default_output_dir(input_file) -> Path:
    """The default output folder of a command reading ``input_file``: ``<stem>-results`` beside it.

    ``examples/monohull/analysis.toml`` → ``examples/monohull/analysis-results/``, so results of two
    analysis files never share a folder.
    """
    path = Path(input_file)
    return path.with_name(f"{path.stem}-results")


def relative_path(path, start) -> str:
    """``path`` relative to the folder ``start``, with ``/`` separators (as given when on another drive).

    Outputs name input files this way (relative to the analysis file), so that they hold no absolute
    path and reruns of a copied folder are byte-identical.
    """
    try:
        return Path(os.path.relpath(Path(path).resolve(), Path(start).resolve())).as_posix()
    except ValueError:  # another drive (Windows)
        return str(path)


def marker_text(command: str) -> str:
    """Contents of the marker file: the seakeep version and the command that wrote the folder."""
    from . import __version__

    return f"written by seakeep {__version__}\ncommand: {command}\n"


def _refuse(target: Path, what: str, option: str) -> InputError:
    return InputError(f"output {target} {what}, which seakeep did not write; seakeep never deletes or replaces "
                      f"files it did not write. Choose another output path, remove it yourself, or pass {option} "
                      "to replace it")


def check_output_directory(target, *, overwrite: bool = False, option: str = "--overwrite") -> Path:
    """The resolved ``target`` after checking that a run may replace it.

    Parameters
    ----------
    target : path-like
        The output folder.
    overwrite : bool, optional
        Replace whatever is there.
    option : str, optional
        How the caller spells "overwrite" in the message (``--overwrite`` on the command line).

    Raises
    ------
    InputError
        ``target`` is a file, or a non-empty folder without the marker file, and ``overwrite`` is false.
    """
    target = Path(target).resolve()
    if overwrite or not (target.exists() or target.is_symlink()):
        return target
    if not target.is_dir():
        raise _refuse(target, "is a file, not a folder", option)
    if not (target / MARKER).is_file() and any(target.iterdir()):
        raise _refuse(target, f"is a folder holding files (no {MARKER} marker)", option)
    return target


def _remove(path: Path) -> None:
    if path.is_dir() and not path.is_symlink():
        shutil.rmtree(path, ignore_errors=True)
    else:
        path.unlink(missing_ok=True)


@contextlib.contextmanager
def output_directory(target, *, command: str = "seakeep", overwrite: bool = False,
                     option: str = "--overwrite") -> Iterator[Path]:
    """Yield a temporary folder beside ``target``; move it into place only if the block succeeds.

    Parameters
    ----------
    target : path-like
        The output folder.
    command : str, optional
        Recorded in the marker file (keep it free of absolute paths and times, so that reruns are
        byte-identical).
    overwrite : bool, optional
        Replace ``target`` even if seakeep did not write it.
    option : str, optional
        The name of the overwrite switch shown in the refusal message.

    Raises
    ------
    InputError
        From :func:`check_output_directory`, before the block runs (and again before the move, in
        case something appeared at ``target`` meanwhile).

    Notes
    -----
    A failing block leaves neither the temporary folder nor a partial ``target``; an existing
    ``target`` is replaced only after success (renamed aside, the new folder moved in, the old one
    removed).
    """
    target = check_output_directory(target, overwrite=overwrite, option=option)
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{target.name}.partial-", dir=target.parent))
    try:
        yield tmp
        (tmp / MARKER).write_text(marker_text(command), encoding="utf-8")
        check_output_directory(target, overwrite=overwrite, option=option)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    old = None
    if target.exists() or target.is_symlink():
        old = target.with_name(f".{target.name}.old-{tmp.name[-8:]}")
        target.rename(old)
    try:
        tmp.rename(target)
    except BaseException:
        if old is not None:
            old.rename(target)
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    if old is not None:
        _remove(old)


def is_seakeep_netcdf(path) -> bool:
    """Whether ``path`` is a netCDF file written by seakeep (global attribute ``seakeep_schema``).

    Only the header is read (netCDF-3 with scipy, netCDF-4/HDF5 with h5py when installed); any
    file that cannot be read that way is not seakeep's.
    """
    path = Path(path)
    try:
        with open(path, "rb") as fh:
            magic = fh.read(8)
    except OSError:
        return False
    try:
        if magic[:3] == b"CDF":
            from scipy.io import netcdf_file

            with netcdf_file(path, "r", mmap=False) as nc:
                return "seakeep_schema" in nc._attributes
        if magic == b"\x89HDF\r\n\x1a\n":
            import h5py

            with h5py.File(path, "r") as h5:
                return "seakeep_schema" in h5.attrs
    except Exception:  # unreadable or foreign: not a file seakeep wrote
        return False
    return False


@contextlib.contextmanager
def output_file(target, *, ours: Callable[[Path], bool], overwrite: bool = False,
                option: str = "--overwrite") -> Iterator[Path]:
    """Yield a temporary path beside ``target``; move it onto ``target`` only if the block succeeds.

    Parameters
    ----------
    target : path-like
        The output file.
    ours : callable
        ``ours(path) -> bool``: whether an existing file was written by seakeep (then it is
        replaced), e.g. :func:`is_seakeep_netcdf`.
    overwrite : bool, optional
        Replace an existing file even if seakeep did not write it (never a folder).
    option : str, optional
        The name of the overwrite switch shown in the refusal message.

    Raises
    ------
    InputError
        ``target`` is a folder, or an existing file that ``ours`` rejects and ``overwrite`` is false;
        checked before the block runs and again before the move.
    """
    target = check_output_file(target, ours=ours, overwrite=overwrite, option=option)
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = target.with_name(f".{target.name}.{os.getpid()}.part")
    try:
        yield tmp
        check_output_file(target, ours=ours, overwrite=overwrite, option=option)
        os.replace(tmp, target)
    finally:
        tmp.unlink(missing_ok=True)


def check_output_file(target, *, ours: Callable[[Path], bool], overwrite: bool = False,
                      option: str = "--overwrite") -> Path:
    """``target`` as a Path after checking that it may be written (see :func:`output_file`).

    Call it before long work so that a refusal comes first.

    Raises
    ------
    InputError
        ``target`` is a folder, or an existing file that ``ours`` rejects and ``overwrite`` is false.
    """
    target = Path(target)
    if target.is_dir():
        raise InputError(f"output {target} is a folder; expected a file path")
    if target.exists() and not overwrite and not ours(target):
        raise _refuse(target, "is an existing file", option)
    return target
