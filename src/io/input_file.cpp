#include "io/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace ergopark::io {

std::string kind_of(unsigned mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  return "not a regular file";
}

namespace {

std::string limit_text() { return std::to_string(kInputLimitBytes >> 20) + " MiB"; }

// An open descriptor of `file`, checked to be a regular file within the limit; closed on destruction.
class CheckedFile {
 public:
  explicit CheckedFile(const std::filesystem::path& file) : file_(file) {
    // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer.
    fd_ = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (fd_ < 0) throw InputFileError(file, std::string("cannot open: ") + std::strerror(errno), true);
    struct stat info {};
    if (::fstat(fd_, &info) != 0) fail(std::string("cannot stat: ") + std::strerror(errno));
    if (!S_ISREG(info.st_mode)) fail("is " + kind_of(info.st_mode) + ", expected a regular file");
    if (static_cast<std::uintmax_t>(info.st_size) > kInputLimitBytes) fail(too_large());
    size_ = static_cast<std::size_t>(info.st_size);
  }
  CheckedFile(const CheckedFile&) = delete;
  CheckedFile& operator=(const CheckedFile&) = delete;
  ~CheckedFile() { ::close(fd_); }

  std::string read_all() {
    std::string text;
    text.reserve(size_);
    char buffer[1 << 16];
    for (;;) {
      const ssize_t n = ::read(fd_, buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;  // the stop handlers' flag is checked by the caller's loop
      if (n < 0) fail(std::string("cannot read: ") + std::strerror(errno));
      if (n == 0) return text;
      if (text.size() + static_cast<std::size_t>(n) > kInputLimitBytes) fail(too_large());
      text.append(buffer, static_cast<std::size_t>(n));
    }
  }

 private:
  [[noreturn]] void fail(const std::string& reason) {
    ::close(fd_);
    fd_ = -1;
    throw InputFileError(file_, reason);
  }
  std::string too_large() const { return "is larger than the " + limit_text() + " limit for an input file"; }

  std::filesystem::path file_;
  int fd_ = -1;
  std::size_t size_ = 0;
};

}  // namespace

InputFileError::InputFileError(std::filesystem::path file, std::string reason, bool cannot_open)
    : std::runtime_error(file.string() + ": " + reason), file_(std::move(file)), reason_(std::move(reason)),
      cannot_open_(cannot_open) {}

std::string read_input(const std::filesystem::path& file) { return CheckedFile(file).read_all(); }

void check_input(const std::filesystem::path& file) { CheckedFile checked(file); }

}  // namespace ergopark::io
