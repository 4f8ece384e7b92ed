#pragma once
// Exceptions and interruptions in OpenMP regions: the first exception any thread throws is
// carried out of the region, and the other threads stop early.
#include <omp.h>

#include <atomic>
#include <exception>
#include <mutex>
#include <optional>

#include "dipte/interrupt.hpp"

namespace dipte::detail {

// The first exception thrown in a parallel region, carried out of it. A worker thread
// that holds `stop_others()` stops at its next check_interrupt() once any thread has failed
// or been interrupted (e.g. in the middle of a long fit of its group).
struct ErrorBox {
  std::exception_ptr error;
  std::mutex mutex;
  std::atomic<bool> stop{false};
  void capture() {
    std::lock_guard<std::mutex> lock(mutex);
    if (!error) error = std::current_exception();
    stop = true;
  }
  void rethrow() const {
    if (error) std::rethrow_exception(error);
  }
  // On the calling thread (OpenMP thread 0) the caller's own scope stays in charge.
  std::optional<InterruptScope> stop_others() {
    if (omp_get_thread_num() == 0) return std::nullopt;
    return std::optional<InterruptScope>(std::in_place, [this] { return !stop.load(std::memory_order_relaxed); }, 0.0);
  }
};

}  // namespace dipte::detail
