"""The Python side as a user meets it: the lammps module sees the DEMCONCRETE styles, dem/info
reports the build, and the demconcrete package imports."""
import subprocess

from demtest import LMP, new_lammps


def test_styles_visible_from_python():
    lmp = new_lammps()
    assert lmp.has_style("bond", "dem/concrete")
    assert lmp.has_style("pair", "dem/contact")
    assert lmp.has_style("fix", "dem/timestep")
    assert lmp.has_style("fix", "dem/damping")
    assert lmp.has_style("compute", "dem/links")
    assert lmp.has_style("command", "create_links")
    lmp.close()


def test_lmp_help_lists_styles():
    out = subprocess.run([LMP, "-h"], capture_output=True, text=True).stdout
    for style in ("dem/concrete", "dem/contact", "dem/timestep", "dem/info", "create_links"):
        assert style in out


def test_dem_info_reports_build():
    out = subprocess.run([LMP, "-log", "none"], input="dem/info\n", capture_output=True, text=True).stdout
    assert "DEMCONCRETE version 0.1.0" in out
    assert "CUDA support:" in out
    assert "bond dem/concrete" in out


def test_demconcrete_package_imports():
    import demconcrete
    assert demconcrete.__version__ == "0.1.0"
