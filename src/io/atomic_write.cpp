#include "io/atomic_write.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace ergopark::io {

AtomicFile::AtomicFile(const std::filesystem::path& path) : path_(path.string()), temporary_(path_ + ".tmp.XXXXXX") {
  fd_ = ::mkstemp(temporary_.data());
  if (fd_ < 0) {
    temporary_.clear();  // nothing was created
    abandon("create", errno);
  }
  // mkstemp makes 0600; results are for others to read. (Not less the umask: reading it means setting
  // it, which would race with other threads creating files.)
  if (::fchmod(fd_, 0644) != 0) abandon("permissions", errno);
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!temporary_.empty()) ::unlink(temporary_.c_str());
}

void AtomicFile::write(std::string_view piece) {
  for (const char *p = piece.data(), *end = p + piece.size(); p < end;) {
    const ssize_t n = ::write(fd_, p, static_cast<std::size_t>(end - p));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) abandon("write", errno);
    p += n;
  }
}

void AtomicFile::commit() {
  const int fd = std::exchange(fd_, -1);
  if (::close(fd) != 0) abandon("close", errno);
  if (::rename(temporary_.c_str(), path_.c_str()) != 0) abandon("rename", errno);
  temporary_.clear();
}

void AtomicFile::abandon(const char* step, int error) {
  if (fd_ >= 0) ::close(std::exchange(fd_, -1));
  if (!temporary_.empty()) ::unlink(std::exchange(temporary_, std::string()).c_str());
  throw std::runtime_error("cannot write " + path_ + " (" + step + "): " + std::strerror(error));
}

void write_atomically(const std::filesystem::path& path, std::string_view content) {
  AtomicFile file(path);
  file.write(content);
  file.commit();
}

}  // namespace ergopark::io
