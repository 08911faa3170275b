#ifndef KCVT_PARALLEL_H
#define KCVT_PARALLEL_H
//! \file parallel.h
//! \brief Deterministic parallel loops over index ranges (oneTBB behind the scenes).
//!
//! Determinism rule used across Core: the range [0, n) is cut into chunks that depend only
//! on n and \p grain, never on the number of threads; per-chunk results are reduced in
//! chunk order by the caller. So a run with 1 thread and with N threads gives bit-identical
//! output.

#include <cstddef>
#include <functional>

namespace kcvt
{

//! Number of worker threads to use for a request of \p requested (0 = all hardware threads).
int resolve_thread_count(int requested);

//! Number of chunks parallel_chunks() will use for n items and this grain (>= 1 when n > 0).
std::size_t chunk_count(std::size_t n, std::size_t grain);

//! Calls body(chunk, begin, end) for every chunk of [0, n) of size \p grain (the last one
//! shorter), on up to \p threads threads (0 = all). Chunk boundaries do not depend on
//! \p threads. Chunks run in order on the calling thread when one thread is used or there
//! is one chunk. An exception thrown by body is rethrown in the caller: on one thread at
//! once (the later chunks do not run); on several, the first one caught, after the other
//! chunks have run.
void parallel_chunks(std::size_t n,
  std::size_t grain,
  int threads,
  const std::function<void(std::size_t chunk, std::size_t begin, std::size_t end)>& body);

//! Calls body(i) for every i in [0, n) (parallel_chunks() with \p grain items per chunk);
//! per-item work must write only to item i's slot.
void parallel_for(std::size_t n,
  int threads,
  const std::function<void(std::size_t i)>& body,
  std::size_t grain = 256);

} // namespace kcvt

#endif
