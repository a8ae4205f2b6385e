#pragma once
// A list of trivially copyable values in one pointer's room: the goal
// network's per-goal lists (planner/include/tenon/planner/goal_network.hpp).
// A network holds one node per candidate pairing (110,040 on the 892-task
// benchmark, benchmarks/README.md), and most lists are empty: as
// `std::vector`s (three pointers each) they made a node 360 bytes, mostly
// zeros that still cost a first touch of their pages. Here an empty list is
// a null pointer, and a list's size and capacity live in front of its
// elements on the heap. The list itself is PodList (pod_list.hpp).

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <utility>

#include "tenon/planner/pod_list.hpp"

namespace tenon::planner {

/// PodList's storage of one pointer to a heap block: its size, its
/// capacity, then the elements; null when nothing was ever held.
template <typename T>
class HeapBlockStorage {
  static_assert(alignof(T) <= alignof(std::max_align_t), "the block is malloc-aligned");

 public:
  static constexpr bool kConvertsToVector = false;

  HeapBlockStorage() = default;
  HeapBlockStorage(const HeapBlockStorage&) = delete;
  HeapBlockStorage& operator=(const HeapBlockStorage&) = delete;

  std::size_t size() const { return block_ ? block_->size : 0; }
  std::size_t capacity() const { return block_ ? block_->capacity : 0; }
  T* data() const { return block_ ? Elements() : nullptr; }
  void SetSize(std::size_t n) {
    if (block_) block_->size = static_cast<std::uint32_t>(n);
  }
  void Grow(std::size_t n) {
    void* p = std::realloc(block_, kOffset + n * sizeof(T));
    if (p == nullptr) throw std::bad_alloc();
    const bool fresh = block_ == nullptr;
    block_ = static_cast<Block*>(p);
    if (fresh) block_->size = 0;
    block_->capacity = static_cast<std::uint32_t>(n);
  }
  void Release() {
    std::free(block_);
    block_ = nullptr;
  }
  void Take(HeapBlockStorage& other) { block_ = std::exchange(other.block_, nullptr); }

 private:
  struct Block {
    std::uint32_t size;
    std::uint32_t capacity;
  };
  /// The elements start at the first multiple of T's alignment past the header.
  static constexpr std::size_t kOffset = (sizeof(Block) + alignof(T) - 1) / alignof(T) * alignof(T);

  T* Elements() const { return reinterpret_cast<T*>(reinterpret_cast<char*>(block_) + kOffset); }

  Block* block_ = nullptr;
};

template <typename T>
using CompactList = PodList<T, HeapBlockStorage<T>>;

}  // namespace tenon::planner
