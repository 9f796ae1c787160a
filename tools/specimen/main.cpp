// dem_specimen: dense isotropic polydisperse sphere packings -> LAMMPS data files.
#include <iostream>
#include <string>
#include <vector>

#include "cli.h"

int main(int argc, char** argv) {
  std::ios::sync_with_stdio(false);
  const std::vector<std::string> args(argv + 1, argv + argc);
  return dem_specimen::run_cli(args, std::cout, std::cerr);
}
