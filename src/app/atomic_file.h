// Whole-file writes that never leave a partial file: the bytes go to a fresh temporary in the same
// directory (mkstemp, so two writers never share one), are fsync'ed, renamed over the target, and the
// directory is fsync'ed so the rename itself survives a power cut. Until the rename the old file is
// untouched; after it the new one is complete. Errors name the path, the step and errno's text (saves use
// this directly; writeFileAtomic is the text-output path through io::writeFileAtomic and its staging).
#pragma once

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>

namespace terranaut::app {
bool writeFileDurable(const std::filesystem::path& path, std::span<const std::byte> bytes,
                      std::string* error = nullptr);
bool writeFileAtomic(const std::filesystem::path& path, const std::string& contents,
                     std::string* error = nullptr);
} // namespace terranaut::app
