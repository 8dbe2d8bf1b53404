"""The bytes of a raw text log as the line readers want them: gzip undone, UTF-16 decoded, CR-only line ends
made LF. The readers (NMEA, RTKLIB .pos, inspect) index the bytes directly, so this is the one place that
turns what a logger wrote into one byte per character and LF-separated lines."""

from __future__ import annotations

import gzip
import re
import zlib
from pathlib import Path

import numpy as np

from ..errors import InputFileError, InputFormatError

__all__ = ["read_log_bytes"]

_GZIP_MAGIC = b"\x1f\x8b"
_UTF16_BOMS = (b"\xff\xfe", b"\xfe\xff")
_LONE_CR = re.compile(rb"\r(?!\n)")


def read_log_bytes(path, what: str, *, limit: int | None = None) -> bytes:
    """The content of the text log ``path`` (``what`` names it in errors, e.g. "NMEA log").

    A gzip file (by its magic bytes, whatever its name) is decompressed; UTF-16 with a byte-order mark is
    decoded (characters beyond Latin-1 become ``?``: NMEA and RTKLIB text is ASCII); CR-only line ends become
    LF. ``limit`` reads only about that many bytes of content (for sniffing a format). Raises
    :class:`InputFileError` when the file cannot be read and :class:`InputFormatError` for a broken gzip
    stream, undecodable UTF-16 and UTF-16 without a byte-order mark.
    """
    path = Path(path)
    try:
        with open(path, "rb") as fh:
            gz = fh.read(2) == _GZIP_MAGIC
            fh.seek(0)
            data = _gunzip(fh, path, limit) if gz else fh.read(-1 if limit is None else limit)
    except OSError as exc:
        raise InputFileError(f"{path}: cannot read {what} ({exc.strerror or exc})") from None
    if data[:2] in _UTF16_BOMS:
        data = _from_utf16(data, path, partial=limit is not None)
    elif _looks_utf16(data):
        raise InputFormatError(f"{path}: {what} looks like UTF-16 text without a byte-order mark (every other byte "
                               "is zero); save it as ASCII or UTF-8, or as UTF-16 with a BOM")
    return _lone_cr_to_lf(data)


def _gunzip(fh, path: Path, limit: int | None) -> bytes:
    try:
        with gzip.GzipFile(fileobj=fh) as gz:
            return gz.read(-1 if limit is None else limit)
    except (OSError, EOFError, zlib.error) as exc:
        raise InputFormatError(f"{path}: gzip-compressed but the stream is broken ({exc}); "
                               "decompress it with gunzip to see what can be recovered") from None


def _from_utf16(data: bytes, path: Path, *, partial: bool) -> bytes:
    if partial:
        data = data[:len(data) // 2 * 2]
    try:
        text = data.decode("utf-16")
    except UnicodeDecodeError as exc:
        raise InputFormatError(f"{path}: UTF-16 text (it starts with a byte-order mark) that cannot be decoded "
                               f"({exc.reason} at byte {exc.start}); save it as ASCII or UTF-8") from None
    return text.encode("latin-1", errors="replace")


def _looks_utf16(data: bytes) -> bool:
    """Every other byte zero over the first 4 KiB: UTF-16 ASCII text (no ASCII log has NULs at that rate)."""
    head = np.frombuffer(data[:4096], dtype=np.uint8)
    if head.size < 16:
        return False
    even, odd = head[0::2], head[1::2]
    return bool(max((even == 0).mean(), (odd == 0).mean()) > 0.9 and min((even == 0).mean(), (odd == 0).mean()) < 0.1)


def _lone_cr_to_lf(data: bytes) -> bytes:
    """In a file whose line ends are CR only (more lone CRs than LFs: old Mac style, or such a log appended),
    each CR not followed by LF becomes LF. A few stray CRs in an LF file (binary noise) stay as they are;
    CRLF stays, the readers strip the CR. Byte offsets do not change."""
    if b"\r" not in data:  # most logs: one memchr instead of counting every byte
        return data
    lone = data.count(b"\r") - data.count(b"\r\n")
    if lone == 0 or lone <= data.count(b"\n"):
        return data
    return _LONE_CR.sub(b"\n", data)
