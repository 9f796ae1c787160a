// Shared helpers for the specimen tests.
#pragma once
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "options.h"
#include "specimen.h"

namespace spec_test {

inline std::vector<std::string> split(const std::string& s) {
  std::istringstream is(s);
  std::vector<std::string> v;
  for (std::string w; is >> w;) v.push_back(w);
  return v;
}

inline dem_specimen::Options options(const std::string& args) {
  return dem_specimen::parse_options(split(args));
}

inline std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream os;
  os << f.rdbuf();
  return os.str();
}

// a file name in the working directory, unique per test
inline std::string temp_name(const std::string& stem) { return "specimen_test_" + stem; }

}  // namespace spec_test
