// Minimal JSON writer for the report: nested objects/arrays, numbers in shortest round-trip form.
#pragma once
#include <string>
#include <vector>

namespace dem_specimen {

class Json {
 public:
  Json& begin_object(const char* key = nullptr);
  Json& end_object();
  Json& begin_array(const char* key = nullptr);
  Json& end_array();
  Json& value(const char* key, double v);  // non-finite numbers become null
  Json& value(const char* key, long v);
  Json& value(const char* key, int v) { return value(key, static_cast<long>(v)); }
  Json& value(const char* key, bool v);
  Json& value(const char* key, const std::string& v);
  Json& value(const char* key, const char* v) { return value(key, std::string(v)); }
  Json& null(const char* key);
  Json& array(const char* key, const double* v, int n);
  const std::string& str() const { return s_; }

 private:
  void item(const char* key);
  void indent();
  std::string s_;
  std::vector<bool> first_;  // per open container: nothing written yet
};

std::string json_number(double v);

}  // namespace dem_specimen
