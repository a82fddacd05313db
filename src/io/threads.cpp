#include "io/threads.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <system_error>
#include <thread>
#include <vector>

namespace ergopark::io {

std::size_t run_on_threads(std::size_t threads, const std::function<void()>& worker) {
  if (threads <= 1) {
    worker();
    return 1;
  }
  std::vector<std::thread> started;
  started.reserve(threads);
  try {
    while (started.size() < threads) started.emplace_back(worker);
  } catch (const std::system_error& e) {
    spdlog::warn("started {} of {} threads ({}): the others' share goes to those", started.size(), threads, e.what());
  }
  if (started.empty()) worker();
  for (auto& t : started) t.join();
  return std::max<std::size_t>(started.size(), 1);
}

}  // namespace ergopark::io
