"""What a written PNG holds: its pixel size and how much of it is drawn on (not background)."""

from __future__ import annotations

import struct
from pathlib import Path

import numpy as np

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def png_size(path) -> tuple[int, int]:
    """(width, height) in pixels from the IHDR chunk; asserts the file is a PNG."""
    head = Path(path).read_bytes()[:24]
    assert head[:8] == PNG_SIGNATURE and head[12:16] == b"IHDR", f"{path}: not a PNG"
    return struct.unpack(">II", head[16:24])


def saved_from(path, fig, dpi: float) -> bool:
    """True when the PNG's pixel size is that of ``fig`` saved at ``dpi`` (no tight bounding box; ± 1 px for
    matplotlib's rounding of fractional sizes)."""
    w, h = fig.get_size_inches() * dpi
    pw, ph = png_size(path)
    return abs(pw - w) <= 1 and abs(ph - h) <= 1


def ink(path) -> float:
    """Share of the image's pixels that are not (near-)white background."""
    import matplotlib.image

    img = matplotlib.image.imread(Path(path))
    rgb = img[..., :3].astype(float)
    if rgb.max() > 1.0:  # 8-bit
        rgb = rgb / 255.0
    return float(np.mean(rgb.min(axis=-1) < 0.95))
