// The command-line parser (see arguments.h): CLI11 reads the command line,
// and the values are converted and range-checked here, so that the numbers
// read and the messages are those of the hand-written parser before it
// (CLI11's own conversions take "010" as octal and go through long double).
#include "arguments.h"

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <utility>

#include "mesh/input_error.h"

namespace ninety::cli {

namespace {

// "--name" of a spec "-o,--name" or "--name".
std::string long_name(const std::string& spec) { return spec.substr(spec.rfind("--")); }

double parse_number(const std::string& name, const std::string& text, double lo, double hi) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno != 0 || !std::isfinite(v))
    throw InputError("option " + name + ": '" + text + "' is not a number");
  if (v < lo || v > hi)
    throw InputError("option " + name + ": " + text + " is outside [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]");
  return v;
}

int64_t parse_integer(const std::string& name, const std::string& text, int64_t lo, int64_t hi) {
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0) throw InputError("option " + name + ": '" + text + "' is not an integer");
  if (v < lo || v > hi)
    throw InputError("option " + name + ": " + text + " is outside [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]");
  return v;
}

uint64_t parse_unsigned(const std::string& name, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || text[0] == '-' || *end != '\0' || errno != 0)
    throw InputError("option " + name + ": '" + text + "' is not a non-negative integer");
  return v;
}

std::string shortest(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// "HELP (RANGE, default DEFAULT)".
std::string described(const std::string& help, const std::string& range, const std::string& fallback) {
  std::string notes = range;
  if (!fallback.empty()) notes += (notes.empty() ? "" : ", ") + std::string("default ") + fallback;
  return notes.empty() ? help : help + " (" + notes + ")";
}

// The usage line is the command's own ("ninety remesh IN -o OUT [OPTIONS]").
class UsageFormatter : public CLI::Formatter {
 public:
  explicit UsageFormatter(std::string usage) : usage_(std::move(usage)) {}
  std::string make_usage(const CLI::App*, std::string name) const override {
    return "Usage: " + name + " " + usage_ + "\n";
  }

 private:
  std::string usage_;
};

void add_valued(CLI::App& app, const std::string& spec, const std::string& type, const std::string& help,
                std::function<void(const std::string&)> set) {
  app.add_option_function<std::string>(spec, std::move(set), help)->type_name(type);
}

}  // namespace

Arguments::Arguments(const std::string& command, const std::string& description, const std::string& usage)
    : app_(std::make_unique<CLI::App>(description, "ninety " + command)) {
  app_->formatter(std::make_shared<UsageFormatter>(usage));
  app_->get_formatter()->column_width(32);
  app_->set_help_flag("-h,--help", "print this help and exit");
  // Unknown options are refused below, in today's words; extra positionals
  // are the command's to count.
  app_->allow_extras();
  // Given twice, an option takes the last value.
  app_->option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

Arguments::~Arguments() = default;

void Arguments::positional(const std::string& name, const std::string& help, bool repeated) {
  CLI::Option* option = app_->add_option(name, help)->type_name("");
  if (repeated) option->expected(-1)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

void Arguments::text(const std::string& spec, std::string& value, const std::string& type, const std::string& help) {
  add_valued(*app_, spec, type, described(help, "", value), [&value](const std::string& text) { value = text; });
}

void Arguments::number(const std::string& spec, double& value, double lo, double hi, const std::string& type,
                       const std::string& help) {
  const std::string name = long_name(spec);
  add_valued(*app_, spec, type, described(help, shortest(lo) + ".." + shortest(hi), shortest(value)),
             [&value, name, lo, hi](const std::string& text) { value = parse_number(name, text, lo, hi); });
}

void Arguments::number_or_auto(const std::string& spec, double& value, double lo, double hi, const std::string& help) {
  const std::string name = long_name(spec);
  value = -1.0;
  add_valued(*app_, spec, "DEG|auto", described(help, shortest(lo) + ".." + shortest(hi) + " or auto", "auto"),
             [&value, name, lo, hi](const std::string& text) {
               value = text == "auto" ? -1.0 : parse_number(name, text, lo, hi);
             });
}

void Arguments::integer(const std::string& spec, int64_t& value, int64_t lo, int64_t hi, const std::string& help) {
  const std::string name = long_name(spec);
  add_valued(*app_, spec, "N", described(help, std::to_string(lo) + ".." + std::to_string(hi), std::to_string(value)),
             [&value, name, lo, hi](const std::string& text) { value = parse_integer(name, text, lo, hi); });
}

void Arguments::integer(const std::string& spec, int& value, int64_t lo, int64_t hi, const std::string& help) {
  const std::string name = long_name(spec);
  add_valued(*app_, spec, "N", described(help, std::to_string(lo) + ".." + std::to_string(hi), std::to_string(value)),
             [&value, name, lo, hi](const std::string& text) {
               value = static_cast<int>(parse_integer(name, text, lo, hi));
             });
}

void Arguments::unsigned_integer(const std::string& spec, uint64_t& value, const std::string& help) {
  const std::string name = long_name(spec);
  add_valued(*app_, spec, "N", described(help, "", std::to_string(value)),
             [&value, name](const std::string& text) { value = parse_unsigned(name, text); });
}

void Arguments::flag(const std::string& spec, bool& value, const std::string& help) {
  app_->add_flag(spec, value, help);
}

bool Arguments::parse(int argc, char** argv) {
  std::vector<std::string> args;
  for (int i = argc - 1; i >= 2; --i) args.emplace_back(argv[i]);  // CLI11 takes them reversed
  try {
    app_->parse(args);
  } catch (const CLI::CallForHelp&) {
    std::fputs(app_->help().c_str(), stdout);
    return false;
  } catch (const CLI::ArgumentMismatch& e) {
    // An option without its value: "--name: 1 required TYPE missing".
    const std::string what = e.what();
    for (const CLI::Option* option : app_->get_options()) {
      const std::string name = option->get_name();
      if (name.empty() || what.compare(0, name.size() + 1, name + ":") != 0) continue;
      if (name == "--output") throw InputError("option -o needs a file name");
      throw InputError("option " + name + " needs a value");
    }
    throw InputError(what);
  } catch (const CLI::ParseError& e) {
    throw InputError(e.what());
  }
  for (const CLI::Option* option : app_->get_options())
    if (option->get_positional())
      for (const std::string& value : option->results()) positional_.push_back(value);
  const std::vector<std::string> rest = app_->remaining();
  for (const std::string& a : rest)
    if (a.size() > 2 && a.compare(0, 2, "--") == 0) throw InputError("unknown option " + a.substr(0, a.find('=')));
  positional_.insert(positional_.end(), rest.begin(), rest.end());
  return true;
}

bool Arguments::given(const std::string& name) const { return app_->count(name) > 0; }

}  // namespace ninety::cli
