#pragma once
// Running one worker function on several threads. A thread the system will not start (a process or
// memory limit: --threads 1024 on a small container) is not an error: the work is shared by those that
// did start, and results never depend on how many ran.
#include <cstddef>
#include <functional>

namespace ergopark::io {

// Runs `worker` on `threads` threads of their own (on the calling thread when threads <= 1, or when
// none could be started) and joins them all; returns how many ran it. `worker` must share out its
// work itself (each call takes items until none are left) and must not throw.
std::size_t run_on_threads(std::size_t threads, const std::function<void()>& worker);

}  // namespace ergopark::io
