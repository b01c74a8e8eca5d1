"""All-or-nothing output: a file or a results folder appears complete, or not at all.

Files are written to a temporary name in the same directory and renamed over the target
(``os.replace`` is atomic on POSIX and Windows). A results folder is assembled in a
temporary sibling folder and renamed into place when everything in it was written; an
error or Ctrl-C removes the temporary folder and leaves any previous results untouched.
Every clean-up finishes even if a second exception (another Ctrl-C) arrives during it.
"""

from __future__ import annotations

import contextlib
import os
import secrets
import shutil
from collections.abc import Iterator
from pathlib import Path

__all__ = ["atomic_directory", "atomic_write_bytes", "atomic_write_text"]


def atomic_write_bytes(path: str | os.PathLike[str], data: bytes) -> None:
    """Writes ``data`` to ``path`` atomically (temporary file + rename)."""
    target = Path(path)
    # The temporary name is chosen before anything is created, so an interrupt at any
    # point leaves nothing the clean-up does not know of.
    tmp: Path | None = _temporary_name(target, ".tmp")
    try:
        fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, target)
        tmp = None
    finally:
        if tmp is not None:
            _remove(tmp)


def atomic_write_text(path: str | os.PathLike[str], text: str) -> None:
    """Writes UTF-8 ``text`` to ``path`` atomically."""
    atomic_write_bytes(path, text.encode("utf-8"))


@contextlib.contextmanager
def atomic_directory(path: str | os.PathLike[str]) -> Iterator[Path]:
    """Yields a temporary folder to fill; on success it replaces ``path`` as a whole.

    If ``path`` exists it is replaced only after the new folder is complete (the old one
    is moved aside, the new one renamed in, then the old one deleted).
    """
    target = Path(path).absolute()
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp: Path | None = _temporary_name(target, ".tmp")
    try:
        os.mkdir(tmp, 0o700)
        yield tmp
        os.chmod(tmp, 0o777 & ~_umask())
        _swap_into_place(tmp, target)
        tmp = None
    finally:
        if tmp is not None:
            _remove(tmp)


def _temporary_name(target: Path, suffix: str) -> Path:
    """A hidden sibling name of ``target`` that does not exist yet."""
    while True:
        name = target.with_name(f".{target.name}.{secrets.token_hex(6)}{suffix}")
        if not name.exists():
            return name


def _swap_into_place(tmp: Path, target: Path) -> None:
    if not target.exists():
        os.replace(tmp, target)
        return
    old = _temporary_name(target, ".old")
    os.replace(target, old)
    try:
        os.replace(tmp, target)
    except BaseException:
        os.replace(old, target)
        raise
    _remove(old)


def _remove(path: Path) -> None:
    """Deletes a file or folder; if interrupted, finishes the deletion, then re-raises."""
    try:
        _delete(path)
    except BaseException:
        _delete(path)
        raise


def _delete(path: Path) -> None:
    if path.is_dir() and not path.is_symlink():
        shutil.rmtree(path, ignore_errors=True)
    else:
        with contextlib.suppress(FileNotFoundError):
            path.unlink()


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask
