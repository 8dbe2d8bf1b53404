"""An interrupted or concurrent run never leaves a mixed set of products (riverdepth.products.folder).

`riverdepth process --overwrite` is interrupted (SIGINT, some SIGKILL) at seeded random moments spread over its
run, and each time the output folder must hold the complete old set or the complete new set, and the closing
line must say which. The runs are children forked from one Python process that has imported riverdepth once
(a real process each, killed by a real signal, without paying the imports every time).
"""

from __future__ import annotations

import errno
import hashlib
import json
import os
import pathlib
import shutil
import signal
import socket
import sqlite3
import subprocess
import sys
import time

import numpy as np
import pytest

from riverdepth.cli import main
from riverdepth.products.folder import _process_start, lock_path

#: products of the interrupted runs: the GeoPackage and GeoTIFF writers and summary.json, without the slow figures
SUBSET = ["gpkg", "parquet", "grid", "approach", "profile_csv", "summary"]
#: files that differ between two runs of the same inputs (run id, creation time, timings)
VOLATILE = {"summary.json", "survey.gpkg"}

#: reads [argv, stderr file] lines; forks a child running riverdepth's main for each, prints its pid, then its
#: exit code (negative: the signal that ended it)
ZYGOTE = r"""
import json, os, sys, traceback
from riverdepth.cli import main
print("ready", flush=True)
for line in sys.stdin:
    argv, err = json.loads(line)
    pid = os.fork()
    if pid == 0:
        os.dup2(os.open(err, os.O_WRONLY | os.O_CREAT | os.O_TRUNC), 2)
        os.dup2(os.open(os.devnull, os.O_WRONLY), 1)
        code = 99
        try:
            code = main(argv)
        except BaseException:
            if code == 99:  # not after main returned
                traceback.print_exc()
        sys.stderr.flush()
        os._exit(code)
    print(pid, flush=True)
    print(os.waitstatus_to_exitcode(os.waitpid(pid, 0)[1]), flush=True)
"""


class Runner:
    """Start `riverdepth ARGV` children of the zygote and stop them with a signal."""

    def __init__(self, workdir):
        self.err = workdir / "stderr.txt"
        self.proc = subprocess.Popen([sys.executable, "-c", ZYGOTE], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                     text=True, cwd=workdir)
        assert self.proc.stdout.readline() == "ready\n"

    def start(self, argv) -> int:
        self.proc.stdin.write(json.dumps([argv, str(self.err)]) + "\n")
        self.proc.stdin.flush()
        return int(self.proc.stdout.readline())

    def wait(self) -> tuple[int, str]:
        return int(self.proc.stdout.readline()), self.err.read_text()

    def close(self):
        self.proc.stdin.close()
        self.proc.wait(10)


@pytest.fixture(scope="module")
def runner(tmp_path_factory):
    r = Runner(tmp_path_factory.mktemp("zygote"))
    yield r
    r.close()


def _hashes(folder) -> dict[str, str]:
    return {str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(folder.rglob("*")) if p.is_file()}


def _run_ids(out) -> tuple[str, str]:
    """The run id in summary.json and the one in survey.gpkg's metadata (the same when they are of one run)."""
    summary = json.loads((out / "summary.json").read_text())["run"]["run_id"]
    con = sqlite3.connect(f"file:{out / 'survey.gpkg'}?mode=ro", uri=True)
    try:
        docs = [json.loads(m) for (m,) in con.execute("SELECT metadata FROM gpkg_metadata")]
    finally:
        con.close()
    return summary, next(d["run_id"] for d in docs if "run_id" in d)


@pytest.fixture
def day_with_old_set(tiny_day, tmp_path):
    """A copy of the TINY day whose out/ holds an old set (made with another GNSS latency and 20 m cells, so
    that its products differ from the new run's) and a file of the user's; returns (day, out, pristine copy of
    out)."""
    day = tmp_path / "day"
    shutil.copytree(tiny_day, day)
    toml = (day / "survey.toml").read_text()
    assert "latency_s = 0.0\n" in toml  # [gnss]: shifting its times moves every position
    (day / "old.toml").write_text(toml.replace("latency_s = 0.0\n", "latency_s = 0.5\n", 1)
                                  + "\n[products]\ncell_m = 20.0\n")
    out = day / "out"
    assert main(["process", str(day / "old.toml"), "-o", str(out), "-q", "--products", *SUBSET]) == 0
    (out / "notes.txt").write_text("the user's own notes: kept whatever riverdepth does\n")
    pristine = tmp_path / "old-set"
    shutil.copytree(out, pristine)
    return day, out, pristine


def test_interrupted_overwrite_leaves_the_old_or_the_new_set(day_with_old_set, runner):
    """20 runs of `process --overwrite` stopped at seeded random moments (15 SIGINT, 5 SIGKILL): 12 spread over
    the run, 4 while the new set is staged, 4 just after the swap. After each the folder is byte for byte the old set,
    or the complete new set (the files of a completed new run, summary.json and survey.gpkg of one run), the
    Ctrl-C line says which, and a run after a SIGKILL takes over its stale lock and clears what it left."""
    day, out, pristine = day_with_old_set
    old = _hashes(out)
    old_run = _run_ids(out)[0]
    argv = ["process", str(day / "survey.toml"), "-o", str(out), "-q", "--overwrite", "--products", *SUBSET]

    t0 = time.perf_counter()
    runner.start(argv)
    assert runner.wait() == (0, "")
    duration = time.perf_counter() - t0
    new = _hashes(out)
    assert new.keys() == old.keys() and "notes.txt" in new  # the user's file is carried into the new set
    assert {k for k in new if new[k] == old[k]} <= {"notes.txt", "bed_surface.qml"}  # a mix would show
    shutil.rmtree(out)
    shutil.copytree(pristine, out)

    rng = np.random.default_rng(20261220)
    n = 20
    # 12 at moments spread over the run, 4 while the new set is being staged, 4 just after the swap
    aim = rng.permutation(["spread"] * 12 + ["staging"] * 4 + ["swap"] * 4)
    delays = iter((np.arange(12) + rng.random(12)) / 12 * 1.2 * duration)
    kill = rng.permutation(n) < 5
    outcomes = []
    for k in range(n):
        inode = out.stat().st_ino
        pid = runner.start(argv)
        t = time.perf_counter()
        staging = day / f".{out.name}.riverdepth-new-{pid}"  # (after the swap: the old set, being removed)
        if aim[k] == "staging":  # the staging folder has appeared: a moment within its writing
            while not staging.exists() and time.perf_counter() - t < 3 * duration:
                time.sleep(0.002)
            time.sleep(rng.uniform(0.0, 0.3 * duration))
        elif aim[k] == "swap":  # the folder has just been swapped (a new inode): the old set is being removed
            while out.stat().st_ino == inode and time.perf_counter() - t < 3 * duration:
                time.sleep(0.0005)
        else:
            time.sleep(next(delays))
        staged = staging.exists()
        sig = signal.SIGKILL if kill[k] else signal.SIGINT
        try:
            os.kill(pid, sig)
        except ProcessLookupError:
            pass  # it has finished
        code, err = runner.wait()
        now = _hashes(out)
        is_old = now == old
        if not is_old:
            assert now.keys() == new.keys(), (k, sorted(now))
            assert {f: h for f, h in now.items() if f not in VOLATILE} == \
                   {f: h for f, h in new.items() if f not in VOLATILE}, k
            summary_run, gpkg_run = _run_ids(out)
            assert summary_run == gpkg_run != old_run, k
        if code == 130:  # (no claim when it came after the folder was released: the run's closing lines)
            held = "still holds the previous products" if is_old else "holds the new products"
            assert err in (f"riverdepth: interrupted; {out} {held}\n", "riverdepth: interrupted\n"), (k, err)
        elif code == 0:
            assert err == "" and not is_old, (k, err)
        else:
            assert code == -signal.SIGKILL and sig == signal.SIGKILL, (k, code, err)
        outcomes.append(("old" if is_old else "new", sig.name, str(aim[k]), round(time.perf_counter() - t, 2), staged,
                         code))
        if not is_old:
            shutil.rmtree(out)
            shutil.copytree(pristine, out)
    print(f"\nrun {duration:.2f} s; outcomes:", outcomes)
    kinds = {o[0] for o in outcomes}
    assert kinds == {"old", "new"}, outcomes
    assert sum(o[4] for o in outcomes) >= 4, outcomes  # several were stopped while the new set was being written
    # after the SIGKILLs: a last run takes over any stale lock, clears the staging folders and finishes
    runner.start(argv)
    assert runner.wait()[0] == 0
    assert not [p.name for p in day.iterdir() if p.name.startswith(f".{out.name}.")]


def test_second_run_on_the_folder_is_refused(day_with_old_set, runner, capsys):
    """While one `process` writes out/, a second one on it stops at once with the lock line and exit 2, and
    the first one finishes undisturbed."""
    day, out, _ = day_with_old_set
    argv = ["process", str(day / "survey.toml"), "-o", str(out), "-q", "--overwrite", "--products", *SUBSET]
    pid = runner.start(argv)
    lock = lock_path(out)
    t = time.perf_counter()
    while not lock.exists() and time.perf_counter() - t < 30:
        time.sleep(0.002)
    holder = json.loads(lock.read_text())
    assert holder["pid"] == pid and holder["host"] == socket.gethostname()
    assert main(argv) == 2
    assert capsys.readouterr().err == (f"riverdepth: error: {out}: another riverdepth run is writing this folder "
                                       f"(pid {pid} on {holder['host']}, since {holder['since']}); wait for it to "
                                       f"finish, or delete {lock} if that run is gone\n")
    assert runner.wait() == (0, "")
    assert not lock.exists()


def test_stale_lock_is_taken_over(day_with_old_set, caplog):
    """A lock left by a run that is gone (its pid no longer runs) is taken over with a warning; one whose pid
    now belongs to another, later process is stale too."""
    day, out, _ = day_with_old_set
    caplog.clear()
    gone = subprocess.Popen(["true"])
    gone.wait()
    lock = lock_path(out)
    host = socket.gethostname()
    for holder in ({"pid": gone.pid, "host": host, "start": "1", "since": "2026-03-13T22:00:00Z"},
                   {"pid": os.getpid(), "host": host, "start": "1", "since": "2026-03-13T22:00:00Z"}):
        if holder["pid"] == os.getpid() and _process_start(os.getpid()) is None:
            continue  # no /proc: a reused pid cannot be told
        lock.write_text(json.dumps(holder))
        (day / ".out.riverdepth-new-999999").mkdir()  # what a killed run left
        assert main(["process", str(day / "survey.toml"), "-o", str(out), "--overwrite", "--products",
                     "summary"]) == 0
        assert [r.getMessage() for r in caplog.records if r.name == "riverdepth.products.folder"] == [
            f"{out}: took over the lock of riverdepth run pid {holder['pid']} on {host} (since 2026-03-13T22:00:00Z), "
            "which is no longer running; removing what it left"]
        caplog.clear()
        assert not lock.exists() and not (day / ".out.riverdepth-new-999999").exists()
        assert sorted(p.name for p in out.iterdir()) == ["notes.txt", "summary.json"]


def test_lock_of_another_host_is_respected(day_with_old_set, capsys):
    """A lock written on another machine (a shared disk) cannot be checked: refused, naming it."""
    day, out, pristine = day_with_old_set
    lock = lock_path(out)
    lock.write_text(json.dumps({"pid": 1, "host": "survey-laptop", "since": "2026-03-13T22:00:00Z"}))
    assert main(["process", str(day / "survey.toml"), "-o", str(out), "-q", "--overwrite"]) == 2
    assert capsys.readouterr().err == (f"riverdepth: error: {out}: another riverdepth run is writing this folder "
                                       "(pid 1 on survey-laptop, since 2026-03-13T22:00:00Z); wait for it to finish, "
                                       f"or delete {lock} if that run is gone\n")
    assert _hashes(out) == _hashes(pristine) and lock.exists()


def test_redo_commands_respect_the_lock(day_with_old_set, capsys):
    """grid, report and dredge on a folder a live run holds are refused with the lock line; nothing changes."""
    day, out, pristine = day_with_old_set
    lock = lock_path(out)
    host = socket.gethostname()
    lock.write_text(json.dumps({"pid": os.getpid(), "host": host, "start": _process_start(os.getpid()),
                                "since": "2026-03-13T22:00:00Z"}))  # this test's own process: alive
    template = day / "template.csv"
    template.write_text("from_chainage_m,to_chainage_m,axis_offset_m,bottom_width_m,required_depth_m,side_slope,"
                        "advance_maintenance_m,allowable_overdepth_m\n1500,4500,0,40,4,3,0.5,0.5\n")
    for argv in (["grid", str(out), "--cell", "15"], ["report", str(out)], ["dredge", str(out), "--template",
                                                                              str(template)]):
        assert main(argv + ["-q"]) == 2, argv
        assert capsys.readouterr().err == (f"riverdepth: error: {out}: another riverdepth run is writing this "
                                           f"folder (pid {os.getpid()} on {host}, since 2026-03-13T22:00:00Z); wait "
                                           f"for it to finish, or delete {lock} if that run is gone\n"), argv
    assert _hashes(out) == _hashes(pristine)


def test_grid_failing_midway_leaves_the_set_as_it_was(day_with_old_set, capsys, monkeypatch):
    """`riverdepth grid` writes bed_surface.tif, survey.gpkg's layers and figures before summary.json: the disk
    filling at summary.json leaves the whole folder as it was; the same command then replaces them together."""
    day, out, pristine = day_with_old_set
    real = pathlib.Path.write_text

    def full_at_summary(self, *args, **kwargs):
        if "summary.json" in self.name:
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        return real(self, *args, **kwargs)

    monkeypatch.setattr(pathlib.Path, "write_text", full_at_summary)
    assert main(["grid", str(out), "--cell", "15", "-q"]) == 2
    assert capsys.readouterr().err == (f"riverdepth: error: {out}: could not write summary.json: no space left on "
                                       f"the device (disk full); {out} still holds the previous products\n")
    old = _hashes(pristine)
    assert _hashes(out) == old
    monkeypatch.undo()
    assert main(["grid", str(out), "--cell", "15", "-q"]) == 0
    now = _hashes(out)
    changed = {f for f in now if now[f] != old.get(f)}
    assert {"bed_surface.tif", "survey.gpkg", "summary.json"} <= changed and "notes.txt" not in changed
    assert json.loads((out / "summary.json").read_text())["grid"]["params"]["cell_m"] == 15
    assert not [p.name for p in day.iterdir() if p.name.startswith(f".{out.name}.")]


def test_ctrl_c_while_a_command_loads_its_libraries(monkeypatch, capsys, tmp_path):
    """The commands import their stages when they run: Ctrl-C inside a C extension's import (an ImportError caused
    by the KeyboardInterrupt) is an interruption like any other, not a traceback; other ImportErrors stay errors."""
    import riverdepth.cli as cli

    def interrupted_import(args):
        try:
            raise KeyboardInterrupt
        except KeyboardInterrupt as exc:
            raise ImportError("initialization failed") from exc

    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(cli, "cmd_process", interrupted_import)
    assert main(["process", "survey.toml", "-o", "out"]) == 130
    assert capsys.readouterr().err == "riverdepth: interrupted\n"
    monkeypatch.setattr(cli, "cmd_process", lambda args: __import__("no_such_module_here"))
    with pytest.raises(ImportError):
        main(["process", "survey.toml", "-o", "out"])


def test_sigint_held_defers_ctrl_c_past_a_c_parser():
    """Ctrl-C from another thread (as the kernel may deliver it) during a pandas parse of a text buffer: without the
    hold pandas turns it into a ParserError and the interrupt is lost; held, the parse completes and the
    KeyboardInterrupt comes after it, with Python's own handler back in place."""
    import io
    import threading

    import pandas as pd

    from riverdepth.interrupts import sigint_held

    text = pd.DataFrame(np.arange(4_000_000, dtype=float).reshape(-1, 4)).to_csv(index=False)
    parsed = []
    threading.Timer(0.05, os.kill, (os.getpid(), signal.SIGINT)).start()
    with pytest.raises(KeyboardInterrupt):
        with sigint_held():
            parsed.append(pd.read_csv(io.StringIO(text)))
    assert len(parsed) == 1 and parsed[0].shape == (1_000_000, 4) and parsed[0].iloc[-1, -1] == 3_999_999
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
