"""The output folder of a run: one run at a time, and its products replaced as a whole set.

**Lock.** ``.NAME.riverdepth-lock`` beside the folder ``NAME`` holds the pid, host and start time of the run
writing it. A second run on the folder is refused (:class:`~riverdepth.errors.OutputBusyError`); a lock whose
process is gone (same host: no such pid, or the pid now belongs to a later process) is taken over with a
warning, and the dead run's leftovers are removed.

**Staging and swap.** The new set is written into ``.NAME.riverdepth-new-PID`` beside the folder (same parent,
so the same filesystem) and swapped with the folder by one rename: Linux ``renameat2(RENAME_EXCHANGE)``, else
two renames with SIGINT held off between them (a machine stopping exactly there leaves no ``NAME`` but
``.NAME.riverdepth-old-PID``, which the next run on the folder puts back). So at every instant ``NAME`` holds the
complete old set or the complete new set. A run of ``process`` starts from an empty set: the products of the
old run it does not write again are removed with the old set; files that are not riverdepth products are
carried over as hard links (kept). Redoing part of a set (``riverdepth grid``, ``report``, ``dredge``) starts
from hard links to the whole folder; that is safe because writers replace files and never change them in
place (:mod:`riverdepth.io.atomic`).
"""

from __future__ import annotations

import contextlib
import ctypes
import datetime as _dt
import errno
import glob
import json
import logging
import os
import shutil
import socket
from pathlib import Path

from ..errors import OutputBusyError, OutputPathError, RiverdepthError
from ..interrupts import sigint_held
from ..io.atomic import check_writable, os_error_reason

__all__ = ["OutputFolder", "lock_path"]

log = logging.getLogger(__name__)

_LOCK, _NEW, _OLD = ".riverdepth-lock", ".riverdepth-new-", ".riverdepth-old-"


def lock_path(folder) -> Path:
    """The lock file of an output folder (beside it, so that it stays put when the folder is swapped)."""
    folder = Path(folder)
    return folder.parent / f".{folder.name}{_LOCK}"


def _process_start(pid: int) -> str | None:
    """When process ``pid`` started (clock ticks since boot, Linux), to tell a reused pid; None elsewhere."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    return stat.rsplit(")", 1)[1].split()[19]


def _alive(holder: dict) -> bool:
    """Whether the process that wrote a lock (on this host) still runs."""
    pid = int(holder["pid"])
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        pass  # another user's process: it exists
    start = holder.get("start")
    return not start or _process_start(pid) in (None, start)


def _read_lock(path: Path) -> dict | None:
    """The holder written in a lock file; None when it vanished meanwhile, {} when it is not a riverdepth lock."""
    try:
        holder = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        return None
    except (OSError, ValueError):
        return {}
    return holder if isinstance(holder, dict) and {"pid", "host"} <= holder.keys() else {}


def _create_exclusive(path: Path, text: str) -> bool:
    """Create ``path`` holding ``text`` unless it exists; the file appears complete (a hard link of a written
    temporary), so a reader never sees half a lock. False when it exists."""
    tmp = path.with_name(f"{path.name}.{os.getpid()}")
    tmp.write_text(text, encoding="utf-8")
    try:
        os.link(tmp, path)
        return True
    except FileExistsError:
        return False
    except OSError:  # a filesystem without hard links
        try:
            fd = os.open(path, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o644)
        except FileExistsError:
            return False
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
        return True
    finally:
        tmp.unlink(missing_ok=True)


try:
    _renameat2 = getattr(ctypes.CDLL(None, use_errno=True), "renameat2", None)
except (OSError, TypeError):  # no C library to look in (Windows)
    _renameat2 = None
if _renameat2 is not None:
    _renameat2.argtypes = [ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_uint]
_AT_FDCWD, _RENAME_EXCHANGE = -100, 2


def _exchange(a: Path, b: Path) -> bool:
    """Swap two paths in one step (Linux ``renameat2``); False where the system or filesystem cannot."""
    if _renameat2 is None:
        return False
    if _renameat2(_AT_FDCWD, os.fsencode(a), _AT_FDCWD, os.fsencode(b), _RENAME_EXCHANGE) == 0:
        return True
    code = ctypes.get_errno()
    if code in (errno.EINVAL, errno.ENOSYS, errno.ENOTSUP, errno.EOPNOTSUPP):
        return False
    raise OSError(code, os.strerror(code), str(b))


def _link_or_copy(src, dst) -> None:
    try:
        os.link(src, dst, follow_symlinks=False)
    except OSError:
        shutil.copy2(src, dst, follow_symlinks=False)


def _carry(src: Path, dst: Path) -> None:
    """Put ``src`` (file, symlink or folder tree) at ``dst`` as hard links (copies where links fail)."""
    if src.is_dir() and not src.is_symlink():
        shutil.copytree(src, dst, symlinks=True, copy_function=_link_or_copy)
    else:
        _link_or_copy(src, dst)


class OutputFolder:
    """An output folder locked for one run: ``with OutputFolder(path, products) as folder:`` and inside it
    ``with folder.staged() as into:`` to write a new set into ``into`` and swap it in when the block ends.

    ``products``: the top-level names of the folder that belong to the run (the rest are the user's files).
    ``shown``: how messages name the folder (the path as the user gave it).
    """

    def __init__(self, path, products):
        self.shown = Path(path)
        self.path = Path(os.path.abspath(path))
        if self.path.is_symlink():
            self.path = self.path.resolve()  # swap the folder it points at, beside itself
        self.products = frozenset(products)
        self.existed = self.path.exists()
        self.swapped = False
        self._lock = lock_path(self.path)
        self._held = False

    # ---------------------------------------------------------------------------------------------- the lock

    def __enter__(self) -> OutputFolder:
        check_writable(self.shown, folder=True)
        if self.existed and os.path.ismount(self.path):
            raise OutputPathError(f"{self.shown}: is a mount point, which cannot be swapped for the new set of "
                                  f"products; give a folder inside it (e.g. {self.shown / 'out'})")
        self.path.parent.mkdir(parents=True, exist_ok=True)
        try:
            self._acquire()
            self._recover()
        except BaseException as exc:
            self.__exit__(type(exc), exc, None)
            raise
        return self

    def __exit__(self, kind, exc, tb) -> None:
        try:
            if isinstance(exc, KeyboardInterrupt):
                exc.folder_state = self.state()  # the CLI's closing line
        finally:
            self._release()

    def state(self) -> str:
        """What the folder holds now, for a message after an interruption or a failure."""
        if self.swapped:
            return f"{self.shown} holds the new products"
        return f"{self.shown} still holds the previous products" if self.existed else f"{self.shown} was not created"

    def _acquire(self) -> None:
        me = {"pid": os.getpid(), "host": socket.gethostname(), "start": _process_start(os.getpid()),
              "since": _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")}
        for _ in range(10):
            if _create_exclusive(self._lock, json.dumps(me) + "\n"):
                self._held = True
                return
            holder = _read_lock(self._lock)
            if holder is None:
                continue  # released meanwhile
            gone = holder and holder["host"] == me["host"] and not _alive(holder)
            if not gone:
                who = (f"pid {holder['pid']} on {holder['host']}, since {holder.get('since', '?')}" if holder
                       else "its lock file is not readable")
                raise OutputBusyError(f"{self.shown}: another riverdepth run is writing this folder ({who}); wait for "
                                      f"it to finish, or delete {self._lock} if that run is gone")
            aside = self._lock.with_name(f"{self._lock.name}.stale-{os.getpid()}")
            try:
                os.rename(self._lock, aside)  # of two runs taking it over, one wins this rename
            except FileNotFoundError:
                continue
            if _read_lock(aside) != holder:  # a live lock replaced the stale one in between: put it back
                with contextlib.suppress(OSError):
                    os.link(aside, self._lock)
                aside.unlink(missing_ok=True)
                continue
            aside.unlink(missing_ok=True)
            log.warning("%s: took over the lock of riverdepth run pid %s on %s (since %s), which is no longer "
                        "running; removing what it left", self.shown, holder["pid"], holder["host"],
                        holder.get("since", "?"))
        raise OutputBusyError(f"{self.shown}: could not take its lock {self._lock}; try again")

    def _release(self) -> None:
        if self._held:
            holder = _read_lock(self._lock)
            if holder and holder.get("pid") == os.getpid():
                self._lock.unlink(missing_ok=True)
            self._held = False

    def _leftovers(self, kind: str) -> list[Path]:
        return sorted(self.path.parent.glob(f".{glob.escape(self.path.name)}{kind}*"))

    def _recover(self) -> None:
        """Undo what a run that died left (we hold the lock: no other run is using them)."""
        old = self._leftovers(_OLD)
        if old and not self.path.exists():  # it stopped between the two renames of a swap: the old set goes back
            os.rename(old[-1], self.path)
            self.existed = True
            log.warning("%s: put back the previous products from %s (a run stopped while swapping)", self.shown,
                        old[-1].name)
        for p in self._leftovers(_OLD) + self._leftovers(_NEW):
            shutil.rmtree(p, ignore_errors=True)

    # ------------------------------------------------------------------------------------------ staging, swap

    @contextlib.contextmanager
    def staged(self, *, keep_products: bool = False):
        """Yield a staging folder beside this one for the new set and swap it in when the block ends.

        It starts with hard links to the folder's files that are not products, and with ``keep_products`` to
        all of them (a redo of part of the set). On any error the staging folder goes and the folder is left as
        it was; an operating-system error (disk full, …) becomes one :class:`OutputPathError` line."""
        into = self.path.parent / f".{self.path.name}{_NEW}{os.getpid()}"
        shutil.rmtree(into, ignore_errors=True)
        try:
            into.mkdir()
            if self.path.exists():
                for entry in self.path.iterdir():
                    if keep_products or entry.name not in self.products:
                        if not (entry.name.startswith(".") and ".tmp-" in entry.name):  # a writer's stray temporary
                            _carry(entry, into / entry.name)
            yield into
            self._swap(into)
        except OSError as exc:
            if isinstance(exc, RiverdepthError):
                raise
            what = Path(exc.filename).name if exc.filename else "the products"
            raise OutputPathError(f"{self.shown}: could not write {what}: {os_error_reason(exc)}; "
                                  f"{self.state()}") from exc
        finally:
            shutil.rmtree(into, ignore_errors=True)

    def _swap(self, into: Path) -> None:
        if not self.path.exists():
            os.rename(into, self.path)
        elif _exchange(into, self.path):
            pass  # ``into`` now names the old set, removed by staged()
        else:
            old = self.path.parent / f".{self.path.name}{_OLD}{os.getpid()}"
            with sigint_held():
                os.rename(self.path, old)
                os.rename(into, self.path)
            shutil.rmtree(old, ignore_errors=True)
        self.swapped = True
