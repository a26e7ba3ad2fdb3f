#include "control/worker_pool.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace limbic {

WorkerPool::WorkerPool(int threads) {
  if (threads < 1) throw std::invalid_argument("threads must be at least 1, got " + std::to_string(threads));
  workers_.reserve(static_cast<std::size_t>(threads - 1));
  for (int worker = 1; worker < threads; ++worker) workers_.emplace_back([this, worker] { workerLoop(worker); });
}

WorkerPool::~WorkerPool() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  start_.notify_all();
  for (std::thread& worker : workers_) worker.join();
}

void WorkerPool::runChunk(int worker) {
  const long long n = n_;
  const int begin = static_cast<int>(n * worker / chunks_);
  const int end = static_cast<int>(n * (worker + 1) / chunks_);
  try {
    if (begin < end) (*body_)(begin, end, worker);
  } catch (...) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!error_) error_ = std::current_exception();
  }
}

void WorkerPool::workerLoop(int worker) {
  std::uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
      if (worker >= chunks_) continue;  // this loop has fewer chunks than threads
    }
    runChunk(worker);
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      --pending_;
    }
    done_.notify_one();
  }
}

void WorkerPool::run(int n, int min_chunk, const ChunkBody& body) {
  if (n <= 0) return;
  const int wanted = min_chunk > 0 ? n / min_chunk : n;
  const int chunks = std::max(1, std::min(threads(), wanted));
  if (chunks == 1) {
    body(0, n, 0);
    return;
  }
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    body_ = &body;
    n_ = n;
    chunks_ = chunks;
    pending_ = chunks - 1;
    error_ = nullptr;
    ++generation_;
  }
  start_.notify_all();
  runChunk(0);
  std::exception_ptr error;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return pending_ == 0; });
    body_ = nullptr;
    error = error_;
  }
  if (error) std::rethrow_exception(error);
}

void forEachChunk(WorkerPool* pool, int n, int min_chunk, const WorkerPool::ChunkBody& body) {
  if (pool) {
    pool->run(n, min_chunk, body);
  } else if (n > 0) {
    body(0, n, 0);
  }
}

}  // namespace limbic
