#pragma once
// A fixed-capacity FIFO for events a part has scheduled but not yet applied
// (encoder edges, serial bytes). No allocation after construction, so parts
// can queue from inside simavr callbacks.
#include <array>
#include <cstddef>

namespace cosim {

template <typename T, std::size_t kCapacity>
class RingQueue {
  static_assert(kCapacity > 0 && (kCapacity & (kCapacity - 1)) == 0, "capacity must be a power of two");

 public:
  bool empty() const noexcept { return head_ == tail_; }
  bool full() const noexcept { return tail_ - head_ == kCapacity; }
  std::size_t size() const noexcept { return tail_ - head_; }
  static constexpr std::size_t capacity() noexcept { return kCapacity; }

  // Returns false (and drops the item) when full.
  bool push(const T& item) noexcept {
    if (full()) return false;
    items_[tail_++ & (kCapacity - 1)] = item;
    return true;
  }
  const T& front() const noexcept { return items_[head_ & (kCapacity - 1)]; }
  const T& back() const noexcept { return items_[(tail_ - 1) & (kCapacity - 1)]; }
  void pop() noexcept { ++head_; }
  void pop_back() noexcept { --tail_; }
  void clear() noexcept { head_ = tail_ = 0; }

 private:
  std::array<T, kCapacity> items_{};
  std::size_t head_ = 0;  // both only grow; masked on access
  std::size_t tail_ = 0;
};

}  // namespace cosim
