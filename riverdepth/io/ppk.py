"""RTKLIB ``.pos`` solution files (lat/lon/height output of rtkpost/rnx2rtkp)."""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

__all__ = ["write_pos", "POS_QUALITY"]

#: RTKLIB solution quality codes (column Q).
POS_QUALITY = {1: "fix", 2: "float", 3: "sbas", 4: "dgps", 5: "single", 6: "ppp"}

_GPS_EPOCH = np.datetime64("1980-01-06T00:00:00", "ns")


def write_pos(path, time_gpst, lat, lon, height, q, ns, sdn, sde, sdu,
              sdne=None, sdeu=None, sdun=None, age=None, ratio=None, *,
              time_format: str = "calendar", program: str = "RTKPOST ver.2.4.3 b34 (riverdepth simulate)",
              extra_header: Iterable[str] = ()) -> None:
    """Write an RTKLIB llh ``.pos`` file.

    ``time_gpst`` is ``datetime64`` in GPS time. ``time_format`` is ``"calendar"``
    (``2026/03/14 06:00:00.000``) or ``"week"`` (``2410 518400.000``), as rtkpost writes them.
    """
    n = len(time_gpst)
    zeros = np.zeros(n)
    sdne = zeros if sdne is None else sdne
    sdeu = zeros if sdeu is None else sdeu
    sdun = zeros if sdun is None else sdun
    age = zeros if age is None else age
    ratio = zeros if ratio is None else ratio
    t = np.asarray(time_gpst, dtype="datetime64[ns]")
    if time_format == "calendar":
        stamps = [s.replace("-", "/").replace("T", " ")[:23] for s in np.datetime_as_string(t, unit="ms")]
        tcol = "  GPST                 "
    elif time_format == "week":
        sec = (t - _GPS_EPOCH) / np.timedelta64(1, "s")
        week = np.floor(sec / 604800).astype(int)
        tow = sec - week * 604800
        stamps = [f"{w:4d} {s:10.3f}" for w, s in zip(week, tow)]
        tcol = "  GPST            "
    else:
        raise ValueError(f"time_format must be 'calendar' or 'week', got {time_format!r}")
    header = [
        f"% program   : {program}",
        *(f"% {h}" for h in extra_header),
        f"% obs start : {stamps[0] if n else ''} GPST",
        f"% obs end   : {stamps[-1] if n else ''} GPST",
        "% pos mode  : kinematic",
        "% elev mask : 15.0 deg",
        "% ionos opt : broadcast",
        "% tropo opt : saastamoinen",
        "% ephemeris : broadcast",
        "%",
        "% (lat/lon/height=WGS84/ellipsoidal,Q=1:fix,2:float,3:sbas,4:dgps,5:single,6:ppp,ns=# of satellites)",
        f"%{tcol}latitude(deg) longitude(deg)  height(m)   Q  ns   sdn(m)   sde(m)   sdu(m)  sdne(m)  sdeu(m)  sdun(m) age(s)  ratio",
    ]
    rows = [
        f"{stamps[i]} {lat[i]:14.9f} {lon[i]:14.9f} {height[i]:10.4f} {int(q[i]):3d} {int(ns[i]):3d} "
        f"{sdn[i]:8.4f} {sde[i]:8.4f} {sdu[i]:8.4f} {sdne[i]:8.4f} {sdeu[i]:8.4f} {sdun[i]:8.4f} "
        f"{age[i]:6.2f} {ratio[i]:6.1f}"
        for i in range(n)
    ]
    with open(path, "w", encoding="ascii", newline="\n") as fh:
        fh.write("\n".join(header + rows) + "\n")
