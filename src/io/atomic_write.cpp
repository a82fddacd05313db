#include "io/atomic_write.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

namespace ergopark::io {

void write_atomically(const std::filesystem::path& path, std::string_view content) {
  std::string temporary = path.string() + ".tmp.XXXXXX";
  const auto fail = [&](const char* step, int error) {
    throw std::runtime_error("cannot write " + path.string() + " (" + step + "): " + std::strerror(error));
  };
  const int fd = ::mkstemp(temporary.data());
  if (fd < 0) fail("create", errno);
  const auto abandon = [&](const char* step) {
    const int error = errno;
    ::close(fd);
    ::unlink(temporary.c_str());
    fail(step, error);
  };
  // mkstemp makes 0600; results are for others to read. (Not less the umask: reading it means setting
  // it, which would race with other threads creating files.)
  if (::fchmod(fd, 0644) != 0) abandon("permissions");
  for (const char* p = content.data(), *end = p + content.size(); p < end;) {
    const ssize_t n = ::write(fd, p, static_cast<std::size_t>(end - p));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) abandon("write");
    p += n;
  }
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    fail("close", error);
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    fail("rename", error);
  }
}

}  // namespace ergopark::io
