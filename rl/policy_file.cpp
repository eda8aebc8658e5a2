// Policy files (see policy_file.h).
#include "rl/policy_file.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "mesh/input_error.h"
#include "rl/features.h"

namespace ninety::rl {

namespace {
constexpr int kVersion = 1;

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(std::filesystem::exists(path) ? "cannot read policy file " + path
                                                   : "policy file " + path + " does not exist");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}
}  // namespace

const PolicyKind& global_policy_kind() {
  static const PolicyKind kind{"ninety-policy", StateFeatures::names(), {"q", "actor"}, kOperatorCount};
  return kind;
}

std::string policy_to_json(const Policy& policy, const PolicyKind& kind) {
  nlohmann::json j;
  j["format"] = kind.format;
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

Policy policy_from_json(const std::string& text, const std::string& source, const PolicyKind& kind) {
  auto fail = [&](const std::string& what) { return InputError("policy file " + source + ": " + what); };
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw fail(std::string("not valid JSON (") + e.what() + ")");
  }
  try {
    if (!j.is_object() || j.value("format", "") != kind.format)
      throw fail("not a ninety policy (\"format\" is not \"" + kind.format + "\")");
    if (j.at("version").get<int>() != kVersion)
      throw fail("version " + j.at("version").dump() + " is not supported (this build reads version 1)");
    Policy p;
    p.algorithm = j.at("algorithm").get<std::string>();
    p.output_kind = j.at("output_kind").get<std::string>();
    if (std::find(kind.output_kinds.begin(), kind.output_kinds.end(), p.output_kind) == kind.output_kinds.end()) {
      std::string list;
      for (const auto& k : kind.output_kinds) list += (list.empty() ? "\"" : " or \"") + k + "\"";
      throw fail("output_kind must be " + list);
    }
    const int inputs = static_cast<int>(kind.features.size());
    p.features = j.at("features").get<std::vector<std::string>>();
    if (p.features != kind.features)
      throw fail("its features do not match the ones this build computes (" + std::to_string(inputs) +
                 " features, see rl/" + (kind.format == "ninety-policy" ? "features.h" : "patch_features.h") + ")");
    if (j.value("activation", "") != "tanh") throw fail("activation must be \"tanh\"");
    const auto sizes = j.at("layer_sizes").get<std::vector<int>>();
    if (sizes.size() < 2 || sizes.front() != inputs || sizes.back() != kind.outputs)
      throw fail("layer_sizes must go from " + std::to_string(inputs) + " features to " +
                 std::to_string(kind.outputs) + " operators");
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

void save_policy(const std::string& path, const Policy& policy, const PolicyKind& kind) {
  // Write beside the target and rename, so a reader never sees half a file.
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError("cannot write policy file " + path);
    out << policy_to_json(policy, kind);
    if (!out.flush()) throw InputError("cannot write policy file " + path);
  }
  std::filesystem::rename(tmp, path);
}

Policy load_policy(const std::string& path, const PolicyKind& kind) {
  return policy_from_json(read_text(path), path, kind);
}

std::string policy_format(const std::string& path) {
  const nlohmann::json j = nlohmann::json::parse(read_text(path), nullptr, false);
  if (!j.is_object() || !j.contains("format") || !j["format"].is_string()) return "";
  return j["format"].get<std::string>();
}

}  // namespace ninety::rl
