// Arguments: a small command-line parser. Every mistake becomes an
// InputError naming the option and what is wrong (exit code 2).
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace ninety::cli {

class Arguments {
 public:
  // `flags` take no value; every other "--name" takes one.
  Arguments(int argc, char** argv, int first, const std::vector<std::string>& valued,
            const std::vector<std::string>& flags);
  const std::vector<std::string>& positional() const { return positional_; }
  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::string text(const std::string& name, const std::string& fallback) const;
  double number(const std::string& name, double fallback, double lo, double hi) const;
  int64_t integer(const std::string& name, int64_t fallback, int64_t lo, int64_t hi) const;
  uint64_t unsigned_integer(const std::string& name, uint64_t fallback) const;

 private:
  std::map<std::string, std::string> values_;
  std::vector<std::string> positional_;
};

}  // namespace ninety::cli
