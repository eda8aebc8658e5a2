// Mesh sets for training and evaluation: a comma-separated list of mesh
// files and/or directories (a directory stands for its .obj/.ply/.off files,
// sorted by name), read and validated once.
#pragma once
#include <string>
#include <vector>

#include "rl/remesh_env.h"

namespace ninety::rl {

// Throws InputError for a missing path or an empty set.
std::vector<std::string> mesh_files(const std::string& spec);
std::vector<TrainingMesh> load_meshes(const std::vector<std::string>& files);

}  // namespace ninety::rl
