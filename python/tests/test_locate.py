"""Locating the libraries and programs (environment variable, pkg-config,
the loader's search) and refusing unsuitable libraries at import."""
import ctypes.util
import os
import shutil
import types
from pathlib import Path

import pytest

import mmale.vof
from mmale import _locate, _vof_cdef
from mmale._capi import CLibrary, check_version
from mmale.errors import LibraryNotFoundError, LibraryVersionError, ProgramNotFoundError, VofError

from conftest import run_python

LIBDIR = Path(mmale.vof.library_path).resolve().parent


def test_explicit_library_variable_wins(monkeypatch):
    monkeypatch.setenv("MMALE_PREFIX", "/nonexistent-prefix")
    monkeypatch.setenv("VOF_LIBRARY", mmale.vof.library_path)
    assert _locate.locate_library("vof", 0).target == mmale.vof.library_path


def test_explicit_settings_that_point_nowhere_are_errors(monkeypatch, tmp_path):
    monkeypatch.setenv("VOF_LIBRARY", str(tmp_path / "libvof.so.0"))
    with pytest.raises(LibraryNotFoundError, match="VOF_LIBRARY=.*no such file"):
        _locate.locate_library("vof", 0)
    monkeypatch.delenv("VOF_LIBRARY")
    monkeypatch.setenv("MMALE_PREFIX", str(tmp_path))
    with pytest.raises(LibraryNotFoundError, match=r"MMALE_PREFIX=.*libvof\.so\.0 not found \(tried .*/lib/"):
        _locate.locate_library("vof", 0)
    with pytest.raises(ProgramNotFoundError, match=r"no executable .*/bin/mmale"):
        _locate.locate_program("mmale")


def test_import_fails_clearly_without_the_library(tmp_path):
    result = run_python("import mmale.vof", MMALE_PREFIX=str(tmp_path), VOF_LIBRARY=None)
    assert result.returncode != 0
    assert "LibraryNotFoundError" in result.stderr and "libvof.so.0 not found" in result.stderr


def test_prefix_finds_library_and_programs(monkeypatch):
    prefix = Path(os.environ.get("MMALE_PREFIX", LIBDIR.parent))
    monkeypatch.delenv("VOF_LIBRARY", raising=False)
    monkeypatch.setenv("MMALE_PREFIX", str(prefix))
    assert Path(_locate.locate_library("vof", 0).target).resolve() == (LIBDIR / "libvof.so.0").resolve()
    assert _locate.locate_program("mmale") == prefix / "bin" / "mmale"


@pytest.mark.skipif(shutil.which("pkg-config") is None, reason="pkg-config is not installed")
def test_pkg_config_is_asked_without_variables(monkeypatch):
    monkeypatch.delenv("VOF_LIBRARY", raising=False)
    monkeypatch.delenv("MMALE_PREFIX", raising=False)
    monkeypatch.setenv("PKG_CONFIG_PATH", str(LIBDIR / "pkgconfig"))
    location = _locate.locate_library("vof", 0)
    assert location.how == "pkg-config vof"
    assert Path(location.target).resolve() == (LIBDIR / "libvof.so.0").resolve()
    # the programs beside the libraries' prefix
    assert _locate.locate_program("mmale").resolve() == (LIBDIR.parent / "bin" / "mmale").resolve()


def test_loader_default_search(tmp_path):
    # No variable, pkg-config knowing nothing: the SONAME goes to dlopen,
    # which finds it through LD_LIBRARY_PATH here; the file actually loaded
    # is reported.
    result = run_python("import mmale.vof, mmale.mixture; print(mmale.vof.library_path); "
                        "print(mmale.mixture.library_path)",
                        MMALE_PREFIX=None, VOF_LIBRARY=None, MIXTURE_LIBRARY=None, PKG_CONFIG_PATH=str(tmp_path),
                        PKG_CONFIG_LIBDIR=str(tmp_path), LD_LIBRARY_PATH=str(LIBDIR))
    assert result.returncode == 0, result.stderr
    vof_path, mixture_path = result.stdout.split()
    assert Path(vof_path).resolve() == (LIBDIR / "libvof.so.0").resolve()
    assert Path(mixture_path).resolve() == (LIBDIR / "libmixture.so.0").resolve()


def test_version_check():
    check_version("libvof", 200, 200, "here")   # the version written for
    check_version("libvof", 305, 200, "here")   # a newer minor/patch of major 0
    with pytest.raises(LibraryVersionError, match=r"libvof 0\.1\.9 \(here\) cannot be used.* >= 0\.2\.0 and < 1\.0\.0"):
        check_version("libvof", 109, 200, "here")
    with pytest.raises(LibraryVersionError, match=r"libvof 1\.0\.0"):
        check_version("libvof", 10000, 200, "here")


def test_too_old_library_is_refused_at_load():
    # The real libvof against declarations that claim to need the next patch version.
    major, minor, patch = (int(p) for p in mmale.vof.library_version.split("."))
    newer = types.SimpleNamespace(TYPES=_vof_cdef.TYPES, FUNCTIONS=_vof_cdef.FUNCTIONS, SONAME_MAJOR=0,
                                  REQUIRED_VERSION=major * 10000 + minor * 100 + patch + 1)
    with pytest.raises(LibraryVersionError,
                       match=rf"libvof {mmale.vof.library_version} .*written for libvof {major}\.{minor}\.{patch + 1}"):
        CLibrary("vof", newer, VofError, {})


def test_missing_function_is_refused_at_load():
    more = types.SimpleNamespace(TYPES=_vof_cdef.TYPES, FUNCTIONS=_vof_cdef.FUNCTIONS +
                                 ("vof_status vof_no_such_function(void);",),
                                 SONAME_MAJOR=0, REQUIRED_VERSION=_vof_cdef.REQUIRED_VERSION)
    with pytest.raises(LibraryVersionError, match="lacks vof_no_such_function"):
        CLibrary("vof", more, VofError, {})


@pytest.mark.skipif("MMALE_PREFIX" not in os.environ, reason="MMALE_PREFIX is not set")
def test_loaded_libraries_are_those_of_the_prefix():
    import mmale.mixture
    prefix = Path(os.environ["MMALE_PREFIX"]).resolve()
    for path in (mmale.vof.library_path, mmale.mixture.library_path):
        assert prefix in Path(path).resolve().parents


@pytest.mark.skipif(ctypes.util.find_library("vof") is not None, reason="a libvof is installed system-wide")
def test_nothing_found_anywhere(tmp_path):
    result = run_python("import mmale.vof", MMALE_PREFIX=None, VOF_LIBRARY=None, PKG_CONFIG_PATH=str(tmp_path),
                        PKG_CONFIG_LIBDIR=str(tmp_path), LD_LIBRARY_PATH=None)
    assert result.returncode != 0
    assert "LibraryNotFoundError: libvof: cannot load libvof.so.0 (from the dynamic loader's search" in result.stderr
    assert "set MMALE_PREFIX or VOF_LIBRARY" in result.stderr
