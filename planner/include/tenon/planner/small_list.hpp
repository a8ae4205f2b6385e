#pragma once
// A list of trivially copyable values that keeps its first N in place: the
// goal network's per-candidate lists (planner/include/tenon/planner/
// goal_network.hpp). A network holds one node per admitted pairing
// (110,040 on the 892-task benchmark, benchmarks/README.md), each with one
// or two mating pairs and one rule name: as heap lists they cost two
// allocations a node, and the first touch of their pages. Held in the node,
// they cost neither; a longer list moves to the heap. The list itself is
// PodList (pod_list.hpp).

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>

#include "tenon/planner/pod_list.hpp"

namespace tenon::planner {

/// PodList's storage of N elements in place, or a heap block once more are
/// held (then the capacity is the block's room).
template <typename T, std::size_t N>
class InPlaceStorage {
  static_assert(N > 0, "InPlaceStorage keeps at least one element in place");

 public:
  /// Mating pairs were a std::vector<MatingPair>: they still convert to one.
  static constexpr bool kConvertsToVector = true;

  InPlaceStorage() = default;
  InPlaceStorage(const InPlaceStorage&) = delete;
  InPlaceStorage& operator=(const InPlaceStorage&) = delete;

  std::size_t size() const { return size_; }
  std::size_t capacity() const { return OnHeap() ? capacity_ : N; }
  T* data() { return OnHeap() ? storage_.heap : storage_.in_place; }
  const T* data() const { return OnHeap() ? storage_.heap : storage_.in_place; }
  void SetSize(std::size_t n) { size_ = static_cast<std::uint32_t>(n); }
  /// Moves the elements to a heap block of room `n` (> N).
  void Grow(std::size_t n) {
    void* p = OnHeap() ? std::realloc(storage_.heap, n * sizeof(T)) : std::malloc(n * sizeof(T));
    if (p == nullptr) throw std::bad_alloc();
    if (!OnHeap()) std::memcpy(p, static_cast<const void*>(storage_.in_place), size_ * sizeof(T));
    storage_.heap = static_cast<T*>(p);
    capacity_ = static_cast<std::uint32_t>(n);
  }
  void Release() {
    if (OnHeap()) std::free(storage_.heap);
    capacity_ = 0;
    size_ = 0;
  }
  void Take(InPlaceStorage& other) {
    size_ = other.size_;
    capacity_ = other.capacity_;
    if (other.OnHeap())
      storage_.heap = other.storage_.heap;
    else
      std::memcpy(static_cast<void*>(storage_.in_place), other.storage_.in_place, sizeof(storage_.in_place));
    other.capacity_ = 0;
    other.size_ = 0;
  }

 private:
  bool OnHeap() const { return capacity_ != 0; }

  // Either the heap block or the elements in place; the union's own
  // constructor lets it be made whatever T's default is.
  union Storage {
    Storage() : heap(nullptr) {}
    T* heap;
    T in_place[N];
  } storage_;
  std::uint32_t size_ = 0;
  std::uint32_t capacity_ = 0;  ///< the heap block's room; 0 while in place
};

template <typename T, std::size_t N>
using SmallList = PodList<T, InPlaceStorage<T, N>>;

}  // namespace tenon::planner
