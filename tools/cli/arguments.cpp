// The command-line parser (see arguments.h).
#include "arguments.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "mesh/input_error.h"

namespace ninety::cli {

Arguments::Arguments(int argc, char** argv, int first, const std::vector<std::string>& valued,
                     const std::vector<std::string>& flags) {
  for (int i = first; i < argc; ++i) {
    std::string a = argv[i];
    if (a.size() > 2 && a.compare(0, 2, "--") == 0) {
      std::string name = a.substr(2), value;
      const auto eq = name.find('=');
      if (eq != std::string::npos) {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
      }
      if (std::find(flags.begin(), flags.end(), name) != flags.end()) {
        values_[name] = "1";
        continue;
      }
      if (std::find(valued.begin(), valued.end(), name) == valued.end())
        throw InputError("unknown option --" + name);
      if (eq == std::string::npos) {
        if (i + 1 >= argc) throw InputError("option --" + name + " needs a value");
        value = argv[++i];
      }
      values_[name] = value;
    } else if (a == "-o") {
      if (i + 1 >= argc) throw InputError("option -o needs a file name");
      values_["output"] = argv[++i];
    } else {
      positional_.push_back(a);
    }
  }
}

std::string Arguments::text(const std::string& name, const std::string& fallback) const {
  auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

double Arguments::number(const std::string& name, double fallback, double lo, double hi) const {
  auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  char* end = nullptr;
  errno = 0;
  double v = std::strtod(it->second.c_str(), &end);
  if (it->second.empty() || *end != '\0' || errno != 0 || !std::isfinite(v))
    throw InputError("option --" + name + ": '" + it->second + "' is not a number");
  if (v < lo || v > hi)
    throw InputError("option --" + name + ": " + it->second + " is outside [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]");
  return v;
}

int64_t Arguments::integer(const std::string& name, int64_t fallback, int64_t lo, int64_t hi) const {
  auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  char* end = nullptr;
  errno = 0;
  long long v = std::strtoll(it->second.c_str(), &end, 10);
  if (it->second.empty() || *end != '\0' || errno != 0)
    throw InputError("option --" + name + ": '" + it->second + "' is not an integer");
  if (v < lo || v > hi)
    throw InputError("option --" + name + ": " + it->second + " is outside [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]");
  return v;
}

uint64_t Arguments::unsigned_integer(const std::string& name, uint64_t fallback) const {
  auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  char* end = nullptr;
  errno = 0;
  unsigned long long v = std::strtoull(it->second.c_str(), &end, 10);
  if (it->second.empty() || it->second[0] == '-' || *end != '\0' || errno != 0)
    throw InputError("option --" + name + ": '" + it->second + "' is not a non-negative integer");
  return v;
}

}  // namespace ninety::cli
