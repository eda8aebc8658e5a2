// Arguments: a command's options, on CLI11. Each option is declared with its
// type, range, default and help line, bound to the variable it sets; `--help`
// lists them. Every mistake becomes an InputError naming the option and what
// is wrong (exit code 2), worded as the hand-written parser before it did.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace ninety::cli {

class Arguments {
 public:
  // `command` is the word after `ninety`; `usage` what follows it on the
  // help's usage line ("IN -o OUT [OPTIONS]").
  Arguments(const std::string& command, const std::string& description, const std::string& usage);
  ~Arguments();
  Arguments(const Arguments&) = delete;
  Arguments& operator=(const Arguments&) = delete;

  // The positionals in order; `repeated` takes every one left. More than
  // declared are not refused here: positional() holds them all, and the
  // command says how many it needs.
  void positional(const std::string& name, const std::string& help, bool repeated = false);
  // `spec` is "--name" or "-o,--name"; `value` holds the default.
  void text(const std::string& spec, std::string& value, const std::string& type, const std::string& help);
  void number(const std::string& spec, double& value, double lo, double hi, const std::string& type,
              const std::string& help);
  // A number in [lo, hi] or "auto", which sets -1 (the default).
  void number_or_auto(const std::string& spec, double& value, double lo, double hi, const std::string& help);
  void integer(const std::string& spec, int64_t& value, int64_t lo, int64_t hi, const std::string& help);
  void integer(const std::string& spec, int& value, int64_t lo, int64_t hi, const std::string& help);
  void unsigned_integer(const std::string& spec, uint64_t& value, const std::string& help);
  void flag(const std::string& spec, bool& value, const std::string& help);

  // Parses argv[2...] into the bound variables. False when --help was asked
  // for: the help is on stdout and the command exits 0.
  bool parse(int argc, char** argv);
  const std::vector<std::string>& positional() const { return positional_; }
  // Whether the option (its long name, "--name") was on the command line.
  bool given(const std::string& name) const;

 private:
  std::unique_ptr<CLI::App> app_;
  std::vector<std::string> positional_;
};

}  // namespace ninety::cli
