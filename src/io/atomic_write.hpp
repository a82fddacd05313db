#pragma once
// The one way ergopark writes a file: to a fresh temporary name beside its target, then renamed over
// it, so that an interrupted run never leaves a truncated file and a name planted in the output
// directory (a symlink to elsewhere) is replaced, never written through.
#include <filesystem>
#include <string_view>

namespace ergopark::io {

// Writes `content` to `path` atomically. The temporary is created by mkstemp (O_EXCL: a planted
// symlink is never followed) with mode 0644. Throws std::runtime_error naming the file
// and the system's reason ("No space left on device") if any step fails; the temporary is removed.
void write_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace ergopark::io
