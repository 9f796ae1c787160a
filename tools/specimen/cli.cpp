#include "cli.h"

#include <chrono>
#include <cstdio>

#include "specimen.h"

namespace dem_specimen {

namespace {

std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

std::string links(const LinkStats& l) {
  return (l.n_interior ? fmt("%.3f bulk, ", l.bulk) : std::string("(no interior DE) ")) +
         fmt("%.3f overall", l.overall);
}

void summary(std::ostream& out, const Specimen& s, const SpecimenStats& st, const Options& o,
             double t_pack, double t_total) {
  const double rm = st.radius.mean;
  out << "dem_specimen: " << s.concrete.size() << " concrete + " << s.steel.size()
      << " steel DEs in a " << o.shape << " -> " << o.out << "\n";
  out << fmt("  radius: min %.6g  max %.6g", st.radius.min, st.radius.max)
      << fmt("  mean %.6g  std %.4g\n", rm, st.radius.stddev);
  out << fmt("  solid fraction %.4f (concrete %.4f, interior %.4f)\n", st.phi, st.phi_concrete,
             st.phi_interior);
  out << fmt("  max overlap / Rmean: concrete-concrete %.3g, concrete-steel %.3g",
             st.overlap.max_cc / rm, st.overlap.max_cs / rm)
      << fmt("; wall penetration %.3g\n", st.overlap.max_wall / rm);
  out << "  fabric (" << st.fabric.contacts
      << (st.fabric_all ? " contacts, all DEs" : " interior contacts")
      << ", gap < 0.01 Rmean): eigenvalues"
      << fmt(" %.4f %.4f %.4f", st.fabric.eig[0], st.fabric.eig[1], st.fabric.eig[2])
      << fmt(", anisotropy %.4f\n", st.fabric.anisotropy);
  if (st.has_gamma)
    out << fmt("  gamma %.6g: mean links per DE ", st.at_gamma.gamma) << links(st.at_gamma) << "\n";
  if (st.has_target)
    out << fmt("  target %.4g links (", o.target_links) << (st.target_bulk ? "bulk" : "overall")
        << fmt("): gamma = %.9g -> ", st.chosen_gamma) << links(st.at_chosen) << "\n";
  out << fmt("  concrete density %.6g kg/m^3", st.concrete_density)
      << (st.density_given ? " (given)\n"
                           : fmt(" (= %.6g / %.4f)\n", o.bulk_density, st.phi_concrete));
  for (std::size_t k = 0; k < s.bars.size(); ++k)
    out << "  rebar " << k + 1 << ": " << s.bars[k].count << " DEs (molecule " << k + 1 << ")"
        << fmt(", spacing %.6g, density %.6g", s.bars[k].spacing, s.bars[k].density) << "\n";
  if (!s.packing.converged)
    out << "  note: relaxation hit --max-iterations; " << s.packing.removed_strict
        << " overlapping spheres were removed\n";
  out << fmt("  time: packing %.2f s, total %.2f s (", t_pack, t_total) << s.packing.iterations
      << " iterations)\n";
}

}  // namespace

int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  try {
    const Options o = parse_options(args);
    if (o.help) {
      out << usage_text();
      return 0;
    }
    std::function<void(const std::string&)> log;
    if (o.verbose) log = [&err](const std::string& m) { err << "  " << m << "\n"; };
    const Specimen s = generate(o, log);
    const double t_pack = std::chrono::duration<double>(Clock::now() - t0).count();
    const SpecimenStats st = analyse(s, o);
    write_outputs(s, st, o);
    const double t_total = std::chrono::duration<double>(Clock::now() - t0).count();
    if (!o.quiet) summary(out, s, st, o, t_pack, t_total);
    return 0;
  } catch (const UsageError& e) {
    err << "dem_specimen: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "dem_specimen: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace dem_specimen
