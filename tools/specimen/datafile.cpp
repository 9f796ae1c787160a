#include "datafile.h"

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace dem_specimen {

namespace {

// small append-only text buffer with shortest round-trip number formatting
class Out {
 public:
  explicit Out(std::FILE* f) : f_(f) { buf_.reset(new char[kSize]); }
  ~Out() { flush(); }
  void put(const char* s) { put(s, std::strlen(s)); }
  void put(const char* s, std::size_t n) {
    room(n);
    std::memcpy(buf_.get() + len_, s, n);
    len_ += n;
  }
  void put(const std::string& s) { put(s.data(), s.size()); }
  void num(double v) {
    room(32);
    auto r = std::to_chars(buf_.get() + len_, buf_.get() + len_ + 32, v);
    len_ = r.ptr - buf_.get();
  }
  void num(long v) {
    room(24);
    auto r = std::to_chars(buf_.get() + len_, buf_.get() + len_ + 24, v);
    len_ = r.ptr - buf_.get();
  }
  void flush() {
    if (len_ && std::fwrite(buf_.get(), 1, len_, f_) != len_) ok_ = false;
    len_ = 0;
  }
  bool ok() const { return ok_; }

 private:
  static constexpr std::size_t kSize = 1 << 20;
  void room(std::size_t n) {
    if (len_ + n > kSize) flush();
  }
  std::FILE* f_;
  std::unique_ptr<char[]> buf_;
  std::size_t len_ = 0;
  bool ok_ = true;
};

}  // namespace

void write_data_file(const std::string& path, const DataHeader& h, const std::vector<Atom>& atoms) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
  bool ok;
  {
    Out o(f);
    o.put(h.title);
    o.put("\n\n");
    o.num(static_cast<long>(atoms.size()));
    o.put(" atoms\n");
    o.num(static_cast<long>(h.atom_types));
    o.put(" atom types\n\n");
    const char* ax[3] = {" xlo xhi\n", " ylo yhi\n", " zlo zhi\n"};
    for (int d = 0; d < 3; ++d) {
      o.num(h.lo[d]);
      o.put(" ");
      o.num(h.hi[d]);
      o.put(ax[d]);
    }
    o.put("\nAtoms # bpm/sphere\n\n");
    long id = 0;
    for (const Atom& a : atoms) {
      o.num(++id);
      o.put(" ");
      o.num(a.molecule);
      o.put(" ");
      o.num(static_cast<long>(a.type));
      o.put(" ");
      o.num(2 * a.radius);
      o.put(" ");
      o.num(a.density);
      o.put(" ");
      o.num(a.x);
      o.put(" ");
      o.num(a.y);
      o.put(" ");
      o.num(a.z);
      o.put("\n");
    }
    o.flush();
    ok = o.ok();
  }
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error("error while writing '" + path + "'");
}

}  // namespace dem_specimen
