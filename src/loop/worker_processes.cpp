#include "loop/worker_processes.hpp"

#include "loop/interrupt.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

namespace ergopark::loop {
namespace {

enum class Message : std::uint64_t { batch, steps, interrupted, failed, done };

struct Header {
  Message type;
  std::uint64_t value;  // batch index, or steps finished
  std::uint64_t bytes;  // payload size
};

// Moves `size` bytes through `io` (::read or ::write), resuming after partial transfers and signals;
// false on end of file or an error before the last byte.
template <class Io, class Byte>
bool transfer_all(Io io, int fd, Byte* p, std::size_t size) {
  while (size > 0) {
    const ssize_t n = io(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

bool write_all(int fd, const void* data, std::size_t size) {
  return transfer_all(::write, fd, static_cast<const char*>(data), size);
}
bool read_all(int fd, void* data, std::size_t size) { return transfer_all(::read, fd, static_cast<char*>(data), size); }

void send(int fd, Message type, std::uint64_t value, const void* payload = nullptr, std::size_t bytes = 0) {
  const Header h{type, value, bytes};
  if (!write_all(fd, &h, sizeof h) || (bytes > 0 && !write_all(fd, payload, bytes))) ::_exit(3);
}

// The worker: runs the batches the parent sends on `orders` (one index each, until end of file).
[[noreturn]] void work(int fd, int orders, const FeedbackLoop& loop, const PlantFactory& make_plant,
                       const SignalLayout& layout, const EnsembleOptions& options) {
  try {
    const std::unique_ptr<Plant> plant = make_plant();
    StepStatistics stats;  // made by run_batch
    std::vector<double> data;
    std::uint64_t b = 0;
    while (read_all(orders, &b, sizeof b)) {
      run_batch(loop, *plant, layout, options, b, stats, [fd](std::size_t n) { send(fd, Message::steps, n); });
      data.resize(stats.flat_size());  // the last batch may hold fewer runs
      stats.write_flat(data);
      send(fd, Message::batch, b, data.data(), data.size() * sizeof(double));
    }
    send(fd, Message::done, 0);
  } catch (const Interrupted&) {
    send(fd, Message::interrupted, 0);
  } catch (const std::exception& e) {
    send(fd, Message::failed, 0, e.what(), std::strlen(e.what()));
  } catch (...) {
    send(fd, Message::failed, 0, "unknown error", 13);
  }
  ::_exit(0);
}

// A worker's standard error, passed on to the parent's as it comes, with its last line kept: a worker
// that dies (an assertion, std::terminate, a crash) often says why there and nowhere else.
class WorkerStderr {
 public:
  // Non-blocking: a process the worker started (sumo-gui) may hold the pipe open after the worker died.
  explicit WorkerStderr(int fd) : fd_(fd) { ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) | O_NONBLOCK); }
  int fd() const { return fd_; }
  // Passes on what is there; false when nothing was (closed at end of file).
  bool pass_on() {
    char buffer[4096];
    const ssize_t n = fd_ < 0 ? 0 : ::read(fd_, buffer, sizeof buffer);
    if (n < 0) return errno == EINTR;
    if (n == 0) {
      close();
      return false;
    }
    write_all(STDERR_FILENO, buffer, static_cast<std::size_t>(n));
    recent_.append(buffer, static_cast<std::size_t>(n));
    if (recent_.size() > 2 * sizeof buffer) recent_.erase(0, recent_.size() - sizeof buffer);
    return true;
  }
  void drain() {
    while (pass_on()) {
    }
  }
  void close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  std::string last_line() const {
    const std::size_t end = recent_.find_last_not_of("\n ");
    if (end == std::string::npos) return "";
    const std::size_t newline = recent_.rfind('\n', end);
    const std::size_t start = newline == std::string::npos ? 0 : newline + 1;
    return recent_.substr(start, end + 1 - start);
  }

 private:
  int fd_;
  std::string recent_;  // the last few kB it wrote
};

// Why worker w (reaped with `status`) ended without a last message: a stop that killed it (SUMO may
// have put back the default action of SIGINT/SIGTERM) is the stop, anything else a failure that names
// its signal or exit status, and the last line it wrote on its standard error.
std::exception_ptr death_of(std::size_t w, pid_t pid, int status, const std::string& last_line) {
  const std::string who = "worker process " + std::to_string(w) + " (pid " + std::to_string(pid) + ")";
  const std::string said = last_line.empty() ? "" : "; its last message: " + last_line;
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    if (stop_requested() && (sig == SIGINT || sig == SIGTERM)) return std::make_exception_ptr(Interrupted());
    return std::make_exception_ptr(std::runtime_error(who + " was killed by signal " + std::to_string(sig) + " (" +
                                                      ::strsignal(sig) + ")" + said));
  }
  return std::make_exception_ptr(std::runtime_error(who + " exited with status " + std::to_string(WEXITSTATUS(status)) +
                                                    " before reporting" + said));
}

}  // namespace

std::exception_ptr run_in_worker_processes(const FeedbackLoop& loop, const PlantFactory& make_plant,
                                           const SignalLayout& layout, const EnsembleOptions& options,
                                           OrderedMerge& merge) {
  const std::size_t first = merge.next();
  const std::size_t workers = std::min(options.workers, options.batches() - first);
  std::signal(SIGPIPE, SIG_IGN);  // a worker that died: the failed write says so, no signal needed
  const pid_t parent = ::getpid();
  std::vector<pid_t> pids;
  std::vector<pollfd> fds;      // results, worker -> parent
  std::vector<int> orders;      // batch indices, parent -> worker
  std::vector<WorkerStderr> stderrs;
  for (std::size_t w = 0; w < workers; ++w) {
    int results[2], commands[2], errors[2];
    if (::pipe(results) != 0 || ::pipe(commands) != 0 || ::pipe(errors) != 0)
      throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error(std::string("cannot start a worker process: ") + std::strerror(errno));
    if (pid == 0) {
      // A worker ends with its parent, even one SIGKILLed (nothing else would tell it); if the parent
      // died before this took effect, getppid already names another process.
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != parent) ::_exit(1);
      // Ctrl-C reaches the whole process group: the parent alone decides, and stops the workers with
      // SIGTERM once it has heard what they finished.
      std::signal(SIGINT, SIG_IGN);
      ::close(results[0]);
      ::close(commands[1]);
      ::close(errors[0]);
      ::dup2(errors[1], STDERR_FILENO);
      ::close(errors[1]);
      for (const pollfd& other : fds) ::close(other.fd);
      for (int other : orders) ::close(other);
      for (const WorkerStderr& other : stderrs) ::close(other.fd());
      work(results[1], commands[0], loop, make_plant, layout, options);
    }
    ::close(results[1]);
    ::close(commands[0]);
    ::close(errors[1]);
    pids.push_back(pid);
    fds.push_back(pollfd{results[0], POLLIN, 0});
    orders.push_back(commands[1]);
    stderrs.emplace_back(errors[0]);
  }
  // Batches go to whichever worker is free (SUMO runs vary in length); an order that cannot be sent
  // (no batches left, or a failure) closes the worker's order pipe, which ends it.
  std::size_t next_batch = first;
  const auto give_work = [&](std::size_t w) {
    if (orders[w] < 0) return;
    const std::uint64_t b = next_batch;
    if (next_batch < options.batches() && !stop_requested() && write_all(orders[w], &b, sizeof b)) {
      ++next_batch;
      return;
    }
    ::close(orders[w]);
    orders[w] = -1;
  };
  for (std::size_t w = 0; w < workers; ++w) give_work(w);

  std::exception_ptr error;
  std::size_t steps_done = first * options.runs_per_batch * options.steps;
  StepStatistics received;  // each batch's table, read in place
  const auto fail = [&](std::exception_ptr e) {
    if (!error) error = e;
    next_batch = options.batches();
    for (pid_t pid : pids)
      if (pid > 0) ::kill(pid, SIGTERM);  // the others stop at their next step
  };
  std::size_t open = fds.size();
  bool forwarded = false;
  std::vector<pollfd> polled;  // the results, then the workers' standard errors
  while (open > 0) {
    polled = fds;
    for (const WorkerStderr& e : stderrs) polled.push_back(pollfd{e.fd(), POLLIN, 0});
    if (::poll(polled.data(), polled.size(), 100) < 0 && errno != EINTR) break;
    for (std::size_t w = 0; w < workers; ++w) {
      fds[w].revents = polled[w].revents;
      if (polled[workers + w].revents & (POLLIN | POLLHUP | POLLERR)) stderrs[w].pass_on();
    }
    if (stop_requested() && !forwarded) {
      // A signal that reached only this process (kill PID rather than the terminal's process group).
      for (pid_t pid : pids)
        if (pid > 0) ::kill(pid, SIGTERM);
      forwarded = true;
    }
    for (std::size_t w = 0; w < fds.size(); ++w) {
      pollfd& f = fds[w];
      if (f.fd < 0 || !(f.revents & (POLLIN | POLLHUP | POLLERR))) continue;
      Header h{};
      std::vector<char> payload;
      bool ok = read_all(f.fd, &h, sizeof h);
      if (ok && h.bytes > 0) {
        payload.resize(h.bytes);
        ok = read_all(f.fd, payload.data(), payload.size());
      }
      if (!ok || h.type == Message::done || h.type == Message::interrupted || h.type == Message::failed) {
        if (!ok) {
          const pid_t pid = pids[w];
          int status = 0;
          ::waitpid(pid, &status, 0);
          pids[w] = -1;  // reaped: never signalled or waited for again
          stderrs[w].drain();  // a dead worker's pipe ends: all it said is there
          fail(death_of(w, pid, status, stderrs[w].last_line()));
        }
        if (ok && h.type == Message::interrupted) fail(std::make_exception_ptr(Interrupted()));
        if (ok && h.type == Message::failed) fail(std::make_exception_ptr(std::runtime_error(std::string(payload.begin(), payload.end()))));
        ::close(f.fd);
        f.fd = -1;
        --open;
        continue;
      }
      if (h.type == Message::steps) {
        steps_done += h.value;
        if (options.on_progress) options.on_progress(steps_done);
      } else {
        if (!error) {
          const std::span<const double> data(reinterpret_cast<const double*>(payload.data()), payload.size() / sizeof(double));
          received.ensure_shape(options.steps, layout.size());  // the merge may have kept the last one
          received.read_flat(data);
          try {
            merge.offer(h.value, received);  // may write a checkpoint, which may fail (a full disk)
          } catch (...) {
            fail(std::current_exception());  // stops the workers; what merged before is still kept
          }
        }
        give_work(w);
      }
    }
  }
  for (int o : orders)
    if (o >= 0) ::close(o);
  for (pid_t pid : pids)
    if (pid > 0) ::waitpid(pid, nullptr, 0);
  for (WorkerStderr& e : stderrs) {
    e.drain();
    e.close();
  }
  return error;
}

}  // namespace ergopark::loop
