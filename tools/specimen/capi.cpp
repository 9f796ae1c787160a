#include "capi.h"

#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cli.h"

namespace {
thread_local std::string g_error;

int run(const std::vector<std::string>& args) {
  std::ostringstream err;
  const int rc = dem_specimen::run_cli(args, std::cout, err);
  g_error = err.str();
  while (!g_error.empty() && g_error.back() == '\n') g_error.pop_back();
  if (rc != 0 && g_error.empty()) g_error = "failed";
  std::cout.flush();
  return rc;
}
}  // namespace

extern "C" int dem_specimen_run(int argc, const char* const* argv) {
  std::vector<std::string> args;
  for (int i = 0; i < argc; ++i) args.emplace_back(argv[i] ? argv[i] : "");
  return run(args);
}

extern "C" int dem_specimen_run_line(const char* line) {
  std::vector<std::string> args;
  std::istringstream is(line ? line : "");
  for (std::string w; is >> w;) args.push_back(w);
  return run(args);
}

extern "C" const char* dem_specimen_last_error(void) { return g_error.c_str(); }
