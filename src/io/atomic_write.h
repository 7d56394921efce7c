// Output files: written to a unique temporary in the target directory (mkstemp: O_EXCL, never a
// fixed name a planted link could redirect), written in full, fsync'd and closed with every return
// checked, then renamed over the target. Errors name the path and the errno text.
//
// While an OutputBatch is alive on this thread, writeFileAtomic only stages: every output of a run
// is renamed into place by commit() after all of them were written, and a failed or abandoned
// batch removes its temporaries, so one failing output leaves none of the others behind.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace terranaut::io {

bool writeFileAtomic(const std::filesystem::path& path, std::string_view bytes, std::string* error = nullptr);

class OutputBatch {
public:
  OutputBatch();
  ~OutputBatch(); // removes temporaries not committed
  OutputBatch(const OutputBatch&) = delete;
  OutputBatch& operator=(const OutputBatch&) = delete;

  // Renames every staged file into place (in staging order) and syncs their directories.
  bool commit(std::string* error = nullptr);
  std::size_t staged() const { return files_.size(); }

private:
  friend bool writeFileAtomic(const std::filesystem::path&, std::string_view, std::string*);
  struct Staged {
    std::filesystem::path tmp, target;
  };
  std::vector<Staged> files_;
  OutputBatch* previous_;
};

} // namespace terranaut::io
