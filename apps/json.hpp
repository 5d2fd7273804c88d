#pragma once
// A flat JSON object printed with full double precision (%.17g): the machine-readable output of
// the subcommands' --json flag.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace tonerdem::cli {

class JsonObject {
 public:
  JsonObject& add(const std::string& key, double v) {
    char buf[40];
    if (std::isfinite(v))
      std::snprintf(buf, sizeof buf, "%.17g", v);
    else
      std::snprintf(buf, sizeof buf, "null");
    return raw(key, buf);
  }
  JsonObject& add(const std::string& key, long v) { return raw(key, std::to_string(v)); }
  JsonObject& add(const std::string& key, const std::string& v) {
    std::string quoted = "\"";
    for (char c : v) {
      if (c == '"' || c == '\\') quoted += '\\';
      quoted += c;
    }
    return raw(key, quoted + "\"");
  }
  JsonObject& add(const std::string& key, const std::vector<double>& v) {
    std::string list = "[";
    for (std::size_t i = 0; i < v.size(); ++i) {
      char buf[40];
      std::snprintf(buf, sizeof buf, std::isfinite(v[i]) ? "%.17g" : "null", v[i]);
      list += (i ? ", " : "") + std::string(buf);
    }
    return raw(key, list + "]");
  }
  /// true or false (a separate name: an add(bool) overload would make add(key, int) ambiguous).
  JsonObject& add_bool(const std::string& key, bool v) { return raw(key, v ? "true" : "false"); }
  std::string str() const { return "{" + body_ + "}"; }

 private:
  JsonObject& raw(const std::string& key, const std::string& value) {
    if (!body_.empty()) body_ += ", ";
    body_ += "\"" + key + "\": " + value;
    return *this;
  }
  std::string body_;
};

}  // namespace tonerdem::cli
