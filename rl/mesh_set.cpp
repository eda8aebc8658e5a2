// Mesh sets (see mesh_set.h).
#include "rl/mesh_set.h"

#include <algorithm>
#include <filesystem>

#include "io/read_mesh.h"
#include "mesh/input_error.h"
#include "quality/mesh_validation.h"

namespace ninety::rl {

std::vector<std::string> mesh_files(const std::string& spec) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  std::size_t begin = 0;
  while (begin <= spec.size()) {
    std::size_t end = spec.find(',', begin);
    if (end == std::string::npos) end = spec.size();
    const std::string item = spec.substr(begin, end - begin);
    begin = end + 1;
    if (item.empty()) continue;
    if (fs::is_directory(item)) {
      std::vector<std::string> found;
      for (const auto& entry : fs::directory_iterator(item)) {
        std::string ext = entry.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (entry.is_regular_file() && (ext == ".obj" || ext == ".ply" || ext == ".off" || ext == ".stl"))
          found.push_back(entry.path().string());
      }
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else if (fs::exists(item)) {
      files.push_back(item);
    } else {
      throw InputError("mesh set: " + item + " does not exist");
    }
  }
  if (files.empty()) throw InputError("mesh set '" + spec + "' holds no .obj, .ply, .off or .stl file");
  return files;
}

std::vector<TrainingMesh> load_meshes(const std::vector<std::string>& files) {
  std::vector<TrainingMesh> meshes;
  for (const std::string& f : files) {
    FlatMesh m = read_mesh(f);
    validate_mesh(m, f);
    meshes.push_back({std::filesystem::path(f).stem().string(), std::move(m)});
  }
  return meshes;
}

}  // namespace ninety::rl
