// One specimen: concrete packing + rebar chains, its statistics, and the files written.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "datafile.h"
#include "options.h"
#include "packing.h"
#include "rebar.h"
#include "shapes.h"
#include "stats.h"

namespace dem_specimen {

struct Specimen {
  Container container;
  RadiusDistribution radii;
  std::vector<Sphere> concrete, steel;
  std::vector<Bar> bars;
  PackingResult packing;  // .spheres moved into concrete
  double fill = 0;        // solid fraction inserted
};

struct SpecimenStats {
  RadiusStats radius;
  double steel_volume = 0;  // sum of A_s L over the bars (true steel volume)
  double phi = 0;           // all spheres / container volume
  double phi_concrete = 0;  // concrete spheres / (container - steel volume)
  double phi_interior = 0;  // concrete, centres in the interior / interior volume
  double interior_depth = 0;
  OverlapStats overlap;
  Fabric fabric;
  bool fabric_all = false;  // too few interior DEs: fabric over all DEs (walls included)
  bool has_gamma = false;
  LinkStats at_gamma;
  bool has_target = false;
  bool target_bulk = true;  // basis actually used (overall if no interior DE)
  double chosen_gamma = 0;
  LinkStats at_chosen;
  double concrete_density = 0;
  bool density_given = false;
};

// throws UsageError (bad input) or std::runtime_error
Specimen generate(const Options& o, const std::function<void(const std::string&)>& log = {});
SpecimenStats analyse(const Specimen& s, const Options& o);
std::vector<Atom> atoms_of(const Specimen& s, const SpecimenStats& st, const Options& o);
void write_outputs(const Specimen& s, const SpecimenStats& st, const Options& o);
std::string report_json(const Specimen& s, const SpecimenStats& st, const Options& o);

}  // namespace dem_specimen
