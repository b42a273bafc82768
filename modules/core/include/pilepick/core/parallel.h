#pragma once
/// \file
/// \brief Independent jobs over a range of indices, on a few threads.
#include <cstddef>
#include <functional>

namespace pilepick {

/// \brief Calls `job(k)` once for every k in [0, count), on up to `threads` threads (0: one
/// per core), in no fixed order: what each call writes must depend on k alone. The first
/// exception stops handing out indices and is rethrown once every thread is done.
void forEachIndex(std::size_t count, int threads, const std::function<void(std::size_t)>& job);

}  // namespace pilepick
