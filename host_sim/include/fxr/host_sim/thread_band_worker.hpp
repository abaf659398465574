// The second core of fxr/dual_band_driver.hpp on the host: a std::thread that runs one
// BandJob at a time. start() hands a job over under a mutex and wakes the thread; wait()
// blocks until the thread has run it. The mutex orders the memory: what the job wrote is
// visible to the caller after wait(), what the caller wrote before start() to the job.
#ifndef FXR_HOST_SIM_THREAD_BAND_WORKER_HPP
#define FXR_HOST_SIM_THREAD_BAND_WORKER_HPP

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>

#include "fxr/dual_band_driver.hpp"

namespace fxr::host_sim {

class ThreadBandWorker {
 public:
  ThreadBandWorker() : thread_([this] { serve(); }) {}
  ~ThreadBandWorker() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      quit_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  ThreadBandWorker(const ThreadBandWorker&) = delete;
  ThreadBandWorker& operator=(const ThreadBandWorker&) = delete;
  ThreadBandWorker(ThreadBandWorker&&) = delete;
  ThreadBandWorker& operator=(ThreadBandWorker&&) = delete;

  /// The thread begins job.run(job.context). One job at a time: wait() before the next.
  void start(const BandJob& job) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      job_ = job;
      ++started_;
    }
    wake_.notify_all();
  }

  /// Until the last started job has returned.
  void wait() {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return finished_ == started_; });
  }

  /// Jobs run so far.
  uint64_t jobs() {
    std::lock_guard<std::mutex> lock(mutex_);
    return finished_;
  }

 private:
  void serve() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      wake_.wait(lock, [this] { return quit_ || started_ != finished_; });
      if (started_ == finished_) {
        return;  // quit, nothing pending
      }
      const BandJob job = job_;
      lock.unlock();
      job.run(job.context);
      lock.lock();
      ++finished_;
      done_.notify_all();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  BandJob job_;
  uint64_t started_ = 0;
  uint64_t finished_ = 0;
  bool quit_ = false;
  std::thread thread_;  // last: starts after the members it uses are made
};

}  // namespace fxr::host_sim

#endif  // FXR_HOST_SIM_THREAD_BAND_WORKER_HPP
