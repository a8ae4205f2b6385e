#pragma once
// A list of trivially copyable values in one pointer's room: the goal
// network's per-node lists (planner/include/tenon/planner/goal_network.hpp).
// A network holds one node per candidate pairing (110,040 on the 892-task
// benchmark, benchmarks/README.md), and most of a feature-level node's lists
// are empty: as `std::vector`s (three pointers each) they made the node 360
// bytes, mostly zeros that still cost a first touch of their pages. Here an
// empty list is a null pointer, and a list's size and capacity live in front
// of its elements on the heap.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <initializer_list>
#include <iterator>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace tenon::planner {

template <typename T>
class CompactList {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>,
                "CompactList copies its elements as bytes");
  static_assert(alignof(T) <= alignof(std::max_align_t), "CompactList's block is malloc-aligned");

 public:
  using value_type = T;
  using size_type = std::size_t;
  using iterator = T*;
  using const_iterator = const T*;

  CompactList() = default;
  CompactList(std::initializer_list<T> values) { assign(values.begin(), values.end()); }
  CompactList(const std::vector<T>& values) { assign(values.begin(), values.end()); }  // NOLINT: as a vector converts
  CompactList(const CompactList& other) { assign(other.begin(), other.end()); }
  CompactList(CompactList&& other) noexcept : block_(std::exchange(other.block_, nullptr)) {}
  CompactList& operator=(const CompactList& other) {
    if (this != &other) assign(other.begin(), other.end());
    return *this;
  }
  CompactList& operator=(CompactList&& other) noexcept {
    if (this != &other) {
      std::free(block_);
      block_ = std::exchange(other.block_, nullptr);
    }
    return *this;
  }
  CompactList& operator=(std::initializer_list<T> values) {
    assign(values.begin(), values.end());
    return *this;
  }
  CompactList& operator=(const std::vector<T>& values) {
    assign(values.begin(), values.end());
    return *this;
  }
  ~CompactList() { std::free(block_); }

  size_type size() const { return block_ ? block_->size : 0; }
  bool empty() const { return size() == 0; }
  size_type capacity() const { return block_ ? block_->capacity : 0; }

  T* data() { return block_ ? Elements() : nullptr; }
  const T* data() const { return block_ ? Elements() : nullptr; }
  iterator begin() { return data(); }
  iterator end() { return data() + size(); }
  const_iterator begin() const { return data(); }
  const_iterator end() const { return data() + size(); }
  T& operator[](size_type i) { return Elements()[i]; }
  const T& operator[](size_type i) const { return Elements()[i]; }
  T& front() { return Elements()[0]; }
  const T& front() const { return Elements()[0]; }
  T& back() { return Elements()[size() - 1]; }
  const T& back() const { return Elements()[size() - 1]; }

  /// A copy as a vector.
  std::vector<T> ToVector() const { return std::vector<T>(begin(), end()); }

  void reserve(size_type n) {
    if (n > capacity()) Grow(n);
  }
  void clear() {
    if (block_) block_->size = 0;
  }
  void push_back(const T& value) {
    const T copy = value;  // `value` may be one of ours, and Grow moves them
    if (size() == capacity()) Grow(capacity() < 2 ? 2 : 2 * capacity());
    Elements()[block_->size++] = copy;
  }
  template <typename... Args>
  T& emplace_back(Args&&... args) {
    push_back(T{std::forward<Args>(args)...});
    return back();
  }
  template <typename It>
  void assign(It first, It last) {
    const auto n = static_cast<size_type>(std::distance(first, last));
    if (n == 0) {
      clear();
      return;
    }
    if (n > capacity()) {
      std::free(block_);
      block_ = nullptr;
      Grow(n);
    }
    std::copy(first, last, Elements());
    block_->size = static_cast<std::uint32_t>(n);
  }
  iterator erase(const_iterator position) {
    T* p = begin() + (position - begin());
    std::memmove(static_cast<void*>(p), p + 1, static_cast<size_type>(end() - p - 1) * sizeof(T));
    --block_->size;
    return p;
  }

  friend bool operator==(const CompactList& a, const CompactList& b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin());
  }

 private:
  struct Block {
    std::uint32_t size;
    std::uint32_t capacity;
  };
  /// The elements start at the first multiple of T's alignment past the header.
  static constexpr std::size_t kOffset = (sizeof(Block) + alignof(T) - 1) / alignof(T) * alignof(T);

  T* Elements() const { return reinterpret_cast<T*>(reinterpret_cast<char*>(block_) + kOffset); }
  void Grow(size_type n) {
    void* p = std::realloc(block_, kOffset + n * sizeof(T));
    if (p == nullptr) throw std::bad_alloc();
    const bool fresh = block_ == nullptr;
    block_ = static_cast<Block*>(p);
    if (fresh) block_->size = 0;
    block_->capacity = static_cast<std::uint32_t>(n);
  }

  Block* block_ = nullptr;
};

}  // namespace tenon::planner
