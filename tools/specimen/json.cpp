#include "json.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace dem_specimen {

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char b[32];
  auto r = std::to_chars(b, b + sizeof b, v);
  return std::string(b, r.ptr);
}

static std::string quote(const std::string& v) {
  std::string q = "\"";
  for (char ch : v) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      q += '\\';
      q += ch;
    } else if (c < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", c);
      q += b;
    } else {
      q += ch;
    }
  }
  return q + "\"";
}

void Json::indent() { s_.append(2 * first_.size(), ' '); }

void Json::item(const char* key) {
  if (!first_.empty()) {
    if (!first_.back()) s_ += ",";
    first_.back() = false;
    s_ += "\n";
    indent();
  }
  if (key) s_ += quote(key) + ": ";
}

Json& Json::begin_object(const char* key) {
  item(key);
  s_ += "{";
  first_.push_back(true);
  return *this;
}
Json& Json::end_object() {
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty) {
    s_ += "\n";
    indent();
  }
  s_ += "}";
  if (first_.empty()) s_ += "\n";
  return *this;
}
Json& Json::begin_array(const char* key) {
  item(key);
  s_ += "[";
  first_.push_back(true);
  return *this;
}
Json& Json::end_array() {
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty) {
    s_ += "\n";
    indent();
  }
  s_ += "]";
  return *this;
}
Json& Json::value(const char* key, double v) {
  item(key);
  s_ += json_number(v);
  return *this;
}
Json& Json::value(const char* key, long v) {
  item(key);
  s_ += std::to_string(v);
  return *this;
}
Json& Json::value(const char* key, bool v) {
  item(key);
  s_ += v ? "true" : "false";
  return *this;
}
Json& Json::value(const char* key, const std::string& v) {
  item(key);
  s_ += quote(v);
  return *this;
}
Json& Json::null(const char* key) {
  item(key);
  s_ += "null";
  return *this;
}
Json& Json::array(const char* key, const double* v, int n) {
  item(key);
  s_ += "[";
  for (int i = 0; i < n; ++i) s_ += (i ? ", " : "") + json_number(v[i]);
  s_ += "]";
  return *this;
}

}  // namespace dem_specimen
