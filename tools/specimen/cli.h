// The dem_specimen command: parse, generate, analyse, write, print a summary.
#pragma once
#include <ostream>
#include <string>
#include <vector>

namespace dem_specimen {

// args without the program name; returns the exit status (0 ok, 1 failure, 2 bad arguments)
int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace dem_specimen
