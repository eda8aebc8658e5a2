// ninety_bench: end-to-end throughput of `ninety remesh` (read, index,
// passes, write), with 1 thread and with all threads in the same run, so the
// speedup is a ratio of two measurements taken side by side. Each
// configuration runs several times; medians are reported. Peak resident
// memory comes from the child process's rusage. Prints JSON on stdout.
// With --baseline, a second binary runs in turn with the first (run by run,
// so a noisy machine slows both alike): its medians, the speed ratios and
// whether the two wrote the same bytes are reported too.
//
// usage: ninety_bench [--runs 3] [--data DIR] [--sizes 1000000,5000000]
//                     [--time-limit SEC] [--only NAME] [--cli PATH] [--baseline PATH]
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;
namespace fs = std::filesystem;

namespace {

struct Run {
  double wall = 0;          // seconds, end to end
  double peak_mib = 0;      // peak resident set of the child
  nlohmann::json report;    // the remesh report
};

// Runs a command, returning its wall time and peak memory.
Run spawn_and_measure(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0)
    throw std::runtime_error("cannot start " + args[0]);
  int status = 0;
  struct rusage usage {};
  wait4(pid, &status, 0, &usage);
  posix_spawn_file_actions_destroy(&actions);
  Run r;
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.peak_mib = static_cast<double>(usage.ru_maxrss) / 1024.0;
  if (!WIFEXITED(status) || (WEXITSTATUS(status) != 0 && WEXITSTATUS(status) != 3))
    throw std::runtime_error("failed: " + args[0] + " " + args[1] + " " + args[2]);
  return r;
}

// Whether two files hold the same bytes.
bool same_bytes(const fs::path& a, const fs::path& b) {
  if (fs::file_size(a) != fs::file_size(b)) return false;
  std::ifstream fa(a, std::ios::binary), fb(b, std::ios::binary);
  std::vector<char> ba(1 << 20), bb(1 << 20);
  while (fa && fb) {
    fa.read(ba.data(), static_cast<std::streamsize>(ba.size()));
    fb.read(bb.data(), static_cast<std::streamsize>(bb.size()));
    if (fa.gcount() != fb.gcount() || !std::equal(ba.begin(), ba.begin() + fa.gcount(), bb.begin())) return false;
  }
  return true;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : (v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
}

std::string arg(int argc, char** argv, const std::string& name, const std::string& fallback) {
  for (int i = 1; i + 1 < argc; ++i)
    if (name == argv[i]) return argv[i + 1];
  return fallback;
}

}  // namespace

int main(int argc, char** argv) {
  // Every option takes a value; anything else is a mistake worth saying so
  // (a typo must not start an hour of benchmarks with the defaults).
  const std::vector<std::string> known{"--runs", "--data", "--sizes", "--time-limit", "--only", "--cli", "--baseline"};
  for (int i = 1; i < argc; i += 2)
    if (std::find(known.begin(), known.end(), argv[i]) == known.end() || i + 1 >= argc) {
      std::fprintf(stderr,
                   "usage: ninety_bench [--runs 3] [--data DIR] [--sizes 1000000,5000000] [--time-limit SEC] "
                   "[--only NAME] [--cli PATH] [--baseline PATH]\n%s: %s\n",
                   argv[0], i + 1 >= argc && std::find(known.begin(), known.end(), argv[i]) != known.end()
                                ? ("option " + std::string(argv[i]) + " needs a value").c_str()
                                : ("unknown option " + std::string(argv[i])).c_str());
      return 2;
    }
  const int runs = std::stoi(arg(argc, argv, "--runs", "3"));
  const std::string data = arg(argc, argv, "--data", "../shared/data/meshimp");
  const std::string sizes = arg(argc, argv, "--sizes", "1000000,5000000");
  const std::string limit = arg(argc, argv, "--time-limit", "300");
  const std::string only = arg(argc, argv, "--only", "");
  const std::string cli = arg(argc, argv, "--cli", (fs::path(argv[0]).parent_path() / "ninety").string());
  const std::string baseline = arg(argc, argv, "--baseline", "");
  if (!baseline.empty() && !fs::exists(baseline)) {
    std::fprintf(stderr, "%s: --baseline %s: no such file\n", argv[0], baseline.c_str());
    return 2;
  }
  const unsigned all = std::max(1u, std::thread::hardware_concurrency());
  const fs::path tmp = fs::temp_directory_path() / ("ninety-bench-" + std::to_string(getpid()));
  fs::create_directories(tmp);

  std::vector<std::pair<std::string, std::string>> meshes;  // name, path
  if (fs::is_directory(data))
    for (const auto& e : fs::directory_iterator(data))
      if (e.path().extension() == ".obj") meshes.emplace_back(e.path().stem().string(), e.path().string());
  std::sort(meshes.begin(), meshes.end());
  // Generated inputs: a marching-cubes sphere and a jittered subdivision of dr_kiss.
  std::stringstream list(sizes);
  for (std::string s; std::getline(list, s, ',');) {
    if (s.empty()) continue;
    const std::string mc = (tmp / ("mc_sphere_" + s + ".ply")).string();
    spawn_and_measure({cli, "gen", "sphere", "--size", s, "-o", mc});
    meshes.emplace_back("mc_sphere_" + s, mc);
    const std::string kiss = data + "/dr_kiss.obj";
    if (fs::exists(kiss)) {
      const std::string sub = (tmp / ("dr_kiss_subdiv_" + s + ".ply")).string();
      spawn_and_measure({cli, "gen", "subdivide", "--input", kiss, "--size", s, "--jitter", "0.05", "-o", sub});
      meshes.emplace_back("dr_kiss_subdiv_" + s, sub);
    }
  }

  nlohmann::json out;
  out["threads_all"] = all;
  out["runs"] = runs;
  double sum1 = 0, sum_all = 0;
  for (const auto& [name, path] : meshes) {
    if (!only.empty() && name.find(only) == std::string::npos) continue;
    nlohmann::json entry;
    entry["mesh"] = name;
    for (unsigned threads : {1u, all}) {
      // The binary under test, then the baseline (if any), run by run.
      std::vector<std::string> binaries{cli};
      if (!baseline.empty()) binaries.push_back(baseline);
      std::vector<std::vector<double>> wall(binaries.size()), mem(binaries.size());
      std::vector<nlohmann::json> report(binaries.size());
      for (int r = 0; r < runs; ++r)
        for (std::size_t b = 0; b < binaries.size(); ++b) {
          const std::string o = (tmp / ("out" + std::to_string(b) + ".ply")).string();
          const std::string rep = (tmp / "report.json").string();
          Run run = spawn_and_measure({binaries[b], "remesh", path, "-o", o, "--report", rep, "--quiet", "--threads",
                                       std::to_string(threads), "--time-limit", limit});
          std::ifstream in(rep);
          report[b] = nlohmann::json::parse(in);
          wall[b].push_back(run.wall);
          mem[b].push_back(run.peak_mib);
        }
      auto measured = [&](std::size_t b) {
        const double faces = report[b]["faces_in"].get<double>();
        const double w = median(wall[b]);
        return nlohmann::json{{"threads", threads},
                              {"seconds_end_to_end", w},
                              {"seconds_engine", report[b]["seconds"]},
                              {"input_triangles_per_second", faces / w},
                              {"passes", report[b]["passes"]},
                              {"obtuse_in", report[b]["obtuse_in"]},
                              {"obtuse_out", report[b]["obtuse_out"]},
                              {"stop_reason", report[b]["stop_reason"]},
                              {"peak_resident_mib", median(mem[b])},
                              {"bytes_per_input_triangle", median(mem[b]) * 1048576.0 / faces}};
      };
      const char* key = threads == 1 ? "one_thread" : "all_threads";
      entry[key] = measured(0);
      if (!baseline.empty()) {
        entry["baseline"][key] = measured(1);
        // Above 1: the binary under test is faster.
        entry[std::string("speed_ratio_") + key] = median(wall[1]) / median(wall[0]);
        const bool same = same_bytes(tmp / "out0.ply", tmp / "out1.ply");
        entry["same_output"] = entry.value("same_output", true) && same;
      }
      // The reference's comparison: the 19 data-set meshes other than gargoyle.
      const double w = median(wall[0]);
      const bool dataset = name.rfind("mc_", 0) != 0 && name.find("subdiv") == std::string::npos;
      if (dataset && name != "gargoyle") (threads == 1 ? sum1 : sum_all) += w;
    }
    entry["speedup"] = entry["one_thread"]["seconds_end_to_end"].get<double>() /
                       entry["all_threads"]["seconds_end_to_end"].get<double>();
    std::fprintf(stderr, "%-28s %9.0f tri/s (1 thread) %9.0f tri/s (%u threads)  speedup %.2f  %6.0f MiB",
                 name.c_str(), entry["one_thread"]["input_triangles_per_second"].get<double>(),
                 entry["all_threads"]["input_triangles_per_second"].get<double>(), all, entry["speedup"].get<double>(),
                 entry["all_threads"]["peak_resident_mib"].get<double>());
    if (!baseline.empty())
      std::fprintf(stderr, "  vs baseline x%.2f (1 thread) x%.2f (%u threads)%s",
                   entry["speed_ratio_one_thread"].get<double>(), entry["speed_ratio_all_threads"].get<double>(), all,
                   entry["same_output"].get<bool>() ? ", same output" : ", OUTPUT DIFFERS");
    std::fprintf(stderr, "\n");
    out["meshes"].push_back(entry);
  }
  out["dataset_without_gargoyle_seconds_one_thread"] = sum1;
  out["dataset_without_gargoyle_seconds_all_threads"] = sum_all;
  std::printf("%s\n", out.dump(1).c_str());
  fs::remove_all(tmp);
  return 0;
}
