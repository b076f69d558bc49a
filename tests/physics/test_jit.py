"""The project's numba options: one cache stamp for all kernel modules, the compile notice."""

from __future__ import annotations

import os
import subprocess
import sys

import numba

from physics import _jit
from ship_env import kernels as K


def test_tree_digest_follows_kernel_modules_only(tmp_path):
    (tmp_path / "a.py").write_text("from physics._jit import njit\n")
    (tmp_path / "b.py").write_text("x = 1\n")
    d0 = _jit.tree_digest([tmp_path])
    (tmp_path / "b.py").write_text("x = 2\n")            # no kernel: the stamp stays
    assert _jit.tree_digest([tmp_path]) == d0
    (tmp_path / "a.py").write_text("from physics._jit import njit  # edited\n")
    assert _jit.tree_digest([tmp_path]) != d0


def test_project_kernels_carry_the_tree_stamp():
    stamp = K.batch_interval._cache._cache_file._source_stamp
    assert stamp == ("shipsim kernel tree", _jit.kernel_tree_stamp(), _jit.compile_settings())


def test_debug_and_profiling_settings_change_the_stamp():
    """A process that compiles with debug information never shares the usual cache entries."""
    code = "from physics import _jit; print(repr(_jit.compile_settings()))"
    plain = {k: v for k, v in os.environ.items() if not k.startswith("NUMBA_")}
    out = {}
    for name, extra in (("plain", {}), ("profiling", {"NUMBA_ENABLE_PROFILING": "1"}),
                        ("debug", {"NUMBA_DEBUGINFO": "1"}), ("opt0", {"NUMBA_OPT": "0"})):
        r = subprocess.run([sys.executable, "-c", code], env={**plain, **extra},
                           capture_output=True, text=True, check=True)
        out[name] = r.stdout.strip()
    assert len(set(out.values())) == 4, out


def test_compile_notice_once_and_only_when_not_cached(capsys):
    @numba.njit(cache=False)
    def fresh(x):
        return x + 1

    assert not _jit.is_cached(fresh)
    assert _jit.announce_compile((fresh,), "test kernels", 12.0)
    assert "compiling the test kernels once" in capsys.readouterr().err
    assert not _jit.announce_compile((fresh,), "test kernels", 12.0)      # once per process
    fresh(1)
    assert _jit.is_cached(fresh)                                          # compiled now
    assert not _jit.announce_compile((fresh,), "other kernels", 1.0)
