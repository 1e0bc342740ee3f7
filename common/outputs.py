"""The output rule every command follows, in one place.

- An output that is the same file as one of the command's inputs (the same device and
  inode, so a hard or symbolic link to it too) is refused, and so is an output folder
  that holds an input.
- A folder is replaced only when it is this toolchain's own folder of that kind: it
  carries the marker file (`MARKER`, written into every folder made through
  `folder_output`), or the caller's `recognise` accepts it (a bundle whose manifest
  validates, a dataset whose dataset.json has its schema), or it is empty. Anything else
  is refused with the path named.
- A folder is built in a temporary sibling and swapped into place when complete, so a
  failed or interrupted run leaves what was there; the sibling of a run that was killed
  is removed at the next start. Files go through `common.atomic`.

Errors are `OutputError` (a ValueError: the command line prints one line, exit 2) and
name the user's path, never the temporary one.
"""
from __future__ import annotations

import contextlib
import json
import os
import shutil
import tempfile
from pathlib import Path

from .atomic import _umask

MARKER = ".egoev-output.json"


class OutputError(ValueError):
    """An output the rule refuses; the message names the path."""


def same_file(a: str | Path, b: str | Path) -> bool:
    """Whether two paths name one file: the same device and inode where both exist (hard
    and symbolic links included), else the same resolved path."""
    try:
        return os.path.samefile(a, b)
    except OSError:
        return Path(a).resolve() == Path(b).resolve()


def check_output_file(path: str | Path, inputs=(), option: str = "output") -> Path:
    """`path` as a file output: refused when it is a folder or the same file as one of
    `inputs` (None entries are skipped); its missing parent folder is created."""
    path = Path(path)
    for given in inputs:
        if given is not None and same_file(path, given):
            raise OutputError(f"{path}: {option} is the same file as the input {given}; refusing to overwrite it")
    if path.is_dir():
        raise OutputError(f"{path}: {option} is a folder, not a file")
    path.parent.mkdir(parents=True, exist_ok=True)
    return path


def _inside(child: Path, folder: Path) -> bool:
    child, folder = child.resolve(), folder.resolve()
    return child == folder or folder in child.parents


def folder_kind(path: str | Path) -> str | None:
    """The kind named by a folder's marker, or None without a readable one."""
    try:
        return json.loads((Path(path) / MARKER).read_text()).get("kind")
    except (OSError, ValueError, AttributeError):
        return None


def check_output_folder(path: str | Path, kind: str, inputs=(), recognise=None, option: str = "--out") -> Path:
    """`path` as a folder output of `kind` ("bundle", "dataset", "demo", ...): refused
    when it is a file, holds one of `inputs`, or is a non-empty folder that is not this
    toolchain's `kind` (its marker, or `recognise(path)` true)."""
    path = Path(path)
    if path.exists() and not path.is_dir():
        raise OutputError(f"{path}: {option} exists and is not a folder; not replaced")
    for given in inputs:
        if given is not None and Path(given).exists() and _inside(Path(given), path):
            raise OutputError(f"{path}: {option} holds the input {given}; refusing to replace it")
    if path.is_dir() and any(path.iterdir()) and folder_kind(path) != kind and not (recognise and recognise(path)):
        raise OutputError(f"{path}: {option} is a folder that is not a {kind} written by this toolchain; "
                          f"refusing to replace it (give an empty or new folder)")
    return path


def remove_stale_partials(path: Path) -> None:
    """Remove the temporary siblings (`.<name>.partial-*`) that killed runs left beside `path`."""
    if path.parent.is_dir():
        for stale in path.parent.glob(f".{path.name}.partial-*"):
            shutil.rmtree(stale, ignore_errors=True)


def mark_folder(path: str | Path, kind: str) -> None:
    """Write the marker that lets a later run replace this folder."""
    (Path(path) / MARKER).write_text(json.dumps({"kind": kind}) + "\n")


@contextlib.contextmanager
def folder_output(path: str | Path, kind: str, inputs=(), recognise=None, option: str = "--out", mark: bool = True):
    """Yield an empty temporary sibling of `path` to build the folder in; on a clean exit
    it is marked as `kind` (unless `mark` is false: a folder whose own contents say what
    it is, a bundle's validated manifest) and replaces `path` (checked by
    check_output_folder first); on an error it is removed and `path` is left as it was."""
    path = check_output_folder(path, kind, inputs, recognise, option)
    path.parent.mkdir(parents=True, exist_ok=True)
    remove_stale_partials(path)
    tmp = Path(tempfile.mkdtemp(dir=path.parent, prefix=f".{path.name}.partial-"))
    try:
        os.chmod(tmp, 0o777 & ~_umask())  # mkdtemp makes 0700; an output is an ordinary folder
        yield tmp
        if mark:
            mark_folder(tmp, kind)
        if path.exists():
            old = path.with_name(f".{path.name}.partial-old-{os.getpid()}")
            os.replace(path, old)
            os.replace(tmp, path)
            shutil.rmtree(old, ignore_errors=True)
        else:
            os.replace(tmp, path)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
