// The remesh report as JSON, and writing a text file atomically.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "engine/remesh_options.h"

namespace ninety::cli {

nlohmann::json report_to_json(const RemeshReport& report);
// Writes via a temporary beside `path` and a rename, so no torn file is seen.
void write_text_atomically(const std::string& path, const std::string& text);

}  // namespace ninety::cli
