// A minimal parallel loop over independent work items. Results do not depend on the thread
// count or scheduling as long as item i's work depends only on i.
#pragma once
#include <functional>

namespace tessera::evcs {

// Runs fn(i) for every i in [0, n) on up to `threads` threads (1 = in the caller).
void parallel_for(int n, int threads, const std::function<void(int)>& fn);

}  // namespace tessera::evcs
