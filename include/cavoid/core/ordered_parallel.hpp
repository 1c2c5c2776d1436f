#pragma once
/// @file ordered_parallel.hpp
/// An ordered parallel map over a stream: `jobs` threads compute `work(item)` for the items a
/// source yields, and the results reach `consume` in the source's order, through a reorder
/// buffer of at most `window` results. Memory is bounded by `window` results plus one item
/// per thread, whatever the length of the stream (millions of CDM paths).
///
/// Threads take the next item (the source is called under a lock, one call at a time) only
/// while it is fewer than `window` items ahead of the next result to consume, so a slow item
/// holds the others back instead of letting the buffer grow. `consume` runs on the calling
/// thread, never concurrently with itself; an exception from it, from the source or from
/// `work` stops the threads (items already taken finish) and is rethrown to the caller after
/// they are joined. With jobs == 1 no thread is started: source, work and consume alternate on
/// the calling thread (the reference order of operations).

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "cavoid/core/errors.hpp"

namespace cavoid {

/// The default number of worker threads: std::thread::hardware_concurrency(), at least 1.
inline unsigned default_jobs() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1u : n;
}

namespace detail {

/// The state ordered_parallel_map's threads share (every member under `m`): the reorder ring
/// of `window` results, the counts of items taken and results consumed, the first failure.
template <class Item, class Result>
struct OrderedMapState {
  explicit OrderedMapState(std::size_t w, unsigned jobs) : ring(w), window(w), running(jobs) {}
  std::mutex m;
  std::condition_variable can_take, can_consume;
  std::vector<std::optional<Result>> ring;
  std::size_t window;
  std::size_t taken = 0;     // items handed to threads
  std::size_t consumed = 0;  // results passed to consume
  bool source_done = false, stop = false;
  std::exception_ptr failure;
  unsigned running;

  /// Keeps the first failure and stops everyone (under the lock).
  void fail(std::exception_ptr error) {
    if (!failure) failure = error;
    stop = true;
  }

  /// One worker: take the next item while the window allows, compute it unlocked, file it.
  template <class Source, class Work>
  void work_loop(Source& source, Work& work) {
    std::unique_lock<std::mutex> lock(m);
    while (true) {
      can_take.wait(lock, [&] { return stop || source_done || taken < consumed + window; });
      if (stop || source_done) break;
      std::optional<Item> item;
      try {
        item = source();
      } catch (...) {
        fail(std::current_exception());
        break;
      }
      if (!item) {
        source_done = true;
        break;
      }
      const std::size_t seq = taken++;
      lock.unlock();
      std::optional<Result> r;
      std::exception_ptr error;
      try {
        r.emplace(work(*item));
      } catch (...) {
        error = std::current_exception();
      }
      lock.lock();
      if (error) {
        fail(error);
        break;
      }
      ring[seq % window] = std::move(r);
      if (seq == consumed) can_consume.notify_one();
    }
    --running;
    can_take.notify_all();
    can_consume.notify_one();
  }

  /// The calling thread: pass the results to consume in order, unlocked, until the stream
  /// ends or something fails.
  template <class Consume>
  void consume_loop(Consume& consume) {
    std::unique_lock<std::mutex> lock(m);
    while (true) {
      can_consume.wait(
          lock, [&] { return stop || ring[consumed % window].has_value() || (running == 0 && consumed == taken); });
      if (stop) break;
      if (!ring[consumed % window]) break;  // every thread ended and everything taken was consumed
      Result r = std::move(*ring[consumed % window]);
      ring[consumed % window].reset();
      ++consumed;
      can_take.notify_one();
      lock.unlock();
      try {
        consume(std::move(r));
      } catch (...) {
        lock.lock();
        fail(std::current_exception());
        break;
      }
      lock.lock();
    }
  }

  /// Stop the threads and join them (also when unwinding: nothing the threads use may go out
  /// of scope under them).
  void stop_and_join(std::vector<std::thread>& threads) {
    {
      std::lock_guard<std::mutex> g(m);
      stop = true;
    }
    can_take.notify_all();
    for (auto& t : threads) t.join();
    threads.clear();
  }
};

}  // namespace detail

/// Runs the map. `source()` returns std::optional<Item> (std::nullopt: the stream ended),
/// `work(const Item&)` returns a Result, `consume(Result&&)` is called in order. jobs >= 1 and
/// window >= jobs (cavoid::invalid_argument otherwise).
template <class Source, class Work, class Consume>
void ordered_parallel_map(Source&& source, Work&& work, Consume&& consume, unsigned jobs, std::size_t window) {
  if (jobs < 1) throw invalid_argument("jobs = 0: at least one worker thread is needed");
  if (window < jobs)
    throw invalid_argument("window = " + std::to_string(window) + " is below jobs = " + std::to_string(jobs) +
                           ": the reorder buffer must hold one result per thread");
  using Item = typename std::decay_t<decltype(*source())>;
  using Result = std::decay_t<decltype(work(std::declval<const Item&>()))>;
  if (jobs == 1) {
    while (auto item = source()) consume(work(*item));
    return;
  }
  detail::OrderedMapState<Item, Result> state(window, jobs);
  std::vector<std::thread> threads;
  threads.reserve(jobs);
  struct Joiner {
    detail::OrderedMapState<Item, Result>& state;
    std::vector<std::thread>& threads;
    ~Joiner() { state.stop_and_join(threads); }
  } joiner{state, threads};
  for (unsigned t = 0; t < jobs; ++t) threads.emplace_back([&] { state.work_loop(source, work); });
  state.consume_loop(consume);
  state.stop_and_join(threads);
  if (state.failure) std::rethrow_exception(state.failure);
}

}  // namespace cavoid
