"""NMEA 0183: checksums, sentence formatting and (below) the log reader."""

from __future__ import annotations

from collections.abc import Iterable
from functools import reduce

__all__ = ["checksum", "format_sentence"]


def checksum(body: str) -> int:
    """XOR of the bytes between ``$``/``!`` and ``*`` (``body`` excludes both)."""
    return reduce(lambda acc, b: acc ^ b, body.encode("ascii", "replace"), 0)


def format_sentence(address: str, fields: Iterable[object]) -> str:
    """Return ``$<address>,<fields>*HH`` with its checksum, e.g. ``format_sentence("SDDPT", [5.3, 0.4])``."""
    body = ",".join([address, *("" if f is None else str(f) for f in fields)])
    return f"${body}*{checksum(body):02X}"
