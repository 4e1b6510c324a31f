"""The files the package writes: atomic, exclusive temporaries, only its own files deleted, a
full disk found before computing and a failed write named (regression tests of the
output layer, as real processes where the behaviour is a process's)."""

import os
import resource
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
from matplotlib.figure import Figure

import liquidrotor as lr
from liquidrotor.errors import OutputLocationError, OutputWriteError
from liquidrotor.files import atomic_write, is_own_temporary, remove_stale_temporaries
from liquidrotor.plots import save_figure

CLI = [sys.executable, "-m", "liquidrotor.cli"]


def _figure() -> Figure:
    fig = Figure()
    fig.add_subplot().plot([0, 1], [0, 1])
    return fig


def test_a_symlink_at_a_figure_is_replaced_not_written_through(tmp_path):
    victim = tmp_path / "victim.txt"
    victim.write_text("the user's file")
    (tmp_path / "fig.png").symlink_to(victim)
    save_figure(_figure(), tmp_path / "fig.png")
    assert victim.read_text() == "the user's file"
    assert not (tmp_path / "fig.png").is_symlink()
    assert (tmp_path / "fig.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_a_figure_that_fails_mid_write_leaves_neither_a_file_nor_a_temporary(tmp_path):
    fig = _figure()

    def broken(fname, **kw):
        Path(fname).write_bytes(b"\x89PNG half")
        raise OSError(28, "No space left on device")

    fig.savefig = broken
    with pytest.raises(OSError, match="No space"):
        save_figure(fig, tmp_path / "fig.png")
    assert list(tmp_path.iterdir()) == []


def test_only_the_package_s_own_dead_temporaries_are_removed(tmp_path):
    users = [tmp_path / n for n in (".notes.part", "notes.part", ".a.nc.123.abcdefgh.part")]
    for f in users:
        f.write_text("mine, not the package's")
    stale = tmp_path / ".runup.nc.lrtmp.999999999.abcdefgh.part"
    stale.write_text("half")
    live = tmp_path / f".runup.nc.lrtmp.{os.getpid()}.abcdefgh.part"
    live.write_text("being written")
    link = tmp_path / ".x.nc.lrtmp.999999999.abcdefgh.part"
    link.symlink_to(users[0])
    assert remove_stale_temporaries(tmp_path) == [stale]
    assert all(f.exists() for f in [*users, live, link])
    assert is_own_temporary(live) == os.getpid() and is_own_temporary(link) is None


def test_temporaries_are_created_exclusively(tmp_path, monkeypatch):
    """A file planted at every name mkstemp could draw is never opened: mkstemp draws again."""
    names = iter(["planted", "fresh"])
    monkeypatch.setattr("tempfile._RandomNameSequence.__next__", lambda self: next(names))
    victim = tmp_path / "victim.txt"
    victim.write_text("keep")
    (tmp_path / f".out.txt.lrtmp.{os.getpid()}.planted.part").symlink_to(victim)
    atomic_write(tmp_path / "out.txt", lambda tmp: Path(tmp).write_text("result"))
    assert victim.read_text() == "keep" and (tmp_path / "out.txt").read_text() == "result"


def test_the_bearing_table_cache_replaces_a_planted_symlink(tmp_path, monkeypatch):
    from liquidrotor.bearings import finite_tables

    victim = tmp_path / "victim.txt"
    victim.write_text("keep")
    target = tmp_path / "cache" / "table.npz"
    target.parent.mkdir()
    target.symlink_to(victim)
    finite_tables._save(target, "key", np.arange(4.0))
    assert victim.read_text() == "keep" and not target.is_symlink()
    assert np.array_equal(np.load(target)["table"], np.arange(4.0))


def test_a_failed_netcdf_write_names_the_file_and_keeps_the_old_one(tmp_path, monkeypatch):
    target = tmp_path / "a.nc"
    lr.io.write_netcdf(xr.Dataset({"a": ("x", [1.0])}), target)

    def hdf_error(self, path, **kw):
        Path(path).write_bytes(b"CDF half")
        raise RuntimeError("NetCDF: HDF error")

    monkeypatch.setattr(xr.Dataset, "to_netcdf", hdf_error)
    with pytest.raises(OutputWriteError, match=r"could not write .*a\.nc: NetCDF: HDF error"):
        lr.io.write_netcdf(xr.Dataset({"a": ("x", [2.0])}), target)
    monkeypatch.undo()
    assert [p.name for p in tmp_path.iterdir()] == ["a.nc"]
    assert float(xr.open_dataset(target)["a"][0]) == 1.0


def test_a_folder_with_too_little_room_for_the_figures_is_refused():
    with pytest.raises(OutputLocationError, match="MB free"):
        lr.io.prepare_output_dir("/dev/shm" if Path("/dev/shm").is_dir() else "/tmp",
                                 expected_bytes=10**18)


def _limit_file_size():  # runs in the child: writes beyond 64 kB fail with EFBIG
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    resource.setrlimit(resource.RLIMIT_FSIZE, (64_000, 64_000))


def test_a_write_that_fails_anyway_says_which_file_and_why_as_a_process(tmp_path):
    """A real process whose files may not exceed 64 kB (a full disk as the writer sees it):
    the first result file fails; the command says which and why, exits 1, leaves no part."""
    out = tmp_path / "out"
    r = subprocess.run([*CLI, "linear", "-v", "filled", "--out", str(out)], capture_output=True,
                       text=True, timeout=900, preexec_fn=_limit_file_size)  # fmt: skip
    assert r.returncode == 1, r.stderr
    assert "could not write" in r.stderr and "linear_filled.nc" in r.stderr, r.stderr
    assert "file system refused" in r.stderr and "Traceback" not in r.stderr
    assert r.stderr.count("error:") == 1, r.stderr
    assert not [p for p in out.iterdir() if p.name.endswith(".part")]


def _tmpfs(path: Path, size: str) -> bool:
    if os.geteuid() != 0 or shutil.which("mount") is None:
        return False
    path.mkdir()
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", str(path)],
                       capture_output=True)  # fmt: skip
    return r.returncode == 0


def test_a_full_disk_is_refused_before_computing_as_a_process(tmp_path):
    """A 200 kB tmpfs with 8 kB free when one can be mounted (root), else the same folder state
    simulated by a disk_usage that reports 8 kB free: exit 2 before any computation."""
    disk = tmp_path / "disk"
    env = dict(os.environ)
    if _tmpfs(disk, "200k"):
        try:
            (disk / "filler").write_bytes(b"\0" * (200 * 1024 - 8 * 1024))
            r = subprocess.run([*CLI, "linear", "--out", str(disk / "out")], capture_output=True,
                               text=True, timeout=300, env=env)  # fmt: skip
        finally:
            subprocess.run(["umount", str(disk)], capture_output=True)
    else:
        disk.mkdir()
        code = ("import shutil, collections, sys\n"
                "U = collections.namedtuple('U', 'total used free')\n"
                "shutil.disk_usage = lambda p: U(200_000, 192_000, 8_000)\n"
                "from liquidrotor.cli import main\n"
                "sys.argv = ['liquidrotor', 'linear', '--out', sys.argv[1]]\nmain()\n")
        r = subprocess.run([sys.executable, "-c", code, str(disk / "out")], capture_output=True,
                           text=True, timeout=300)  # fmt: skip
    assert r.returncode == 2, r.stderr
    assert "free" in r.stderr and "--out" in r.stderr, r.stderr
    assert "Traceback" not in r.stderr


def test_a_planted_symlink_and_a_user_s_part_file_survive_a_real_command(tmp_path):
    """A real `liquidrotor linear` into a folder holding a symlink at its figure's name and a
    user's `.notes.part`: the link is replaced by the figure (its target untouched), the
    user's file is kept, and no temporary file is left."""
    out = tmp_path / "d"
    out.mkdir()
    victim = tmp_path / "victim.txt"
    victim.write_text("the user's file")
    (out / "balanced_stability.png").symlink_to(victim)
    (out / ".notes.part").write_text("x\n")
    r = subprocess.run([*CLI, "linear", "-v", "empty", "--n", "10", "--out", str(out)],
                       capture_output=True, text=True, timeout=900)  # fmt: skip
    assert r.returncode == 0, r.stderr
    assert victim.read_text() == "the user's file"
    fig = out / "balanced_stability.png"
    assert not fig.is_symlink() and fig.read_bytes()[:4] == b"\x89PNG"
    assert (out / ".notes.part").read_text() == "x\n"
    assert not [p for p in out.iterdir() if ".lrtmp." in p.name]
