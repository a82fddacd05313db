#include "app/output_paths.hpp"

#include "io/input_file.hpp"
#include "scenario/input_error.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <system_error>

namespace ergopark::app {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void refuse(const std::string& option, const fs::path& path, const std::string& message) {
  throw scenario::InputError({scenario::Problem{"command line", 0, 0, option, path.string() + ": " + message}});
}

// The path with every symlink resolved (as far as it exists), so that two names of one file compare equal.
fs::path resolved(const fs::path& p) {
  std::error_code error;
  const fs::path r = fs::weakly_canonical(fs::absolute(p), error);
  return error ? fs::absolute(p).lexically_normal() : r;
}

bool within(const fs::path& dir, const fs::path& inside) {
  const auto [end, rest] = std::mismatch(dir.begin(), dir.end(), inside.begin(), inside.end());
  return end == dir.end();
}

void lock(const fs::path& out, const std::string& option) {
  const int fd = ::open(out.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) refuse(option, out, std::string("cannot open: ") + std::strerror(errno));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(fd);
    if (error == EWOULDBLOCK)
      refuse(option, out, "another ergopark process is writing there (wait for it, or choose another directory)");
    refuse(option, out, std::string("cannot lock: ") + std::strerror(error));
  }
  // fd stays open: the lock lives as long as the process, and the kernel releases it however that ends.
}

}  // namespace

void claim_output_directory(const fs::path& out, bool overwrite, const std::vector<fs::path>& inputs,
                            const std::string& option) {
  const fs::file_status status = fs::status(out);
  if (fs::exists(status) && !fs::is_directory(status)) refuse(option, out, "exists and is not a directory");
  const fs::path dir = resolved(out);
  for (const fs::path& input : inputs) {
    const fs::path source = resolved(input);
    if (within(dir, source)) refuse(option, out, "holds " + input.string() + ", an input of this command");
    if (fs::is_directory(source) && within(source, dir))
      refuse(option, out, "is inside " + input.string() + ", an input folder of this command");
  }
  const bool empty = !fs::exists(status) || fs::is_empty(out);
  if (!empty && !overwrite)
    refuse(option, out, "is not empty (an earlier result?): choose another directory, or --overwrite to replace it wholly");
  if (!empty && within(dir, fs::current_path())) refuse(option, out, "holds the working directory: --overwrite would remove it");
  fs::create_directories(out);
  lock(out, option);
  if (!empty)
    for (const auto& entry : fs::directory_iterator(out)) fs::remove_all(entry.path());
}

void lock_output_directory(const fs::path& out, const std::string& option) { lock(out, option); }

void check_output_file(const fs::path& file, const std::vector<fs::path>& inputs, const std::string& option) {
  struct stat info {};
  if (::stat(file.c_str(), &info) == 0 && !S_ISREG(info.st_mode))
    refuse(option, file, "exists and is " + io::kind_of(info.st_mode) + ", not a file ergopark may replace");
  const fs::path target = resolved(file);
  for (const fs::path& input : inputs)
    if (resolved(input) == target) refuse(option, file, "is " + input.string() + ", an input of this command");
}

}  // namespace ergopark::app
