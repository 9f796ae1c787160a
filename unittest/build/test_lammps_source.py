"""The configure step refuses a LAMMPS tree of another version (naming the version found and
the supported releases) and a path that is no LAMMPS tree (saying what to do); the fetch script
(tools/fetch_lammps_source.sh) refuses an unknown release and a tarball without its sha256,
and unpacks a tarball of the user's, with or without a top-level folder."""
import hashlib
import os
import subprocess
import tarfile

import pytest

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def configure(tmp_path, tree):
    p = subprocess.run(["cmake", "-S", REPO, "-B", str(tmp_path / "b"), f"-DLAMMPS_SOURCE_DIR={tree}",
                        "-DDEM_ENABLE_CUDA=off", "-DDEM_ENABLE_TESTING=off"],
                       capture_output=True, text=True, timeout=600)
    return p.returncode, p.stdout + p.stderr


def _fake_tree(path, version):
    (path / "src").mkdir(parents=True)
    (path / "cmake").mkdir()
    (path / "src" / "version.h").write_text(f'#define LAMMPS_VERSION "{version}"\n')
    (path / "cmake" / "CMakeLists.txt").write_text("project(lammps)\n")
    return path


def test_other_version_refused(tmp_path):
    tree = _fake_tree(tmp_path / "lammps-old", "2 Aug 2023")
    rc, out = configure(tmp_path, tree)
    assert rc != 0
    flat = " ".join(out.split())
    assert "is version '2 Aug 2023'" in flat
    assert "supports the LAMMPS releases 4 Feb 2025, 4 Jul 2026" in flat


def test_one_tree_per_build_folder(tmp_path):
    old = _fake_tree(tmp_path / "lammps-a", "4 Feb 2025")
    new = _fake_tree(tmp_path / "lammps-b", "4 Jul 2026")
    configure(tmp_path, old)    # stops later (not a whole LAMMPS tree), with its tree noted
    rc, out = configure(tmp_path, new)
    flat = " ".join(out.split())
    assert rc != 0 and f"was configured with the LAMMPS tree '{old}'" in flat, flat[-2000:]
    assert f"configure this one again with -DLAMMPS_SOURCE_DIR={old}" in flat, flat[-2000:]


def test_not_a_tree_refused(tmp_path):
    rc, out = configure(tmp_path, tmp_path / "nothing-here")
    assert rc != 0
    flat = " ".join(out.split())
    assert "is not a LAMMPS source tree" in flat and "-DLAMMPS_SOURCE_DIR" in flat


FETCH = os.path.join(REPO, "tools", "fetch_lammps_source.sh")


def fetch(cache, *args, **env):
    p = subprocess.run(["bash", FETCH, str(cache)] + list(args), capture_output=True, text=True,
                       timeout=120, env=dict(os.environ, **env))
    return p.returncode, p.stdout.strip(), " ".join(p.stderr.split())


def test_unknown_release_refused(tmp_path):
    rc, out, err = fetch(tmp_path / "cache", DEM_LAMMPS_VERSION="5Jun2026", DEM_LAMMPS_TARBALL="")
    assert rc != 0 and out == ""
    assert "DEM_LAMMPS_VERSION (or the release argument) is '5Jun2026'" in err
    assert "Supported: 4Feb2025 (the default), 4Jul2026" in err and "DEM_LAMMPS_TARBALL" in err
    # and through CMake
    p = subprocess.run(["cmake", "-S", REPO, "-B", str(tmp_path / "b"), "-DDEM_LAMMPS_VERSION=5Jun2026",
                        f"-DDEM_CACHE_DIR={tmp_path / 'cache'}", "-DDEM_ENABLE_CUDA=off",
                        "-DDEM_ENABLE_TESTING=off"], capture_output=True, text=True, timeout=600,
                       env={k: v for k, v in os.environ.items() if not k.startswith("DEM_LAMMPS_")})
    flat = " ".join((p.stdout + p.stderr).split())
    assert p.returncode != 0 and "is '5Jun2026', which is not a LAMMPS release" in flat


def _tarball(path, top):
    src = path.parent / "t"
    (src / "src").mkdir(parents=True)
    (src / "src" / "version.h").write_text('#define LAMMPS_VERSION "4 Jul 2026"\n')
    with tarfile.open(path, "w:gz") as t:
        t.add(src / "src", arcname=(top + "/src") if top else "src")
    return hashlib.sha256(path.read_bytes()).hexdigest()


@pytest.mark.parametrize("top", ["", "lammps-4Jul2026"])
def test_own_tarball(tmp_path, top):
    tar = tmp_path / "own.tar.gz"
    sha = _tarball(tar, top)
    cache = tmp_path / "cache"
    rc, out, err = fetch(cache, DEM_LAMMPS_TARBALL=str(tar))
    assert rc != 0 and "DEM_LAMMPS_SHA256 is ''" in err, err
    rc, out, err = fetch(cache, DEM_LAMMPS_TARBALL=str(tar), DEM_LAMMPS_SHA256="0" * 64)
    assert rc != 0 and f"has sha256 {sha}, but DEM_LAMMPS_SHA256 is {'0' * 64}" in err, err
    rc, out, err = fetch(cache, DEM_LAMMPS_TARBALL=str(tar), DEM_LAMMPS_SHA256=sha)
    assert rc == 0, err
    assert out == str(cache / f"lammps-sha256-{sha[:12]}")
    assert '"4 Jul 2026"' in open(os.path.join(out, "src", "version.h")).read()
    assert not [n for n in os.listdir(cache) if n.startswith(".unpack")]
