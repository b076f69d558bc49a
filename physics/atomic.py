"""Atomic file writes and a lock for builders: a reader finds a whole file or none.

Every cache and every output of the project is written through :func:`atomic_path`: the
content goes to a unique temporary file in the target's folder (so two writers never share a
name), and ``os.replace`` moves it onto the target in one step, so a reader never sees a
half-written file and an interrupted writer leaves nothing behind. :func:`builder_lock`
serialises concurrent builders of the same cache entry (first writer wins: the others find the
finished file when they get the lock).
"""

from __future__ import annotations

import contextlib
import hashlib
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path

__all__ = ["atomic_path", "atomic_write_text", "atomic_write_bytes", "save_figure",
           "builder_lock", "sha256_file"]



def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


_UMASK = _umask()


@contextlib.contextmanager
def atomic_path(path: str | Path) -> Iterator[Path]:
    """A unique temporary path beside ``path``; on success it replaces ``path``.

    The temporary name keeps the target's suffix (writers that choose a format from it,
    matplotlib or NumPy, write the same format). If the body raises, the temporary file is
    removed and ``path`` is left as it was.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=f".part{path.suffix}",
                               dir=path.parent)
    os.close(fd)
    os.chmod(tmp, 0o666 & ~_UMASK)      # mkstemp's 0600 would make outputs private
    tmp_path = Path(tmp)
    try:
        yield tmp_path
        os.replace(tmp_path, path)
    finally:
        if tmp_path.exists():
            tmp_path.unlink()


def atomic_write_bytes(path: str | Path, data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically (:func:`atomic_path`); returns ``path``."""
    with atomic_path(path) as tmp:
        with open(tmp, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
    return Path(path)


def atomic_write_text(path: str | Path, text: str) -> Path:
    """Write ``text`` (UTF-8) to ``path`` atomically; returns ``path``."""
    return atomic_write_bytes(path, text.encode("utf-8"))


def save_figure(fig, path: str | Path, **kwargs) -> Path:
    """``fig.savefig(path, **kwargs)`` atomically (the format from ``path``'s suffix)."""
    path = Path(path)
    kwargs.setdefault("format", path.suffix.lstrip(".") or None)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, **kwargs)
    return path


@contextlib.contextmanager
def builder_lock(path: str | Path, timeout: float = 3600.0) -> Iterator[None]:
    """Hold the lock ``<path>.lock`` (filelock, across processes) while building ``path``.

    A builder that gets the lock after another should look for the finished ``path`` before
    building it again. Raises ``TimeoutError`` naming the lock file after ``timeout`` [s].
    """
    from filelock import FileLock, Timeout

    lock_file = Path(f"{path}.lock")
    lock_file.parent.mkdir(parents=True, exist_ok=True)
    try:
        with FileLock(str(lock_file), timeout=timeout):
            yield
    except Timeout as exc:
        raise TimeoutError(f"waited {timeout:g} s for the lock {lock_file} (another build of "
                           f"{path} holds it; remove the file if no build is running)") from exc


def sha256_file(path: str | Path) -> str:
    """Hex SHA-256 of a file's content."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()
