// SIGINT and SIGTERM stop a running remesh at the next safe point: it writes
// the current mesh (valid, no worse than the input) and a report with
// "interrupted": true, and exits non-zero. `--check` verifies the contract
// after every pass.
#include <catch2/catch.hpp>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "io/read_mesh.h"
#include "quality/contract_check.h"
#include "test_support.h"

using namespace ninety;

namespace {

int run(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Starts `ninety args...` as a child process; returns its pid.
pid_t spawn(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    static std::string cli = NINETY_CLI_PATH;
    argv.push_back(cli.data());
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(cli.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

void interrupt_and_check(int signal_number) {
  const auto dir = test::fresh_temp_dir("signal");
  const std::string in = (dir / "in.ply").string(), out = (dir / "out.ply").string(),
                    report = (dir / "report.json").string();
  REQUIRE(run(std::string(NINETY_CLI_PATH) + " gen sphere --size 200000 -o " + in + " > /dev/null") == 0);
  // An 80-degree bound: a run on a marching-cubes sphere takes minutes at
  // that bound, so the signal always comes in the middle of it (at 90
  // degrees the run had become fast enough to end before the signal).
  const pid_t pid = spawn({"remesh", in, "-o", out, "--report", report, "--quiet", "--threads", "1", "--max-angle", "80"});
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  REQUIRE(kill(pid, signal_number) == 0);
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 3);
  std::ifstream r(report);
  const auto j = nlohmann::json::parse(r);
  CHECK(j["interrupted"] == true);
  CHECK(j["obtuse_out"].get<int64_t>() <= j["obtuse_in"].get<int64_t>());
  // What was written keeps the contract but for the obtuse triangles left.
  const FlatMesh input = read_mesh(in), written = read_mesh(out);
  ContractBounds bounds;
  bounds.max_angle = 80;
  const ContractCheck c = check_contract(input, written, bounds);
  CHECK(c.below_min == 0);
  CHECK(c.max_distance <= 1e-6);
  CHECK(c.above_max == j["obtuse_out"].get<int64_t>());
  std::filesystem::remove_all(dir);
}

}  // namespace

TEST_CASE("cli: SIGINT stops a run at a safe point and writes the mesh so far", "[cli][signals]") {
  interrupt_and_check(SIGINT);
}

TEST_CASE("cli: SIGTERM does the same", "[cli][signals]") { interrupt_and_check(SIGTERM); }

TEST_CASE("cli: --check verifies the contract after every pass", "[cli]") {
  const auto dir = test::fresh_temp_dir("check");
  const std::string out = (dir / "out.obj").string();
  CHECK(run(std::string(NINETY_CLI_PATH) + " remesh " + test::bundled("dr_femur.obj") + " -o " + out +
            " --check --quiet > /dev/null") == 0);
  CHECK(run(std::string(NINETY_CLI_PATH) + " check " + test::bundled("dr_femur.obj") + " " + out + " > /dev/null") == 0);
  std::filesystem::remove_all(dir);
}

TEST_CASE("cli: an input too big for the memory allowed gets a clear error and no crash", "[cli]") {
  const auto dir = test::fresh_temp_dir("oom");
  const std::string in = (dir / "big.ply").string(), out = (dir / "out.ply").string(), err = (dir / "err.txt").string();
  REQUIRE(run(std::string(NINETY_CLI_PATH) + " gen sphere --size 1000000 -o " + in + " > /dev/null") == 0);
  // 400 MB of address space: enough to start, too little for a 1M-triangle run.
  const int code = run("sh -c 'ulimit -v 400000; exec " + std::string(NINETY_CLI_PATH) + " remesh " + in + " -o " + out +
                       " --quiet' 2> " + err);
  CHECK(code == 2);
  std::ifstream e(err);
  const std::string message((std::istreambuf_iterator<char>(e)), std::istreambuf_iterator<char>());
  CHECK(message.find("out of memory") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(out));
  std::filesystem::remove_all(dir);
}
