// Policy files (see policy_file.h).
#include "rl/policy_file.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "mesh/input_error.h"
#include "rl/features.h"

namespace ninety::rl {

namespace {
constexpr const char* kFormat = "ninety-policy";
constexpr int kVersion = 1;
}  // namespace

std::string policy_to_json(const Policy& policy) {
  nlohmann::json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["algorithm"] = policy.algorithm;
  j["output_kind"] = policy.output_kind;
  j["features"] = policy.features;
  j["layer_sizes"] = policy.net.sizes();
  j["activation"] = "tanh";
  const Vector& p = policy.net.parameters();
  j["parameters"] = std::vector<double>(p.data(), p.data() + p.size());
  return j.dump(1) + "\n";
}

Policy policy_from_json(const std::string& text, const std::string& source) {
  auto fail = [&](const std::string& what) { return InputError("policy file " + source + ": " + what); };
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw fail(std::string("not valid JSON (") + e.what() + ")");
  }
  try {
    if (!j.is_object() || j.value("format", "") != kFormat)
      throw fail("not a ninety policy (\"format\" is not \"ninety-policy\")");
    if (j.at("version").get<int>() != kVersion)
      throw fail("version " + j.at("version").dump() + " is not supported (this build reads version 1)");
    Policy p;
    p.algorithm = j.at("algorithm").get<std::string>();
    p.output_kind = j.at("output_kind").get<std::string>();
    if (p.output_kind != "q" && p.output_kind != "actor") throw fail("output_kind must be \"q\" or \"actor\"");
    p.features = j.at("features").get<std::vector<std::string>>();
    if (p.features != StateFeatures::names())
      throw fail("its features do not match the ones this build computes (" +
                 std::to_string(StateFeatures::kSize) + " features, see rl/features.h)");
    if (j.value("activation", "") != "tanh") throw fail("activation must be \"tanh\"");
    const auto sizes = j.at("layer_sizes").get<std::vector<int>>();
    if (sizes.size() < 2 || sizes.front() != StateFeatures::kSize || sizes.back() != kOperatorCount)
      throw fail("layer_sizes must go from " + std::to_string(StateFeatures::kSize) + " features to " +
                 std::to_string(kOperatorCount) + " operators");
    for (int s : sizes)
      if (s <= 0 || s > 4096) throw fail("layer size " + std::to_string(s) + " is out of range");
    p.net = Mlp(sizes, 0);
    const auto params = j.at("parameters").get<std::vector<double>>();
    if (static_cast<Eigen::Index>(params.size()) != p.net.parameter_count())
      throw fail("has " + std::to_string(params.size()) + " parameters, its layer sizes need " +
                 std::to_string(p.net.parameter_count()));
    for (std::size_t i = 0; i < params.size(); ++i) {
      if (!std::isfinite(params[i])) throw fail("parameter " + std::to_string(i) + " is not finite");
      p.net.parameters()[static_cast<Eigen::Index>(i)] = params[i];
    }
    return p;
  } catch (const nlohmann::json::exception& e) {
    throw fail(std::string("missing or mistyped field (") + e.what() + ")");
  }
}

void save_policy(const std::string& path, const Policy& policy) {
  // Write beside the target and rename, so a reader never sees half a file.
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError("cannot write policy file " + path);
    out << policy_to_json(policy);
    if (!out.flush()) throw InputError("cannot write policy file " + path);
  }
  std::filesystem::rename(tmp, path);
}

Policy load_policy(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(std::filesystem::exists(path) ? "cannot read policy file " + path
                                                   : "policy file " + path + " does not exist");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return policy_from_json(text.str(), path);
}

}  // namespace ninety::rl
