#include "kcvt/parallel.h"

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <exception>
#include <mutex>

namespace kcvt
{

int resolve_thread_count(int requested)
{
  const int hw = std::max(1, tbb::info::default_concurrency());
  return requested <= 0 ? hw : requested;
}

std::size_t chunk_count(std::size_t n, std::size_t grain)
{
  grain = std::max<std::size_t>(grain, 1);
  return (n + grain - 1) / grain;
}

void parallel_chunks(std::size_t n,
  std::size_t grain,
  int threads,
  const std::function<void(std::size_t, std::size_t, std::size_t)>& body)
{
  grain = std::max<std::size_t>(grain, 1);
  const std::size_t nchunks = chunk_count(n, grain);
  if (nchunks == 0)
  {
    return;
  }
  const int nt = resolve_thread_count(threads);
  auto run_chunk = [&](std::size_t c)
  {
    const std::size_t b = c * grain;
    body(c, b, std::min(n, b + grain));
  };
  if (nt == 1 || nchunks == 1)
  {
    for (std::size_t c = 0; c < nchunks; ++c)
    {
      run_chunk(c);
    }
    return;
  }
  std::exception_ptr first;
  std::mutex m;
  tbb::task_arena arena(nt);
  arena.execute(
    [&]
    {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nchunks, 1),
        [&](const tbb::blocked_range<std::size_t>& r)
        {
          for (std::size_t c = r.begin(); c != r.end(); ++c)
          {
            try
            {
              run_chunk(c);
            }
            catch (...)
            {
              std::lock_guard<std::mutex> lock(m);
              if (!first)
              {
                first = std::current_exception();
              }
            }
          }
        });
    });
  if (first)
  {
    std::rethrow_exception(first);
  }
}

void parallel_for(std::size_t n,
  int threads,
  const std::function<void(std::size_t)>& body,
  std::size_t grain)
{
  parallel_chunks(n,
    grain,
    threads,
    [&](std::size_t, std::size_t b, std::size_t e)
    {
      for (std::size_t i = b; i < e; ++i)
      {
        body(i);
      }
    });
}

} // namespace kcvt
