// Writes a whole text file through a temporary + rename, so a failed run never leaves a partial file.
#pragma once

#include <filesystem>
#include <string>

namespace terranaut::app {
bool writeFileAtomic(const std::filesystem::path& path, const std::string& contents, std::string* error = nullptr);
} // namespace terranaut::app
