// JSON form of RemeshReport (see report_json.h).
#include "report_json.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "mesh/input_error.h"

namespace ninety::cli {

nlohmann::json report_to_json(const RemeshReport& r) {
  nlohmann::json j;
  j["vertices_in"] = r.in.vertices;
  j["faces_in"] = r.in.faces;
  j["obtuse_in"] = r.in.obtuse;
  j["min_angle_in"] = r.in.min_angle;
  j["max_angle_in"] = r.in.max_angle;
  j["vertices_out"] = r.out.vertices;
  j["faces_out"] = r.out.faces;
  j["obtuse_out"] = r.out.obtuse;
  j["min_angle_out"] = r.out.min_angle;
  j["max_angle_out"] = r.out.max_angle;
  j["passes"] = r.passes;
  j["operator_passes"] = r.operator_passes;
  j["seconds"] = r.seconds;
  j["stop_reason"] = r.stop_reason;
  j["interrupted"] = r.stop_reason == "interrupted";
  j["max_angle_bound"] = r.max_angle_bound;
  j["min_angle_bound"] = r.min_angle_bound;
  j["darts"] = r.darts;
  j["smoothing_moves"] = r.smoothing_moves;
  j["sliver_collapses"] = r.sliver_collapses;
  j["rigid_flips"] = r.rigid_flips;
  j["feature_edges"] = r.feature_edges;
  j["feature_vertices"] = r.feature_vertices;
  nlohmann::json ops;
  for (int i = 0; i < kOperatorCount; ++i)
    ops[operator_name(static_cast<Operator>(i))] = {{"attempts", r.operators[i].attempts},
                                                    {"successes", r.operators[i].successes}};
  j["operators"] = ops;
  return j;
}

void write_text_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw InputError(path + ": cannot write: cannot create a file in that directory");
  bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  ok = (std::fflush(f) == 0) && ok;
  ok = (::fsync(::fileno(f)) == 0) && ok;
  ok = (std::fclose(f) == 0) && ok;
  if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw InputError(path + ": cannot write the file");
  }
}

}  // namespace ninety::cli
