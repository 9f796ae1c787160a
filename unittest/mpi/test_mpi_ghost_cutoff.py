"""Cross-rank links need ghosts out to the longest link: too small a ghost cutoff is a clear
error naming the length needed (create_links, and the link style at the start of a run)."""
import os
import subprocess

import pytest
from demtest import EXAMPLES, LMP, MPIEXEC

SCRIPT = f"""
variable nx index 8
variable ny index 8
variable nz index 8
variable a index 0.01
variable seed index 3
include {EXAMPLES}/common/block.in
include {EXAMPLES}/common/concrete.in
"""


def run2(tmp_path, text):
    inp = tmp_path / "in.cut"
    inp.write_text(text)
    p = subprocess.run(MPIEXEC + ["-np", "2", LMP, "-in", str(inp), "-log", "none", "-nocite"],
                       capture_output=True, text=True, cwd=tmp_path, timeout=300)
    return p.returncode, p.stdout + p.stderr


def test_create_links_needs_ghost_cutoff(tmp_path):
    rc, out = run2(tmp_path, SCRIPT + "comm_modify vel yes cutoff 0.005\ncreate_links all all gamma 1.3 link * * 1\n")
    assert rc != 0
    assert "create_links: links may reach" in out and "use comm_modify cutoff" in out


def test_run_needs_ghost_cutoff(tmp_path):
    rc, out = run2(tmp_path, SCRIPT + "create_links all all gamma 1.3 link * * 1\n"
                   "comm_modify vel yes cutoff 0.006\nfix 1 all nve/sphere\nrun 10\n")
    assert rc != 0
    assert "does not fit in the ghost cutoff" in out and "use comm_modify cutoff" in out
