// LAMMPS data file for atom_style bpm/sphere (units si). Atoms lines, per
// AtomVecBPMSphere::fields_data_atom = id molecule type radius(diameter in the file) rmass
// (density in the file) x:  "atom-ID molecule-ID atom-type diameter density x y z".
// No bonds: links are created in LAMMPS (read_data ... extra/bond/per/atom N extra/bond/types M
// reserves room for them).
#pragma once
#include <string>
#include <vector>

namespace dem_specimen {

struct Atom {
  double x, y, z;
  double radius;   // [m]
  double density;  // [kg/m^3]
  int type;
  long molecule;  // 0: concrete; bar number for rebar DEs
};

struct DataHeader {
  std::string title;  // first line (LAMMPS ignores it)
  double lo[3], hi[3];
  int atom_types;
};

// IDs are 1..N in the order given. Numbers are written in shortest round-trip form, so
// the file is exact and identical for identical input. Throws std::runtime_error on I/O errors.
void write_data_file(const std::string& path, const DataHeader& h, const std::vector<Atom>& atoms);

}  // namespace dem_specimen
