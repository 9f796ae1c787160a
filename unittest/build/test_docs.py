"""The documentation stands alone: doc/ builds to HTML with Sphinx without a single warning
(-W: a broken reference, a bad directive or an unknown page fails it), and no user-facing file
(doc/, README.md, examples/, python/, src/ and lib/ comments) points at files outside the
repository. Reported as skipped (SKIPPED_NO_SPHINX) where Sphinx is not installed
(tools/install_deps.sh installs it)."""
import os
import re
import subprocess
import sys

import pytest

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
# validation.md is doc/validation.md; the design notes of the same name are caught by shared/design
OUTSIDE = re.compile(r"physics\.md|design/validation\.md|architecture\.md|lammps-notes\.md|\.\./shared|shared/design|"
                     r"seed-paper|\.\./reference/")


def _tracked_lines(paths, keep):
    """(file, line number, line) of the text files git tracks under paths for which keep(file)."""
    files = subprocess.run(["git", "-C", REPO, "ls-files", *paths], capture_output=True, text=True).stdout.split()
    for f in files:
        if not keep(f):
            continue
        try:
            text = open(os.path.join(REPO, f), encoding="utf-8").read()
        except (UnicodeDecodeError, FileNotFoundError):
            continue
        for k, line in enumerate(text.splitlines(), 1):
            yield f, k, line


def test_sphinx_html_without_warnings(tmp_path):
    try:
        import sphinx  # noqa: F401
    except ImportError:
        pytest.skip("SKIPPED_NO_SPHINX: sphinx is not installed (python3 -m pip install sphinx)")
    p = subprocess.run([sys.executable, "-m", "sphinx", "-W", "--keep-going", "-q", "-b", "html",
                        os.path.join(REPO, "doc"), str(tmp_path / "html")],
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stdout[-4000:] + p.stderr[-4000:]
    for page in ("index", "model", "coming_from", "bond_dem_concrete", "tutorial_python"):
        assert (tmp_path / "html" / f"{page}.html").exists()
    model = (tmp_path / "html" / "model.html").read_text()
    for ref in ("Hentz", "Rousseau", "Potapov", "Model Code 2010", "Malvar"):
        assert ref in model


def test_no_pointer_outside_the_repository():
    paths = ("doc", "README.md", "examples", "python", "src", "lib", "tools", "bench/*.py", "unittest")
    keep = lambda f: not f.endswith((".png", ".data", ".json", ".xz", ".gz")) and f != "unittest/build/test_docs.py"
    bad = [f"{f}:{k}: {line.strip()[:100]}" for f, k, line in _tracked_lines(paths, keep) if OUTSIDE.search(line)]
    assert not bad, "\n".join(bad)


def test_input_scripts_give_shell_mkdir_no_options():
    # LAMMPS's `shell mkdir` makes every argument a directory (its parents too, like mkdir -p):
    # an option such as -p becomes a directory named "-p" next to the input
    keep = lambda f: os.path.basename(f).startswith("in.") or f.endswith(".in")
    bad = []
    for f, k, line in _tracked_lines(("examples", "unittest", "bench"), keep):
        w = line.split("#")[0].split()
        if w[:2] == ["shell", "mkdir"] and any(a.startswith("-") for a in w[2:]):
            bad.append(f"{f}:{k}: {line.strip()}")
    assert not bad, "\n".join(bad)


def test_user_text_speaks_of_the_software_only():
    # README, doc/ and examples/ describe the software and its physics, not how it was made:
    # no issue or session numbers, no words about the machines lent for its testing
    dev = re.compile(r"\bissues? [0-9]+|\bsessions? [0-9]+|\blent\b|\bleases?\b", re.I)
    keep = lambda f: f.endswith((".md", ".rst", ".txt")) or os.path.basename(f).startswith("in.")
    bad = [f"{f}:{k}: {line.strip()[:100]}" for f, k, line in _tracked_lines(("doc", "README.md", "examples"), keep)
           if dev.search(line)]
    assert not bad, "\n".join(bad)
