#pragma once
// The one way ergopark reads an input file (scenarios, layout.json, the network's XML, checkpoints, data
// tables, the files a checkpoint fingerprints), and the check of every file SUMO will open itself: a
// regular file (a symlink to one is fine) of at most kInputLimitBytes. A FIFO would block the open or
// the read forever, /dev/zero would read forever and a directory or socket cannot be read at all; the
// open is O_NONBLOCK and the kind is taken from fstat of what was opened (no window between a stat and
// the open), so nothing here waits on a writer that never comes.
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace ergopark::io {

// 1 GiB: above the largest SUMO net of a metropolitan area and any scenario or survey table, below what
// would end in std::bad_alloc on a small machine.
inline constexpr std::uintmax_t kInputLimitBytes = std::uintmax_t{1} << 30;

// Bad input: the file is not there, not a regular file, too large or cannot be read. what() is
// "<file>: <reason>"; reason() is the reason alone ("is a FIFO (named pipe), expected a regular file").
class InputFileError : public std::runtime_error {
 public:
  InputFileError(std::filesystem::path file, std::string reason, bool cannot_open = false);
  const std::filesystem::path& file() const { return file_; }
  const std::string& reason() const { return reason_; }
  bool cannot_open() const { return cannot_open_; }  // missing, or no permission (callers say what they expected)

 private:
  std::filesystem::path file_;
  std::string reason_;
  bool cannot_open_;
};

// What a file of this st_mode is, for messages ("a FIFO (named pipe)", "a character device", ...).
std::string kind_of(unsigned mode);

// The whole of `file`, bytes as they are. Reads at most kInputLimitBytes + 1 bytes (a file growing
// while read is refused too). Throws InputFileError.
std::string read_input(const std::filesystem::path& file);

// Throws InputFileError unless `file` is a readable regular file of at most kInputLimitBytes; for files
// another program (SUMO) opens.
void check_input(const std::filesystem::path& file);

}  // namespace ergopark::io
