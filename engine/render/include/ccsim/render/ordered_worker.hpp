#pragma once
// A worker thread that processes items strictly in the order they were pushed, from a bounded queue: the stage
// threads of the render pipeline (the frame sink's render thread, the video writer's encoder thread). The
// producer blocks while `capacity` items wait, so memory stays flat; the worker's first failure is kept and
// rethrown to the producer at its next push() or at finish(); items the worker is done with can be taken back
// for reuse (recycled()), so large buffers are not reallocated every time; a worker whose producer never asks for
// them keeps none.
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

namespace ccsim::render {

template <class T>
class OrderedWorker {
 public:
  // `process` runs on the worker thread for every item, in order; `on_exit` runs there once, last (even after
  // a failure). Both may throw: the first exception stops the worker and reaches the producer.
  OrderedWorker(std::size_t capacity, std::function<void(T&)> process, std::function<void()> on_exit = {})
      : capacity_(capacity), process_(std::move(process)), on_exit_(std::move(on_exit)),
        thread_([this] { run(); }) {}
  // Without finish(): what is still queued is dropped, the item in progress completes.
  ~OrderedWorker() { stop(true); }
  OrderedWorker(const OrderedWorker&) = delete;
  OrderedWorker& operator=(const OrderedWorker&) = delete;

  void push(T item) {
    {
      std::unique_lock lock(mutex_);
      space_.wait(lock, [&] { return queue_.size() < capacity_ || error_ != nullptr || closing_; });
      if (error_ != nullptr) std::rethrow_exception(error_);
      if (closing_) throw std::logic_error("OrderedWorker: push after finish");
      queue_.push_back(std::move(item));
    }
    work_.notify_one();
  }

  // An item the worker has processed, to refill (a default T when there is none).
  T recycled() {
    std::lock_guard lock(mutex_);
    recycling_ = true;
    if (spare_.empty()) return T{};
    T item = std::move(spare_.back());
    spare_.pop_back();
    return item;
  }

  // Processes everything queued, ends the thread, then rethrows the worker's failure if there was one.
  void finish() {
    stop(false);
    if (error_ != nullptr) std::rethrow_exception(error_);
  }

 private:
  void stop(bool discard) {
    {
      std::lock_guard lock(mutex_);
      closing_ = true;
      if (discard) queue_.clear();
    }
    work_.notify_all();
    if (thread_.joinable()) thread_.join();
  }

  void fail(std::exception_ptr e) {
    std::lock_guard lock(mutex_);
    if (error_ == nullptr) error_ = std::move(e);
    queue_.clear();
    closing_ = true;
  }

  void run() {
    for (;;) {
      T item;
      {
        std::unique_lock lock(mutex_);
        work_.wait(lock, [&] { return !queue_.empty() || closing_; });
        if (queue_.empty()) break;
        item = std::move(queue_.front());
        queue_.pop_front();
      }
      space_.notify_one();  // a place is free: the producer prepares the next item while this one is processed
      try {
        process_(item);
        std::lock_guard lock(mutex_);
        if (recycling_ && spare_.size() < capacity_) spare_.push_back(std::move(item));
      } catch (...) {
        fail(std::current_exception());
        break;
      }
    }
    if (on_exit_) {
      try {
        on_exit_();
      } catch (...) {
        fail(std::current_exception());
      }
    }
    space_.notify_all();
  }

  const std::size_t capacity_;
  const std::function<void(T&)> process_;
  const std::function<void()> on_exit_;
  std::mutex mutex_;
  std::condition_variable work_, space_;
  std::deque<T> queue_;
  std::vector<T> spare_;
  bool recycling_ = false;  // the producer has asked for a spare: keep them from now on
  bool closing_ = false;
  std::exception_ptr error_;
  std::thread thread_;  // last: started once everything above exists
};

}  // namespace ccsim::render
