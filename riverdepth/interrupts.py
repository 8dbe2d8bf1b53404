"""Ctrl-C held off where an interrupt must not land: a few system calls that must not be parted, and C threads
that write into arrays the main thread owns."""

from __future__ import annotations

import contextlib
import signal
import threading

__all__ = ["sigint_held"]


@contextlib.contextmanager
def sigint_held():
    """Hold Ctrl-C (SIGINT) until the block ends, then raise it (main thread, POSIX; elsewhere a no-op).

    Threads started inside inherit the blocked signal: scipy's ``cKDTree.query(workers=-1)`` joins its threads
    in the main thread, and an interrupt raised in that join frees the result arrays the threads still write
    (a segfault, seen when a run is interrupted during kriging).
    """
    if threading.current_thread() is not threading.main_thread() or not hasattr(signal, "pthread_sigmask"):
        yield
        return
    signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})
