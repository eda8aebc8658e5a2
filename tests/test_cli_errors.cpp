// End-to-end tests of the `ninety` program on bad input: each kind of broken
// file, path or option must give exit code 2, a message on stderr that names
// the file (and the line or element) and what is wrong, no output file and no
// temporary left behind, and an untouched input. Plus positive controls:
// valid meshes remesh, pass `ninety check`, and `ninety stats --json` parses.
//
// The program is run through the shell (std::system) in a fresh directory
// under the system temp dir, with stdout and stderr captured into files that
// sit next to (not inside) the working directory, so that listing the working
// directory before and after a run shows exactly what the run created.
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <system_error>
#include <vector>

#include "ninety/ninety.h"

#ifndef NINETY_CLI_PATH
#error "NINETY_CLI_PATH must name the ninety program"
#endif
#ifndef NINETY_SOURCE_DIR
#error "NINETY_SOURCE_DIR must name the source directory"
#endif

namespace fs = std::filesystem;

namespace {

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  REQUIRE(out.good());
}

// Single-quoted for /bin/sh.
std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string lowercase(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return s;
}

bool contains_ci(const std::string& haystack, const std::string& needle) {
  return lowercase(haystack).find(lowercase(needle)) != std::string::npos;
}

// root/ holds the captured streams, root/work/ is the program's working
// directory where the fixtures live. Removed at scope exit.
struct Sandbox {
  fs::path root, work;

  Sandbox() {
    static std::atomic<unsigned> counter{0};
    std::random_device rd;
    const auto now = std::chrono::steady_clock::now().time_since_epoch().count();
    for (;;) {
      root = fs::temp_directory_path() /
             ("ninety_cli_errors_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + "_" +
              std::to_string(rd()) + "_" + std::to_string(now));
      if (fs::create_directory(root)) break;  // false: the name was taken; try another
    }
    work = root / "work";
    fs::create_directory(work);
  }
  ~Sandbox() {
    std::error_code ec;
    fs::permissions(work, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(root, ec);
  }
  Sandbox(const Sandbox&) = delete;
  Sandbox& operator=(const Sandbox&) = delete;

  void write(const std::string& name, const std::string& bytes) const { write_bytes(work / name, bytes); }
  fs::path operator/(const std::string& name) const { return work / name; }
};

struct Result {
  int code = -1;  // the exit status, or -1 if the program did not exit normally
  std::string out, err;
};

// Runs `ninety ARGS` in box.work; `args` is pasted into a shell command, so
// quote anything unusual.
Result run(const Sandbox& box, const std::string& args) {
  const fs::path out = box.root / "stdout.txt", err = box.root / "stderr.txt";
  const std::string command = "cd " + quote(box.work.string()) + " && " + quote(NINETY_CLI_PATH) + " " + args +
                              " >" + quote(out.string()) + " 2>" + quote(err.string());
  const int status = std::system(command.c_str());
  Result r;
  REQUIRE(status != -1);
  if (WIFEXITED(status)) r.code = WEXITSTATUS(status);
  r.out = read_bytes(out);
  r.err = read_bytes(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

// Every entry under box.work with what it holds: bytes for files, the target
// for symlinks, a marker for directories.
std::map<std::string, std::string> snapshot(const Sandbox& box) {
  std::map<std::string, std::string> entries;
  for (auto it = fs::recursive_directory_iterator(box.work, fs::directory_options::skip_permission_denied);
       it != fs::recursive_directory_iterator(); ++it) {
    const fs::path& p = it->path();
    const std::string name = fs::relative(p, box.work).string();
    const fs::file_status s = fs::symlink_status(p);
    if (fs::is_symlink(s)) {
      entries[name] = "<symlink to " + fs::read_symlink(p).string() + ">";
    } else if (fs::is_directory(s)) {
      entries[name] = "<directory>";
    } else {
      std::ifstream probe(p, std::ios::binary);
      entries[name] = probe ? read_bytes(p)
                            : "<unreadable, " + std::to_string(fs::file_size(p)) + " bytes, mode " +
                                  std::to_string(static_cast<unsigned>(s.permissions())) + ">";
    }
  }
  return entries;
}

// Runs `ninety ARGS` and checks the refusal: exit code 2, each of `says` in
// stderr (case-insensitively), nothing on stdout, `output` (relative to
// box.work) absent with no "<output>.tmp.*" beside it, and box.work exactly
// as it was (so the inputs are unchanged and nothing else was created).
void expect_refused(const Sandbox& box, const std::string& args, const std::vector<std::string>& says,
                    const std::string& output = "out.obj") {
  const auto before = snapshot(box);
  const bool output_existed = fs::exists(fs::symlink_status(box / output));
  const Result r = run(box, args);
  INFO("ninety " << args);
  INFO("stderr: " << r.err);
  INFO("stdout: " << r.out);
  CHECK(r.code == 2);
  CHECK(contains_ci(r.err, "error"));
  for (const std::string& s : says) CHECK(contains_ci(r.err, s));
  CHECK(r.out.empty());

  if (!output_existed) CHECK_FALSE(fs::exists(fs::symlink_status(box / output)));
  const fs::path out_dir = (box / output).parent_path();
  const std::string temp_prefix = (box / output).filename().string() + ".tmp.";
  std::error_code ec;
  if (fs::is_directory(out_dir, ec))
    for (const auto& entry : fs::directory_iterator(out_dir)) {
      const std::string name = entry.path().filename().string();
      INFO("left behind: " << entry.path());
      CHECK(name.compare(0, temp_prefix.size(), temp_prefix) != 0);
    }

  const auto after = snapshot(box);
  for (const auto& [name, bytes] : after) {
    INFO("in the working directory after the run: " << name);
    CHECK(before.count(name) == 1);
  }
  for (const auto& [name, bytes] : before) {
    INFO("changed or removed by the run: " << name);
    CHECK((after.count(name) == 1 && after.at(name) == bytes));
  }
}

// A regular octahedron: closed, genus 0, consistently oriented (outward),
// every angle 60 degrees.
const char* const kOctahedronObj =
    "v 1 0 0\nv -1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\n"
    "f 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\n"
    "f 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\n";

// The same octahedron as OFF text, with the counts line given.
std::string octahedron_off(const std::string& counts) {
  return "OFF\n" + counts +
         "\n"
         "1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n"
         "3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n"
         "3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n";
}

// Little-endian bytes of a scalar (the PLY fixtures say binary_little_endian).
template <class T>
void put_le(std::string& out, T value) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  const uint16_t probe = 1;
  unsigned char first;
  std::memcpy(&first, &probe, 1);
  if (first != 1)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  out.append(reinterpret_cast<const char*>(b), sizeof(T));
}

// A binary PLY of the octahedron's vertices (float) and its first
// `faces_present` faces, whose header declares `faces_declared` faces.
std::string octahedron_ply(int faces_declared, int faces_present, float poison = 0.0f) {
  std::string s =
      "ply\nformat binary_little_endian 1.0\nelement vertex 6\n"
      "property float x\nproperty float y\nproperty float z\nelement face " +
      std::to_string(faces_declared) + "\nproperty list uchar int vertex_indices\nend_header\n";
  const float v[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const int32_t f[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (int i = 0; i < 6; ++i)
    for (int k = 0; k < 3; ++k) put_le(s, i == 1 && k == 1 ? v[i][k] + poison : v[i][k]);
  for (int i = 0; i < faces_present; ++i) {
    s += static_cast<char>(3);
    for (int k = 0; k < 3; ++k) put_le(s, f[i % 8][k]);
  }
  return s;
}

// A "v x y z" line and three faces that never reach vertex 4, so only the
// coordinate is wrong.
std::string obj_with_second_vertex(const std::string& coords) {
  return "v 0 0 0\nv " + coords + "\nv 0 1 0\nv 0 0 1\nf 1 3 4\n";
}

nlohmann::json stats_json(const Sandbox& box, const std::string& file) {
  const Result r = run(box, "stats " + quote(file) + " --json");
  INFO("stderr: " << r.err);
  REQUIRE(r.code == 0);
  nlohmann::json j;
  REQUIRE_NOTHROW(j = nlohmann::json::parse(r.out));
  REQUIRE(j.is_object());
  REQUIRE(j.contains("faces"));
  REQUIRE(j.contains("obtuse"));
  REQUIRE(j["faces"].is_number_integer());
  REQUIRE(j["obtuse"].is_number_integer());
  return j;
}

}  // namespace

// ---------------------------------------------------------------- files ----

TEST_CASE("cli: missing input file", "[cli]") {
  Sandbox box;
  expect_refused(box, "remesh missing.obj -o out.obj --quiet", {"missing.obj", "cannot open", "no such file"});
  expect_refused(box, "stats missing.obj", {"missing.obj", "no such file"});
}

TEST_CASE("cli: unreadable input file", "[cli]") {
  Sandbox box;
  SECTION("a file without read permission") {
    if (::geteuid() == 0) {
      WARN("running as root, which can read any file: the chmod 000 case is skipped");
      return;
    }
    box.write("locked.obj", kOctahedronObj);
    fs::permissions(box / "locked.obj", fs::perms::none);
    expect_refused(box, "remesh locked.obj -o out.obj --quiet", {"locked.obj", "cannot open", "permission denied"});
  }
  SECTION("a directory given as the input file") {
    fs::create_directory(box / "folder.obj");
    expect_refused(box, "remesh folder.obj -o out.obj --quiet", {"folder.obj", "directory"});
  }
}

TEST_CASE("cli: unknown input extension", "[cli]") {
  Sandbox box;
  SECTION(".3mf") {
    box.write("mesh.3mf", kOctahedronObj);
    expect_refused(box, "remesh mesh.3mf -o out.obj --quiet", {"mesh.3mf", "unknown mesh file extension", ".3mf"});
  }
  SECTION(".xyz") {
    box.write("mesh.xyz", kOctahedronObj);
    expect_refused(box, "remesh mesh.xyz -o out.obj --quiet", {"mesh.xyz", "unknown mesh file extension", ".xyz"});
  }
  SECTION("no extension") {
    box.write("mesh", kOctahedronObj);
    expect_refused(box, "remesh mesh -o out.obj --quiet", {"mesh:", "no extension"});
  }
}

TEST_CASE("cli: malformed OBJ vertex line", "[cli]") {
  Sandbox box;
  box.write("bad.obj", obj_with_second_vertex("1 2 x"));
  expect_refused(box, "remesh bad.obj -o out.obj --quiet", {"bad.obj:2:", "malformed number", "'x'", "vertex"});
}

TEST_CASE("cli: face index out of range", "[cli]") {
  Sandbox box;
  SECTION("OBJ, past the last vertex") {
    box.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
    expect_refused(box, "remesh bad.obj -o out.obj --quiet", {"bad.obj:4:", "vertex index 7", "out of range"});
  }
  SECTION("OBJ, a negative (relative) index before the first vertex") {
    box.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n");
    expect_refused(box, "remesh bad.obj -o out.obj --quiet", {"bad.obj:4:", "-4", "out of range"});
  }
  SECTION("OFF") {
    box.write("bad.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
    expect_refused(box, "remesh bad.off -o out.obj --quiet", {"bad.off:6:", "vertex index 3", "out of range"});
  }
  SECTION("ascii PLY") {
    box.write("bad.ply",
              "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
              "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
              "0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n");
    expect_refused(box, "remesh bad.ply -o out.obj --quiet", {"bad.ply", "face 0", "vertex index 5", "out of range"});
  }
}

TEST_CASE("cli: OBJ face index 0", "[cli]") {
  Sandbox box;
  box.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  expect_refused(box, "remesh bad.obj -o out.obj --quiet", {"bad.obj:4:", "index 0", "start at 1"});
}

TEST_CASE("cli: NaN coordinate", "[cli]") {
  Sandbox box;
  SECTION("OBJ") {
    box.write("bad.obj", obj_with_second_vertex("1 0 nan"));
    expect_refused(box, "remesh bad.obj -o out.obj --quiet", {"bad.obj:2:", "NaN"});
  }
  SECTION("OFF") {
    box.write("bad.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n");
    expect_refused(box, "remesh bad.off -o out.obj --quiet", {"bad.off:4:", "NaN"});
  }
  SECTION("binary PLY") {
    box.write("bad.ply", octahedron_ply(8, 8, std::numeric_limits<float>::quiet_NaN()));
    expect_refused(box, "remesh bad.ply -o out.obj --quiet", {"bad.ply", "vertex 1", "NaN"});
  }
}

TEST_CASE("cli: infinite coordinate", "[cli]") {
  Sandbox box;
  SECTION("OBJ, spelled inf") {
    box.write("bad.obj", obj_with_second_vertex("1 0 inf"));
    expect_refused(box, "remesh bad.obj -o out.obj --quiet", {"bad.obj:2:", "infinite"});
  }
  SECTION("OBJ, spelled -infinity") {
    box.write("bad.obj", obj_with_second_vertex("-infinity 0 0"));
    expect_refused(box, "remesh bad.obj -o out.obj --quiet", {"bad.obj:2:", "infinite"});
  }
  SECTION("OBJ, a number too big for a double") {
    box.write("bad.obj", obj_with_second_vertex("1 0 1e999"));
    expect_refused(box, "remesh bad.obj -o out.obj --quiet",
                   {"bad.obj:2:", "'1e999'", "coordinate out of range of a double (infinite)"});
  }
  SECTION("OFF, a number too big for a double") {
    box.write("bad.off", "OFF\n3 1 0\n0 0 0\n1 -2e400 0\n0 1 0\n3 0 1 2\n");
    expect_refused(box, "remesh bad.off -o out.obj --quiet",
                   {"bad.off:4:", "'-2e400'", "coordinate out of range of a double (infinite)"});
  }
  SECTION("binary PLY") {
    box.write("bad.ply", octahedron_ply(8, 8, std::numeric_limits<float>::infinity()));
    expect_refused(box, "remesh bad.ply -o out.obj --quiet", {"bad.ply", "vertex 1", "infinite"});
  }
}

// With --strict, every defect is refused; the validation messages number
// faces and vertices from 1, and say so.
TEST_CASE("cli: --strict: non-manifold edge", "[cli]") {
  Sandbox box;
  // Three triangles on the edge between vertices 1 and 2.
  box.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n");
  expect_refused(box, "remesh bad.obj -o out.obj --quiet --strict",
                 {"bad.obj", "edge (1, 2)", "3 faces (1, 2 and 3", "non-manifold edge", "numbered from 1"});
}

TEST_CASE("cli: --strict: inconsistent orientation", "[cli]") {
  Sandbox box;
  // Both faces run 1 -> 2.
  box.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nf 1 2 3\nf 1 2 4\n");
  expect_refused(
      box, "remesh bad.obj -o out.obj --quiet --strict",
      {"bad.obj", "edge (1, 2)", "same direction", "faces 1 and 2", "inconsistent orientation", "numbered from 1"});
}

TEST_CASE("cli: --strict: non-manifold vertex", "[cli]") {
  Sandbox box;
  // Two triangles touching only at vertex 1: a bow tie.
  box.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv -1 0 0\nv -1 -1 0\nf 1 2 3\nf 1 4 5\n");
  expect_refused(
      box, "remesh bad.obj -o out.obj --quiet --strict",
      {"bad.obj", "vertex 1 joins 2 separate fans", "faces 1 and 2", "non-manifold vertex", "numbered from 1"});
}

TEST_CASE("cli: empty mesh", "[cli]") {
  Sandbox box;
  SECTION("OBJ with only vertices") {
    box.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
    expect_refused(box, "remesh bad.obj -o out.obj --quiet", {"bad.obj", "no faces"});
  }
  SECTION("OFF declaring no faces") {
    box.write("bad.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n");
    expect_refused(box, "remesh bad.off -o out.obj --quiet", {"bad.off", "no faces"});
  }
  SECTION("an empty file") {
    box.write("bad.obj", "");
    expect_refused(box, "remesh bad.obj -o out.obj --quiet", {"bad.obj", "no faces"});
  }
}

TEST_CASE("cli: --strict: zero-area face", "[cli]") {
  Sandbox box;
  // Three collinear vertices.
  box.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
  expect_refused(box, "remesh bad.obj -o out.obj --quiet --strict",
                 {"bad.obj", "face 1 (vertices 1 2 3)", "zero area", "numbered from 1"});
}

TEST_CASE("cli: a face with a repeated vertex is read, counted by stats, dropped by remesh, refused with --strict", "[cli]") {
  // The readers pass such faces on; the repair drops and counts them;
  // --strict refuses them, naming the face and its line.
  Sandbox box;
  SECTION("OBJ") {
    box.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 2\n");
    CHECK(stats_json(box, "bad.obj")["faces"].get<long long>() == 2);
    CHECK(stats_json(box, "bad.obj")["repairs"]["repeated_vertex_faces"].get<long long>() == 1);
    expect_refused(box, "remesh bad.obj -o out.obj --quiet --strict", {"bad.obj:6:", "repeated vertex"});
    const Result r = run(box, "remesh bad.obj -o out.obj");
    CHECK(r.code == 0);
    CHECK_THAT(r.err, Catch::Contains("repaired: 1 faces with a repeated vertex dropped"));
    CHECK(stats_json(box, "out.obj")["faces"].get<long long>() == 1);
  }
  SECTION("OFF") {
    box.write("bad.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 0\n");
    CHECK(stats_json(box, "bad.off")["faces"].get<long long>() == 1);
    expect_refused(box, "remesh bad.off -o out.obj --quiet --strict", {"bad.off:6:", "repeated vertex"});
    // Its only face dropped, nothing is left to remesh.
    expect_refused(box, "remesh bad.off -o out.obj --quiet", {"bad.off", "no faces"});
  }
  SECTION("a quad with fewer than 3 distinct corners") {
    box.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 2 1\n");
    CHECK(stats_json(box, "bad.obj")["faces"].get<long long>() == 2);
    expect_refused(box, "remesh bad.obj -o out.obj --quiet --strict", {"bad.obj:5:", "repeated vertex"});
  }
}

TEST_CASE("cli: a non-manifold vertex is repaired and written back as one vertex", "[cli]") {
  Sandbox box;
  // Two right triangles touching only at vertex 1: a bow tie.
  box.write("bow.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv -1 0 0\nv -1 -1 0\nf 1 2 3\nf 1 4 5\n");
  const Result r = run(box, "remesh bow.obj -o out.obj --report report.json");
  REQUIRE(r.code == 0);
  CHECK_THAT(r.err, Catch::Contains("1 vertices split into their fans"));
  const nlohmann::json stats = stats_json(box, "out.obj");
  CHECK(stats["vertices"].get<long long>() == 5);
  CHECK(stats["non_manifold_vertices"].get<long long>() == 1);
  const nlohmann::json report = nlohmann::json::parse(read_bytes(box.work / "report.json"));
  CHECK(report["repairs"]["split_vertices"].get<long long>() == 1);
  CHECK(run(box, "check bow.obj out.obj").code == 0);
}

TEST_CASE("cli: truncated binary PLY", "[cli]") {
  Sandbox box;
  SECTION("header says 10 faces, 3 present") {
    box.write("bad.ply", octahedron_ply(10, 3));
    expect_refused(box, "remesh bad.ply -o out.obj --quiet", {"bad.ply", "face 3", "ends early", "10 face"});
  }
  SECTION("cut inside a face record") {
    std::string bytes = octahedron_ply(10, 4);
    bytes.resize(bytes.size() - 5);
    box.write("bad.ply", bytes);
    expect_refused(box, "remesh bad.ply -o out.obj --quiet", {"bad.ply", "face 3", "ends early"});
  }
  SECTION("cut inside the vertices") {
    std::string bytes = octahedron_ply(8, 0);
    bytes.resize(bytes.size() - 30);
    box.write("bad.ply", bytes);
    expect_refused(box, "remesh bad.ply -o out.obj --quiet", {"bad.ply", "vertex", "ends early"});
  }
}

TEST_CASE("cli: OFF with wrong counts", "[cli]") {
  Sandbox box;
  SECTION("more faces declared than present") {
    box.write("bad.off", octahedron_off("6 9 0"));
    expect_refused(box, "remesh bad.off -o out.obj --quiet", {"bad.off:17:", "8 of 9 faces", "counts line (line 2)"});
  }
  SECTION("more vertices declared than present") {
    // The first face line (line 9) is where vertex 7 was promised.
    box.write("bad.off", octahedron_off("7 8 0"));
    expect_refused(box, "remesh bad.off -o out.obj --quiet",
                   {"bad.off:9:", "expected vertex 7 of 7", "counts line (line 2)", "found a face line"});
  }
  SECTION("more vertices and fewer faces declared than present") {
    // Would read as 7 vertices (one unused) and 7 faces if taken literally.
    box.write("bad.off", octahedron_off("7 7 0"));
    expect_refused(box, "remesh bad.off -o out.obj --quiet",
                   {"bad.off:9:", "expected vertex 7 of 7", "counts line (line 2)", "found a face line"});
  }
  SECTION("fewer vertices declared than present") {
    // The last vertex line (line 8) is where face 1 was expected.
    box.write("bad.off", octahedron_off("5 8 0"));
    expect_refused(box, "remesh bad.off -o out.obj --quiet",
                   {"bad.off:8:", "expected face 1 of 8", "counts line (line 2)", "found a vertex line",
                    "declared only 5 vertices"});
  }
  SECTION("counts line is not numbers") {
    box.write("bad.off", octahedron_off("six 8 0"));
    expect_refused(box, "remesh bad.off -o out.obj --quiet", {"bad.off:2:"});
  }
  SECTION("counts line lacks the face count") {
    box.write("bad.off", octahedron_off("6"));
    expect_refused(box, "remesh bad.off -o out.obj --quiet", {"bad.off:2:", "faces"});
  }
}

// A counts line that understates the faces must not silently drop the rest
// (here the octahedron would become an open mesh): the first extra line,
// line 16, is named along with what the counts line declared.
TEST_CASE("cli: OFF declaring fewer faces than it holds is refused", "[cli]") {
  Sandbox box;
  box.write("bad.off", octahedron_off("6 7 0"));
  expect_refused(box, "remesh bad.off -o out.obj --quiet",
                 {"bad.off:16:", "unexpected data after the last face", "counts line (line 2) declared 7 faces"});
}

// ---------------------------------------------------------------- paths ----

TEST_CASE("cli: output path equal to input path", "[cli]") {
  Sandbox box;
  fs::create_directory(box / "dir");
  box.write("dir/file.obj", kOctahedronObj);
  const std::vector<std::string> says = {"same file as the input", "refusing to overwrite"};
  SECTION("same spelling") {
    expect_refused(box, "remesh dir/file.obj -o dir/file.obj --quiet", says, "dir/file.obj");
  }
  SECTION("./dir/../dir/file.obj") {
    expect_refused(box, "remesh dir/file.obj -o ./dir/../dir/file.obj --quiet", says, "dir/file.obj");
  }
  SECTION("absolute path") {
    expect_refused(box, "remesh dir/file.obj -o " + quote((box / "dir/file.obj").string()) + " --quiet", says,
                   "dir/file.obj");
  }
  SECTION("through a symlink") {
    fs::create_symlink("file.obj", box / "dir/link.obj");
    expect_refused(box, "remesh dir/file.obj -o dir/link.obj --quiet", says, "dir/file.obj");
  }
  SECTION("through a hard link") {
    fs::create_hard_link(box / "dir/file.obj", box / "dir/hard.obj");
    expect_refused(box, "remesh dir/file.obj -o dir/hard.obj --quiet", says, "dir/file.obj");
  }
  SECTION("the --report file") {
    expect_refused(box, "remesh dir/file.obj -o out.obj --report ./dir/file.obj --quiet", says);
  }
}

TEST_CASE("cli: output into a non-existent directory", "[cli]") {
  Sandbox box;
  box.write("in.obj", kOctahedronObj);
  expect_refused(box, "remesh in.obj -o nodir/sub/out.obj --quiet",
                 {"nodir/sub/out.obj", "cannot write", "no such file or directory"}, "nodir/sub/out.obj");
  CHECK_FALSE(fs::exists(box / "nodir"));
}

TEST_CASE("cli: unknown output extension", "[cli]") {
  Sandbox box;
  box.write("in.obj", kOctahedronObj);
  expect_refused(box, "remesh in.obj -o out.3mf --quiet", {"out.3mf", "unknown mesh file extension"}, "out.3mf");
}

TEST_CASE("cli: a refused run leaves an existing output file alone", "[cli]") {
  Sandbox box;
  box.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
  box.write("out.obj", "previous result\n");
  expect_refused(box, "remesh bad.obj -o out.obj --quiet", {"bad.obj:4:", "out of range"});
  CHECK(read_bytes(box / "out.obj") == "previous result\n");
}

// -------------------------------------------------------------- options ----

TEST_CASE("cli: unknown option", "[cli]") {
  Sandbox box;
  box.write("in.obj", kOctahedronObj);
  expect_refused(box, "remesh in.obj -o out.obj --frobnicate", {"unknown option", "--frobnicate"});
  expect_refused(box, "stats in.obj --frobnicate", {"unknown option", "--frobnicate"});
  expect_refused(box, "check in.obj in.obj --frobnicate", {"unknown option", "--frobnicate"});

  // An unknown command is reported as "ninety: unknown command 'X'" plus the
  // usage, without the "error:" of the other refusals.
  const auto before = snapshot(box);
  const Result r = run(box, "frobnicate in.obj -o out.obj");
  INFO("stderr: " << r.err);
  CHECK(r.code == 2);
  CHECK(contains_ci(r.err, "unknown command 'frobnicate'"));
  CHECK(contains_ci(r.err, "usage"));
  CHECK(r.out.empty());
  CHECK(snapshot(box) == before);
}

TEST_CASE("cli: bad option value", "[cli]") {
  Sandbox box;
  box.write("in.obj", kOctahedronObj);
  SECTION("--max-angle abc") {
    expect_refused(box, "remesh in.obj -o out.obj --max-angle abc", {"--max-angle", "'abc'", "not a number"});
  }
  SECTION("--max-angle 500") {
    expect_refused(box, "remesh in.obj -o out.obj --max-angle 500", {"--max-angle", "500", "outside"});
  }
  SECTION("--max-angle=91x") {
    expect_refused(box, "remesh in.obj -o out.obj --max-angle=91x", {"--max-angle", "'91x'", "not a number"});
  }
  SECTION("--max-angle without a value") {
    expect_refused(box, "remesh in.obj -o out.obj --max-angle", {"--max-angle", "needs a value"});
  }
  SECTION("--min-angle 70") {
    expect_refused(box, "remesh in.obj -o out.obj --min-angle 70", {"--min-angle", "70", "outside"});
  }
  SECTION("--seed -1") {
    expect_refused(box, "remesh in.obj -o out.obj --seed -1", {"--seed", "'-1'", "non-negative integer"});
  }
  SECTION("--threads two") {
    expect_refused(box, "remesh in.obj -o out.obj --threads two", {"--threads", "'two'", "not an integer"});
  }
  SECTION("--schedule sideways") {
    expect_refused(box, "remesh in.obj -o out.obj --schedule sideways --quiet", {"--schedule", "sideways"});
  }
}

TEST_CASE("cli: an out-of-range option value is refused with its range", "[cli]") {
  Sandbox box;
  box.write("in.obj", kOctahedronObj);
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"remesh in.obj -o out.obj --max-angle 200", {"option --max-angle", "200", "is outside [60"}},
      {"remesh in.obj -o out.obj --threads 5000", {"option --threads", "5000", "outside [0, 4096]"}},
      {"remesh in.obj -o out.obj --max-passes 0", {"option --max-passes", "outside [1, 1000000]"}},
      {"stats in.obj --max-angle 200", {"option --max-angle", "200", "outside [1"}},
      {"check in.obj in.obj --min-angle 61", {"option --min-angle", "61", "outside [0"}},
      {"gen sphere --size 4 -o out.obj", {"option --size", "outside [8, 400000000]"}},
      {"eval --meshes in.obj --seeds 0", {"option --seeds", "outside [1, 100000]"}},
      {"train --meshes in.obj -o p.json --lambda 2", {"option --lambda", "outside [0"}},
  };
  for (const auto& [args, says] : cases) expect_refused(box, args, says);
  // Given twice, an option takes the last value.
  CHECK(run(box, "stats in.obj --max-angle 500 --max-angle 90").code == 0);
}

// --help on each command: exit 0, the command's options on stdout, nothing
// on stderr and nothing written, whatever else is on the command line.
TEST_CASE("cli: --help lists each command's options", "[cli]") {
  Sandbox box;
  box.write("in.obj", kOctahedronObj);
  const std::map<std::string, std::vector<std::string>> options = {
      {"remesh",
       {"Usage: ninety remesh IN -o OUT", "-o,--output OUT", "--max-angle DEG", "60..179, default 90",
        "--min-angle DEG|auto", "--seed", "--max-passes", "--time-limit", "--report", "--threads", "--darts",
        "--schedule", "--relax-after", "--failures-per-effort", "--smoothing-sweeps", "--sliver-degrees", "--check",
        "--strict", "--quiet", "--help"}},
      {"stats", {"Usage: ninety stats IN", "--json", "--max-angle DEG", "1..180, default 90"}},
      {"check", {"Usage: ninety check IN OUT", "--json", "--max-angle", "--min-angle DEG|auto"}},
      {"gen", {"Usage: ninety gen KIND", "--size N", "8..400000000, default 100000", "--seed", "--jitter",
               "--input", "--holes", "--hole-faces", "-o,--output"}},
      {"train", {"Usage: ninety train", "--algo", "--meshes", "-o,--output", "--steps", "--runs", "--seed",
                 "--batch", "--lr", "--lambda", "--gamma", "--epsilon", "--temperature", "--budget-per-vertex",
                 "--min-budget", "--max-budget", "--bin", "--time-limit", "--threads", "--cost", "--balance-cost",
                 "--curves", "--plot", "--quiet"}},
      {"eval", {"Usage: ninety eval", "--schedules", "--meshes", "--seeds", "--json FILE", "--budget-per-vertex",
                "--min-budget", "--max-budget", "--time-limit", "--threads"}},
      {"average", {"Usage: ninety average POLICY.json", "-o,--output"}},
  };
  for (const auto& [command, says] : options)
    for (const std::string& args : {command + " --help", command + " in.obj -o out.obj --help", command + " -h"}) {
      const auto before = snapshot(box);
      const Result r = run(box, args);
      INFO("ninety " << args);
      INFO("stdout: " << r.out);
      INFO("stderr: " << r.err);
      CHECK(r.code == 0);
      CHECK(r.err.empty());
      for (const std::string& s : says) CHECK_THAT(r.out, Catch::Contains(s));
      CHECK(snapshot(box) == before);
    }
  const Result all = run(box, "--help");
  CHECK(all.code == 0);
  for (const char* command : {"remesh", "stats", "check", "gen", "train", "eval", "average", "COMMAND --help"})
    CHECK_THAT(all.out, Catch::Contains(command));
}

TEST_CASE("cli: --version prints the project's version", "[cli]") {
  Sandbox box;
  const Result r = run(box, "--version");
  CHECK(r.code == 0);
  CHECK(r.out == "ninety " + ninety::version() + "\n");
  CHECK(r.err.empty());
}

TEST_CASE("cli: missing -o", "[cli]") {
  Sandbox box;
  box.write("in.obj", kOctahedronObj);
  SECTION("no -o at all") { expect_refused(box, "remesh in.obj --quiet", {"output file", "-o"}); }
  SECTION("-o without a file name") { expect_refused(box, "remesh in.obj --quiet -o", {"-o", "needs a file name"}); }
  SECTION("no input either") { expect_refused(box, "remesh -o out.obj", {"input"}); }
}

TEST_CASE("cli: stats and check refuse bad input too", "[cli]") {
  Sandbox box;
  box.write("in.obj", kOctahedronObj);
  box.write("nan.obj", obj_with_second_vertex("1 0 nan"));
  expect_refused(box, "stats nan.obj --json", {"nan.obj:2:", "NaN"});
  expect_refused(box, "stats in.obj --max-angle abc", {"--max-angle", "not a number"});
  expect_refused(box, "check missing.obj in.obj", {"missing.obj", "no such file"});
  expect_refused(box, "check in.obj nan.obj", {"nan.obj:2:", "NaN"});
  expect_refused(box, "check in.obj", {"check needs"});
}

// ------------------------------------------------------ positive controls ----

TEST_CASE("cli: a valid octahedron remeshes, checks and reports stats", "[cli]") {
  Sandbox box;
  box.write("oct.obj", kOctahedronObj);
  const Result r = run(box, "remesh oct.obj -o out.obj --quiet");
  INFO("stderr: " << r.err);
  REQUIRE(r.code == 0);
  REQUIRE(fs::is_regular_file(box / "out.obj"));
  CHECK(read_bytes(box / "oct.obj") == kOctahedronObj);
  for (const auto& entry : fs::directory_iterator(box.work))
    CHECK(entry.path().filename().string().find(".tmp.") == std::string::npos);

  const Result c = run(box, "check oct.obj out.obj");
  INFO("check stdout: " << c.out << "\ncheck stderr: " << c.err);
  CHECK(c.code == 0);

  const nlohmann::json j = stats_json(box, "out.obj");
  CHECK(j["faces"].get<long long>() == 8);
  CHECK(j["obtuse"].get<long long>() == 0);
}

TEST_CASE("cli: an ascii STL input remeshes to a binary STL output that reads back", "[cli]") {
  Sandbox box;
  box.write("part.stl", std::string("solid octahedron\n") +
                        "facet normal 0 0 0 outer loop vertex 1 0 0 vertex 0 1 0 vertex 0 0 1 endloop endfacet\n"
                        "facet normal 0 0 0 outer loop vertex 0 1 0 vertex -1 0 0 vertex 0 0 1 endloop endfacet\n"
                        "facet normal 0 0 0 outer loop vertex -1 0 0 vertex 0 -1 0 vertex 0 0 1 endloop endfacet\n"
                        "facet normal 0 0 0 outer loop vertex 0 -1 0 vertex 1 0 0 vertex 0 0 1 endloop endfacet\n"
                        "facet normal 0 0 0 outer loop vertex 0 1 0 vertex 1 0 0 vertex 0 0 -1 endloop endfacet\n"
                        "facet normal 0 0 0 outer loop vertex -1 0 0 vertex 0 1 0 vertex 0 0 -1 endloop endfacet\n"
                        "facet normal 0 0 0 outer loop vertex 0 -1 0 vertex -1 0 0 vertex 0 0 -1 endloop endfacet\n"
                        "facet normal 0 0 0 outer loop vertex 1 0 0 vertex 0 -1 0 vertex 0 0 -1 endloop endfacet\n"
                        "endsolid octahedron\n");
  const Result r = run(box, "remesh part.stl -o out.stl --quiet");
  INFO("stderr: " << r.err);
  REQUIRE(r.code == 0);
  REQUIRE(fs::is_regular_file(box / "out.stl"));
  CHECK(fs::file_size(box / "out.stl") == 84 + 50 * 8);  // the octahedron is already non-obtuse
  const nlohmann::json j = stats_json(box, "out.stl");
  CHECK(j["faces"].get<long long>() == 8);
  CHECK(j["obtuse"].get<long long>() == 0);
  const Result c = run(box, "check part.stl out.stl");
  INFO("check stdout: " << c.out << "\ncheck stderr: " << c.err);
  CHECK(c.code == 0);
}

TEST_CASE("cli: the femur remeshes to no obtuse triangles and passes check", "[cli]") {
  Sandbox box;
  const std::string femur = std::string(NINETY_SOURCE_DIR) + "/data/fd_femur.obj";
  REQUIRE(fs::is_regular_file(femur));
  const std::string femur_bytes = read_bytes(femur);

  const nlohmann::json before = stats_json(box, femur);
  CHECK(before["obtuse"].get<long long>() > 0);

  // Binary PLY output, with a JSON report beside it.
  const Result r = run(box, "remesh " + quote(femur) + " -o out.ply --report report.json --quiet");
  INFO("stderr: " << r.err);
  REQUIRE(r.code == 0);
  CHECK(read_bytes(femur) == femur_bytes);
  REQUIRE(fs::is_regular_file(box / "out.ply"));
  for (const auto& entry : fs::directory_iterator(box.work))
    CHECK(entry.path().filename().string().find(".tmp.") == std::string::npos);

  nlohmann::json report;
  REQUIRE_NOTHROW(report = nlohmann::json::parse(read_bytes(box / "report.json")));
  CHECK(report.value("stop_reason", "") == "non-obtuse");
  CHECK(report.value("obtuse_out", -1) == 0);

  const Result c = run(box, "check " + quote(femur) + " out.ply");
  INFO("check stdout: " << c.out << "\ncheck stderr: " << c.err);
  CHECK(c.code == 0);

  const nlohmann::json after = stats_json(box, "out.ply");
  CHECK(after["obtuse"].get<long long>() == 0);
  CHECK(after["faces"].get<long long>() > 0);
  CHECK(after.value("non_manifold_edges", -1) == 0);
  CHECK(after.value("boundary_edges", -1) == before.value("boundary_edges", -2));
}

TEST_CASE("cli: --feature-angle keeps a cube's creases, stats and check count them", "[cli]") {
  Sandbox box;
  // The unit cube, two triangles a side: twelve creases of 90 degrees.
  box.write("cube.obj",
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 0 0 1\nv 1 0 1\nv 0 1 1\nv 1 1 1\n"
            "f 1 3 4\nf 1 4 2\nf 5 6 8\nf 5 8 7\nf 1 2 6\nf 1 6 5\nf 3 7 8\nf 3 8 4\n"
            "f 1 5 7\nf 1 7 3\nf 2 4 8\nf 2 8 6\n");
  CHECK(stats_json(box, "cube.obj")["feature_edges"]["edges"].get<long long>() == 12);
  REQUIRE(run(box, "remesh cube.obj -o out.obj --feature-angle 60 --report report.json --quiet").code == 0);
  const nlohmann::json report = nlohmann::json::parse(read_bytes(box.work / "report.json"));
  CHECK(report["feature_edges"].get<long long>() == 12);
  CHECK(report["feature_vertices"].get<long long>() == 8);
  const Result check = run(box, "check cube.obj out.obj --json");
  REQUIRE(check.code == 0);
  const nlohmann::json c = nlohmann::json::parse(check.out);
  CHECK(c["feature_edges"].get<long long>() == 12);
  CHECK(c["max_feature_distance"].get<double>() < 1e-12);
  CHECK(run(box, "remesh cube.obj -o out.obj --feature-angle 181").code == 2);
  CHECK(run(box, "remesh cube.obj -o out.obj --vertex-budget 1.5").code == 2);
  CHECK(run(box, "remesh cube.obj -o out.obj --vertex-budget 0.5 --quiet").code == 0);
}
