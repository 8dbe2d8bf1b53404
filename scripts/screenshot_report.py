"""Screenshot a survey report (report.html) with headless Chromium: the whole page, cut into pages.

    python scripts/screenshot_report.py OUT_DIR/report.html [--out shots/] [--width 1300] [--height 1500]

Needs Chromium (Debian: apt-get install chromium) and Pillow. The report is rendered once in a fresh
headless browser (empty profile, no network) in a window tall enough for the whole page, then cut into
WIDTH × HEIGHT pages (report_page01.png, ...), so a person can look at the report as a browser renders it.
(Scrolling to section anchors does not work with --screenshot: the capture happens before the embedded
figures are laid out.)
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

def chromium() -> str:
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    raise SystemExit("no chromium on PATH (Debian: apt-get install chromium)")


def shoot(browser: str, url: str, png: Path, width: int, height: int) -> None:
    with tempfile.TemporaryDirectory(prefix="rd-chromium-") as profile:
        cmd = [browser, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
               "--disable-background-networking", "--disable-component-update", "--disable-sync",
               "--hide-scrollbars", "--virtual-time-budget=8000", f"--user-data-dir={profile}", f"--screenshot={png}",
               f"--window-size={width},{height}", url]
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=120)


def main(argv=None) -> int:
    import numpy as np
    from PIL import Image

    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("report", type=Path)
    ap.add_argument("--out", type=Path, help="folder for the PNGs (default: REPORT's folder / report_shots)")
    ap.add_argument("--width", type=int, default=1300)
    ap.add_argument("--height", type=int, default=1500, help="height of each page, px")
    args = ap.parse_args(argv)
    report = args.report.resolve()
    if not report.exists():
        print(f"{report}: no such file", file=sys.stderr)
        return 1
    out = args.out or report.parent / "report_shots"
    out.mkdir(parents=True, exist_ok=True)
    browser = chromium()
    tall = 16000
    while True:
        full = out / "report_full.png"
        shoot(browser, report.as_uri(), full, args.width, tall)
        img = Image.open(full).convert("RGB")
        # the last row that is not page background: the bottom of the content
        dark = np.flatnonzero(np.asarray(img.convert("L")).min(axis=1) < 235)
        bottom = int(dark.max()) if dark.size else 0
        if bottom < tall - 50 or tall >= 64000:
            break
        tall *= 2
    pages = 0
    for top in range(0, bottom + 1, args.height):
        pages += 1
        page = img.crop((0, top, img.width, min(top + args.height, bottom + 20)))
        page.save(out / f"report_page{pages:02d}.png")
    print(f"wrote {full} ({img.width} × {bottom + 1} px of content) and {pages} pages report_page01..{pages:02d}.png "
          f"in {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
