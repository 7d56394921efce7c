// writeFileAtomic: the app's text outputs go through io::writeFileAtomic (unique temporary, fsync,
// rename; staged while an io::OutputBatch is alive).
#include "app/atomic_file.h"

#include "io/atomic_write.h"

namespace terranaut::app {
bool writeFileAtomic(const std::filesystem::path& path, const std::string& contents, std::string* error) {
  return io::writeFileAtomic(path, contents, error);
}
} // namespace terranaut::app
