"""Files the package writes: atomic replacement, its own temporary files, and nothing else.

Every result (NetCDF, CSV, TOML, figures, the bearing-table cache, reports) is written to a
temporary file in the target's folder and renamed over the target when complete, so a reader
never sees half a file and a kill mid-write leaves at most a temporary file. The temporaries:

* are created exclusively (``O_CREAT | O_EXCL`` through :func:`tempfile.mkstemp`): a planted
  file or symlink at the name is never opened or followed;
* carry the name ``.<target>.lrtmp.<pid>.<random>.part``, so that :func:`is_own_temporary`
  recognises the package's own files by their whole name (a user's ``notes.part`` or
  ``.notes.part`` is never touched), and :func:`remove_stale_temporaries` deletes only those
  whose writing process is gone;
* are renamed with :func:`os.replace`, which replaces a symlink at the target by the new file
  instead of writing through it.

This module sits below every other layer (it imports nothing of the package), so that the
figures (``plots``), the bearing tables (``bearings``) and the results (``io``) share it.
"""

from __future__ import annotations

import os
import re
import tempfile
from collections.abc import Callable
from pathlib import Path

__all__ = ["PART", "atomic_write", "is_own_temporary", "process_alive",
           "remove_stale_temporaries"]  # fmt: skip

#: Suffix of the temporary files of atomic writes: ``.<name>.lrtmp.<pid>.<random>.part``.
PART = ".part"
_INFIX = ".lrtmp."
_OWN = re.compile(r"^\.(?P<name>.+)\.lrtmp\.(?P<pid>\d{1,10})\.(?P<rand>[A-Za-z0-9_]{6,16})\.part$")


def process_alive(pid: int) -> bool:
    """True while the process ``pid`` exists (on this machine).

    Parameters
    ----------
    pid : int
        Process id.

    Returns
    -------
    bool

    Examples
    --------
    >>> import os
    >>> process_alive(os.getpid())
    True
    """
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OverflowError):  # another user's live process; an absurd pid
        return True
    return True


def is_own_temporary(path: str | os.PathLike) -> int | None:
    """The writing process's pid if ``path`` is a temporary file of this package, else None.

    Only a regular file (not a symlink) whose whole name has the form
    ``.<name>.lrtmp.<pid>.<random>.part`` is one.

    Parameters
    ----------
    path : path
        The file.

    Returns
    -------
    int or None

    Examples
    --------
    >>> import tempfile, pathlib
    >>> d = pathlib.Path(tempfile.mkdtemp())
    >>> _ = (d / ".a.nc.lrtmp.12.ab12cd34.part").write_text("half")
    >>> _ = (d / ".notes.part").write_text("a user's file")
    >>> is_own_temporary(d / ".a.nc.lrtmp.12.ab12cd34.part"), is_own_temporary(d / ".notes.part")
    (12, None)
    """
    p = Path(path)
    m = _OWN.match(p.name)
    if m is None or p.is_symlink() or not p.is_file():
        return None
    return int(m["pid"])


def remove_stale_temporaries(folder: str | os.PathLike) -> list[Path]:
    """Delete this package's temporary files in ``folder`` whose writing process is gone.

    Parameters
    ----------
    folder : path
        The folder to clean (not recursive).

    Returns
    -------
    list of Path
        The files removed (anything not recognised by :func:`is_own_temporary` is kept).

    Examples
    --------
    >>> import tempfile, pathlib
    >>> d = pathlib.Path(tempfile.mkdtemp())
    >>> _ = (d / ".runup.nc.lrtmp.999999999.abc12345.part").write_text("half")
    >>> _ = (d / ".notes.part").write_text("a user's file")
    >>> [p.name for p in remove_stale_temporaries(d)], (d / ".notes.part").exists()
    (['.runup.nc.lrtmp.999999999.abc12345.part'], True)
    """
    removed = []
    for f in Path(folder).glob(f".*{_INFIX}*{PART}"):
        pid = is_own_temporary(f)
        if pid is not None and not process_alive(pid):
            f.unlink(missing_ok=True)
            removed.append(f)
    return removed


def atomic_write(path: str | os.PathLike, write: Callable[[str], object]) -> Path:
    """Write ``path`` through a temporary file created exclusively, then rename it over ``path``.

    Parameters
    ----------
    path : path
        The target (its folder is created). A symlink there is replaced, not written through.
    write : callable
        ``write(tmp)`` writes the complete content to the file name ``tmp`` (which exists,
        empty, when it is called).

    Returns
    -------
    Path
        The target.

    Raises
    ------
    OSError
        From the folder, the temporary file or ``write``; the temporary file is removed.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> d = pathlib.Path(tempfile.mkdtemp())
    >>> atomic_write(d / "a.txt", lambda tmp: pathlib.Path(tmp).write_text("done")).read_text()
    'done'
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}{_INFIX}{os.getpid()}.",
                               suffix=PART)  # fmt: skip
    os.close(fd)
    try:
        write(tmp)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp creates 0600; give the file normal permissions
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path
