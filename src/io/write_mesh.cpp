// write_mesh: buffered formatting with std::to_chars into a temporary file,
// then fsync + rename for atomicity.
#include "io/write_mesh.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <tbb/parallel_for.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "mesh/input_error.h"

namespace ninety {
namespace {

// What went wrong at the system level, carried up to write_mesh, which adds
// the path and cleans up.
struct WriteFailure {
  std::string what;
};

[[noreturn]] void fail_with_errno(const char* action) {
  throw WriteFailure{std::string(action) + ": " + std::strerror(errno)};
}

// Collects output in a 1 MiB buffer and hands it to write() in big pieces.
class BufferedFile {
 public:
  explicit BufferedFile(int fd) : fd_(fd) { buffer_.reserve(kCapacity); }

  // Room for n bytes at the end of the buffer.
  char* reserve(std::size_t n) {
    if (buffer_.size() + n > kCapacity) flush();
    const std::size_t old = buffer_.size();
    buffer_.resize(old + n);
    return buffer_.data() + old;
  }

  void append(const char* bytes, std::size_t n) {
    if (n == 0) return;
    char* p = reserve(n);
    std::memcpy(p, bytes, n);
  }
  void append(const std::string& text) { append(text.data(), text.size()); }

  void flush() {
    const char* p = buffer_.data();
    std::size_t left = buffer_.size();
    while (left > 0) {
      const ssize_t put = ::write(fd_, p, left);
      if (put < 0) {
        if (errno == EINTR) continue;
        fail_with_errno("write failed");
      }
      p += put;
      left -= static_cast<std::size_t>(put);
    }
#if defined(__linux__)
    // Start writing this piece to disk now, while the next is formatted, so
    // that the final fsync waits only for the last ones, not for half the
    // write (see docs/benchmarks.md, "Why the code is as it is", fsync). A
    // hint: its failure changes nothing.
    ::sync_file_range(fd_, static_cast<off_t>(written_), static_cast<off_t>(buffer_.size()), SYNC_FILE_RANGE_WRITE);
#endif
    written_ += buffer_.size();
    buffer_.clear();
  }

 private:
  static constexpr std::size_t kCapacity = std::size_t(1) << 20;
  int fd_;
  std::size_t written_ = 0;
  std::vector<char> buffer_;
};

// Shortest digits that parse back to exactly `value` (C++17 to_chars).
char* put_double(char* p, double value) { return std::to_chars(p, p + 32, value).ptr; }
char* put_int(char* p, long long value) { return std::to_chars(p, p + 24, value).ptr; }

// Writes records 0 .. count-1, each formatted by format(i, p) into at most
// `room` bytes from p (it returns the end). Blocks of records are formatted
// side by side, each into a buffer of its own, and appended in order: the
// bytes of one serial loop, with any thread count. Formatting is most of a
// large mesh's writing time (shortest round-trip digits for OBJ and OFF).
template <class Format>
void put_records(BufferedFile& out, std::size_t count, std::size_t room, const Format& format) {
  constexpr std::size_t kBlock = 8192, kBlocksAtOnce = 16;
  std::vector<std::vector<char>> text(kBlocksAtOnce);
  std::vector<std::size_t> used(kBlocksAtOnce);
  for (std::size_t first = 0; first < count; first += kBlock * kBlocksAtOnce) {
    const std::size_t blocks = std::min(kBlocksAtOnce, (count - first + kBlock - 1) / kBlock);
    tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
      const std::size_t begin = first + b * kBlock, end = std::min(count, begin + kBlock);
      std::vector<char>& block = text[b];
      block.resize(kBlock * room);
      char* p = block.data();
      for (std::size_t i = begin; i < end; ++i) p = format(i, p);
      used[b] = static_cast<std::size_t>(p - block.data());
    });
    for (std::size_t b = 0; b < blocks; ++b) out.append(text[b].data(), used[b]);
  }
}

// Room for "v " + 3 doubles (at most 24 chars each) + separators.
constexpr std::size_t kLineRoom = 96;

// "x y z\n" of vertex v, each with round-trip digits.
char* put_xyz(char* p, const FlatMesh& mesh, std::size_t v) {
  p = put_double(p, mesh.x[v]);
  *p++ = ' ';
  p = put_double(p, mesh.y[v]);
  *p++ = ' ';
  p = put_double(p, mesh.z[v]);
  *p++ = '\n';
  return p;
}

void write_obj(BufferedFile& out, const FlatMesh& mesh) {
  out.append("# written by ninety: " + std::to_string(mesh.num_vertices()) + " vertices, " +
             std::to_string(mesh.num_faces()) + " faces\n");
  put_records(out, mesh.num_vertices(), kLineRoom, [&](std::size_t v, char* p) {
    *p++ = 'v', *p++ = ' ';
    return put_xyz(p, mesh, v);
  });
  put_records(out, mesh.num_faces(), kLineRoom, [&](std::size_t f, char* p) {
    *p++ = 'f';
    for (int k = 0; k < 3; ++k) {
      *p++ = ' ';
      p = put_int(p, static_cast<long long>(mesh.faces[3 * f + k]) + 1);  // OBJ counts from 1
    }
    *p++ = '\n';
    return p;
  });
}

void write_off(BufferedFile& out, const FlatMesh& mesh) {
  out.append("OFF\n" + std::to_string(mesh.num_vertices()) + " " +
             std::to_string(mesh.num_faces()) + " 0\n");
  put_records(out, mesh.num_vertices(), kLineRoom, [&](std::size_t v, char* p) { return put_xyz(p, mesh, v); });
  put_records(out, mesh.num_faces(), kLineRoom, [&](std::size_t f, char* p) {
    *p++ = '3';
    for (int k = 0; k < 3; ++k) {
      *p++ = ' ';
      p = put_int(p, mesh.faces[3 * f + k]);
    }
    *p++ = '\n';
    return p;
  });
}

bool host_is_little_endian() {
  const uint16_t probe = 1;
  unsigned char first;
  std::memcpy(&first, &probe, 1);
  return first == 1;
}

// Copies a scalar in little-endian byte order, whatever the host's.
template <class T>
char* put_le(char* p, T value, bool swap) {
  std::memcpy(p, &value, sizeof(T));
  if (swap)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(p[i], p[sizeof(T) - 1 - i]);
  return p + sizeof(T);
}

void write_ply(BufferedFile& out, const FlatMesh& mesh) {
  out.append("ply\nformat binary_little_endian 1.0\ncomment written by ninety\nelement vertex " +
             std::to_string(mesh.num_vertices()) +
             "\nproperty double x\nproperty double y\nproperty double z\nelement face " +
             std::to_string(mesh.num_faces()) +
             "\nproperty list uchar int vertex_indices\nend_header\n");
  const bool swap = !host_is_little_endian();
  put_records(out, mesh.num_vertices(), 24, [&](std::size_t v, char* p) {
    p = put_le(p, mesh.x[v], swap);
    p = put_le(p, mesh.y[v], swap);
    return put_le(p, mesh.z[v], swap);
  });
  put_records(out, mesh.num_faces(), 13, [&](std::size_t f, char* p) {
    *p++ = 3;
    for (int k = 0; k < 3; ++k) p = put_le(p, mesh.faces[3 * f + k], swap);
    return p;
  });
}

// Binary STL: each face as a float32 normal and three float32 corners, so
// coordinates are rounded to the nearest float (STL has no other precision)
// and the shared vertices are lost (readers weld them back by position).
// The normal is the face's own, from the doubles; zero for a degenerate face.
void write_stl(BufferedFile& out, const FlatMesh& mesh) {
  if (mesh.num_faces() > UINT32_MAX)
    throw WriteFailure{"too many faces for binary STL (" + std::to_string(mesh.num_faces()) +
                       ", at most 4294967295)"};
  // Not starting with "solid", which would suggest an ascii file.
  char header[84] = {};
  const std::string says = "binary STL written by ninety; coordinates rounded to float32";
  std::memcpy(header, says.data(), says.size());
  const bool swap = !host_is_little_endian();
  put_le(header + 80, static_cast<uint32_t>(mesh.num_faces()), swap);
  out.append(header, sizeof header);
  put_records(out, mesh.num_faces(), 50, [&](std::size_t f, char* p) {
    const std::size_t a = static_cast<std::size_t>(mesh.faces[3 * f]),
                      b = static_cast<std::size_t>(mesh.faces[3 * f + 1]),
                      c = static_cast<std::size_t>(mesh.faces[3 * f + 2]);
    const double ux = mesh.x[b] - mesh.x[a], uy = mesh.y[b] - mesh.y[a], uz = mesh.z[b] - mesh.z[a];
    const double vx = mesh.x[c] - mesh.x[a], vy = mesh.y[c] - mesh.y[a], vz = mesh.z[c] - mesh.z[a];
    double n[3] = {uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx};
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (double& component : n) component = length > 0 ? component / length : 0.0;
    for (double component : n) p = put_le(p, static_cast<float>(component), swap);
    for (const std::size_t v : {a, b, c}) {
      p = put_le(p, static_cast<float>(mesh.x[v]), swap);
      p = put_le(p, static_cast<float>(mesh.y[v]), swap);
      p = put_le(p, static_cast<float>(mesh.z[v]), swap);
    }
    return put_le(p, uint16_t{0}, swap);  // attribute byte count
  });
}

std::string lowercase_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return ext;
}

// Makes the rename itself durable; a failure here loses nothing we promised
// (the file is complete either way), so it is not an error.
void sync_directory_of(const std::string& path) {
  std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (dir.empty()) dir = ".";
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

}  // namespace

void write_mesh(const std::string& path, const FlatMesh& mesh) {
  using Writer = void (*)(BufferedFile&, const FlatMesh&);
  const std::string ext = lowercase_extension(path);
  Writer writer = ext == ".obj"   ? write_obj
                  : ext == ".off" ? write_off
                  : ext == ".ply" ? write_ply
                  : ext == ".stl" ? write_stl
                                  : nullptr;
  if (!writer)
    throw InputError(path + ": unknown mesh file extension '" + ext +
                     "' (expected .obj, .ply, .off or .stl)");

  const int32_t vertex_count = static_cast<int32_t>(mesh.num_vertices());
  for (std::size_t i = 0; i < mesh.faces.size(); ++i)
    if (mesh.faces[i] < 0 || mesh.faces[i] >= vertex_count)
      throw std::invalid_argument("write_mesh: face " + std::to_string(i / 3) +
                                  " refers to vertex " + std::to_string(mesh.faces[i]) + " of " +
                                  std::to_string(vertex_count));

  // Same directory as the target, so the rename cannot cross file systems.
  const std::string temp = path + ".tmp." + std::to_string(::getpid());
  int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0)
    throw InputError(path + ": cannot write: cannot create " + temp + ": " + std::strerror(errno));
  try {
    BufferedFile out(fd);
    writer(out, mesh);
    out.flush();
    if (::fsync(fd) != 0) fail_with_errno("fsync failed");
    const int closing = fd;
    fd = -1;
    if (::close(closing) != 0) fail_with_errno("close failed");
    if (::rename(temp.c_str(), path.c_str()) != 0) fail_with_errno("rename into place failed");
  } catch (...) {
    if (fd >= 0) ::close(fd);
    ::unlink(temp.c_str());
    try {
      throw;
    } catch (const WriteFailure& failure) {
      throw InputError(path + ": cannot write: " + failure.what);
    }
  }
  sync_directory_of(path);
}

void check_output_differs_from_input(const std::string& input, const std::string& output) {
  std::error_code error;
  // equivalent() reports an error unless both exist; a missing file cannot
  // be overwritten by accident, so that case is fine.
  if (std::filesystem::equivalent(input, output, error) && !error)
    throw InputError(output + ": output is the same file as the input '" + input +
                     "'; refusing to overwrite the input (choose another output path)");
}

}  // namespace ninety
