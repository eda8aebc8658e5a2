// read_mesh: slurps the file and hands the bytes to the reader for its format.
#include "io/read_mesh.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "io/readers.h"

namespace ninety {
namespace {

[[noreturn]] void unknown_extension(const std::string& path, const std::string& ext) {
  throw_in_file(path, (ext.empty() ? std::string("file name has no extension")
                                   : "unknown mesh file extension '" + ext + "'") +
                          " (expected .obj, .ply, .off or .stl)");
}

std::string lowercase_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return ext;
}

// Closes the descriptor on every way out of read_whole_file.
struct FileDescriptor {
  int fd;
  ~FileDescriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string read_whole_file(const std::string& path) {
  FileDescriptor file{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  if (file.fd < 0) throw_in_file(path, std::string("cannot open file: ") + std::strerror(errno));
  struct stat info {};
  if (::fstat(file.fd, &info) != 0)
    throw_in_file(path, std::string("cannot read file: ") + std::strerror(errno));
  if (S_ISDIR(info.st_mode)) throw_in_file(path, "cannot read file: it is a directory");

  // A regular file is read into one allocation of its size; anything else
  // (a pipe, /dev/stdin) grows the buffer as it goes.
  const bool regular = S_ISREG(info.st_mode);
  std::string bytes(regular ? static_cast<std::size_t>(info.st_size) : 0, '\0');
  std::size_t filled = 0;
  for (;;) {
    if (filled == bytes.size()) {
      if (regular) break;
      bytes.resize(filled + std::max<std::size_t>(filled / 2, std::size_t(1) << 20));
    }
    const ssize_t got = ::read(file.fd, &bytes[filled], bytes.size() - filled);
    if (got < 0) {
      if (errno == EINTR) continue;
      throw_in_file(path, std::string("cannot read file: ") + std::strerror(errno));
    }
    if (got == 0) break;  // end of file (a regular file may have shrunk)
    filled += static_cast<std::size_t>(got);
  }
  bytes.resize(filled);
  return bytes;
}

FlatMesh read_mesh_buffer(const char* data, std::size_t size, const std::string& path,
                          std::vector<int32_t>* face_lines) {
  const std::string ext = lowercase_extension(path);
  if (ext == ".obj") return read_obj_buffer(data, size, path, face_lines);
  if (ext == ".ply") return read_ply_buffer(data, size, path, face_lines);
  if (ext == ".off") return read_off_buffer(data, size, path, face_lines);
  if (ext == ".stl") return read_stl_buffer(data, size, path, face_lines);
  unknown_extension(path, ext);
}

FlatMesh read_mesh_buffer(const char* data, std::size_t size, const std::string& path) {
  return read_mesh_buffer(data, size, path, nullptr);
}

FlatMesh read_mesh(const std::string& path, std::vector<int32_t>* face_lines) {
  // Check the extension first: no point reading a gigabyte we cannot parse.
  const std::string ext = lowercase_extension(path);
  if (ext != ".obj" && ext != ".ply" && ext != ".off" && ext != ".stl") unknown_extension(path, ext);
  const std::string bytes = read_whole_file(path);
  return read_mesh_buffer(bytes.data(), bytes.size(), path, face_lines);
}

FlatMesh read_mesh(const std::string& path) { return read_mesh(path, nullptr); }

}  // namespace ninety
