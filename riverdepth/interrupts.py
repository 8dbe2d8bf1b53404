"""Ctrl-C held off where an interrupt must not land: a few system calls that must not be parted, C threads that
write into arrays the main thread owns, and C parsers that would swallow it."""

from __future__ import annotations

import contextlib
import os
import signal
import threading

__all__ = ["sigint_held"]


@contextlib.contextmanager
def sigint_held():
    """Hold Ctrl-C (SIGINT) until the block ends, then act on it as the handler before would (main thread only).

    The signal is recorded by a Python handler instead of raising inside the block: masking it would not do, for
    the kernel hands it to any thread that does not mask it (Arrow's and GDAL's pools). Where it matters:
    scipy's ``cKDTree.query(workers=-1)`` joins its threads in the main thread, and an interrupt raised in that
    join frees the result arrays the threads still write (a segfault); pandas' C parser turns an interrupt raised
    in its reads into a ``ParserError`` and the Ctrl-C is lost.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    caught = []
    previous = signal.signal(signal.SIGINT, lambda signum, frame: caught.append(signum))
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)
        if caught and callable(previous):
            previous(signal.SIGINT, None)  # Python's default handler raises KeyboardInterrupt
        elif caught and previous == signal.SIG_DFL:
            os.kill(os.getpid(), signal.SIGINT)
