#pragma once
// The one way ergopark writes a file: to a fresh temporary name beside its target, then renamed over
// it, so that an interrupted run never leaves a truncated file and a name planted in the output
// directory (a symlink to elsewhere) is replaced, never written through.
#include <filesystem>
#include <string>
#include <string_view>

namespace ergopark::io {

// A file written in pieces, then put in place by commit(). The temporary is created by mkstemp (O_EXCL:
// a planted symlink is never followed) with mode 0644. Every step that fails throws std::runtime_error
// naming the file and the system's reason ("No space left on device") and removes the temporary; so
// does destruction without commit() (an exception on the way): the target is then as it was.
class AtomicFile {
 public:
  explicit AtomicFile(const std::filesystem::path& path);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  void write(std::string_view piece);
  void commit();

 private:
  [[noreturn]] void abandon(const char* step, int error);

  std::string path_, temporary_;
  int fd_ = -1;
};

// Writes `content` to `path` atomically (one AtomicFile, one piece).
void write_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace ergopark::io
