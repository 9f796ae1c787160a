"""The configure step refuses a LAMMPS tree of another version (naming both versions) and a
path that is no LAMMPS tree (saying what to do)."""
import os
import subprocess

import pytest

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def configure(tmp_path, tree):
    p = subprocess.run(["cmake", "-S", REPO, "-B", str(tmp_path / "b"), f"-DLAMMPS_SOURCE_DIR={tree}",
                        "-DDEM_ENABLE_CUDA=off", "-DDEM_ENABLE_TESTING=off"],
                       capture_output=True, text=True, timeout=600)
    return p.returncode, p.stdout + p.stderr


def test_other_version_refused(tmp_path):
    tree = tmp_path / "lammps-old"
    (tree / "src").mkdir(parents=True)
    (tree / "cmake").mkdir()
    (tree / "src" / "version.h").write_text('#define LAMMPS_VERSION "2 Aug 2023"\n')
    (tree / "cmake" / "CMakeLists.txt").write_text("project(lammps)\n")
    rc, out = configure(tmp_path, tree)
    assert rc != 0
    flat = " ".join(out.split())
    assert "is version '2 Aug 2023'" in flat and "needs LAMMPS '4 Feb 2025'" in flat


def test_not_a_tree_refused(tmp_path):
    rc, out = configure(tmp_path, tmp_path / "nothing-here")
    assert rc != 0
    flat = " ".join(out.split())
    assert "is not a LAMMPS source tree" in flat and "-DLAMMPS_SOURCE_DIR" in flat
