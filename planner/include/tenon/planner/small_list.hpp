#pragma once
// A list of trivially copyable values that keeps its first N in place: the
// goal network's per-candidate lists (planner/include/tenon/planner/
// goal_network.hpp). A network holds one node per admitted pairing
// (110,040 on the 892-task benchmark, benchmarks/README.md), each with one
// or two mating pairs and one rule name: as heap lists they cost two
// allocations a node, and the first touch of their pages. Held in the node,
// they cost neither; a longer list moves to the heap.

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

template <typename T, std::size_t N>
class SmallList {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>,
                "SmallList copies its elements as bytes");
  static_assert(N > 0, "SmallList keeps at least one element in place");

 public:
  using value_type = T;
  using size_type = std::size_t;
  using iterator = T*;
  using const_iterator = const T*;

  SmallList() = default;
  SmallList(std::initializer_list<T> values) { assign(values.begin(), values.end()); }
  SmallList(const std::vector<T>& values) { assign(values.begin(), values.end()); }  // NOLINT: as a vector converts
  SmallList(const SmallList& other) { assign(other.begin(), other.end()); }
  SmallList(SmallList&& other) noexcept { Take(other); }
  SmallList& operator=(const SmallList& other) {
    if (this != &other) assign(other.begin(), other.end());
    return *this;
  }
  SmallList& operator=(SmallList&& other) noexcept {
    if (this != &other) {
      Release();
      Take(other);
    }
    return *this;
  }
  SmallList& operator=(std::initializer_list<T> values) {
    assign(values.begin(), values.end());
    return *this;
  }
  SmallList& operator=(const std::vector<T>& values) {
    assign(values.begin(), values.end());
    return *this;
  }
  ~SmallList() { Release(); }

  /// A copy as a vector, for the rooms that hold mating pairs as one.
  operator std::vector<T>() const { return std::vector<T>(begin(), end()); }  // NOLINT: implicit, as it was a vector
  std::vector<T> ToVector() const { return std::vector<T>(begin(), end()); }

  size_type size() const { return size_; }
  bool empty() const { return size_ == 0; }
  size_type capacity() const { return OnHeap() ? capacity_ : N; }

  T* data() { return OnHeap() ? storage_.heap : storage_.in_place; }
  const T* data() const { return OnHeap() ? storage_.heap : storage_.in_place; }
  iterator begin() { return data(); }
  iterator end() { return data() + size_; }
  const_iterator begin() const { return data(); }
  const_iterator end() const { return data() + size_; }
  T& operator[](size_type i) { return data()[i]; }
  const T& operator[](size_type i) const { return data()[i]; }
  T& front() { return data()[0]; }
  const T& front() const { return data()[0]; }
  T& back() { return data()[size_ - 1]; }
  const T& back() const { return data()[size_ - 1]; }

  void reserve(size_type n) {
    if (n > capacity()) Grow(n);
  }
  void clear() { size_ = 0; }
  void push_back(const T& value) {
    const T copy = value;  // `value` may be one of ours, and Grow moves them
    if (size_ == capacity()) Grow(2 * capacity());
    data()[size_++] = copy;
  }
  template <typename... Args>
  T& emplace_back(Args&&... args) {
    push_back(T{std::forward<Args>(args)...});
    return back();
  }
  template <typename It>
  void assign(It first, It last) {
    const auto n = static_cast<size_type>(std::distance(first, last));
    if (n > capacity()) {
      Release();
      Grow(n);
    }
    std::copy(first, last, data());
    size_ = static_cast<std::uint32_t>(n);
  }

  friend bool operator==(const SmallList& a, const SmallList& b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin());
  }

 private:
  bool OnHeap() const { return capacity_ != 0; }
  void Release() {
    if (OnHeap()) std::free(storage_.heap);
    capacity_ = 0;
    size_ = 0;
  }
  void Take(SmallList& other) {
    size_ = other.size_;
    capacity_ = other.capacity_;
    if (other.OnHeap())
      storage_.heap = other.storage_.heap;
    else
      std::memcpy(static_cast<void*>(storage_.in_place), other.storage_.in_place, sizeof(storage_.in_place));
    other.capacity_ = 0;
    other.size_ = 0;
  }
  /// Moves the elements to a heap block of room `n` (> N).
  void Grow(size_type n) {
    void* p = OnHeap() ? std::realloc(storage_.heap, n * sizeof(T)) : std::malloc(n * sizeof(T));
    if (p == nullptr) throw std::bad_alloc();
    if (!OnHeap()) std::memcpy(p, static_cast<const void*>(storage_.in_place), size_ * sizeof(T));
    storage_.heap = static_cast<T*>(p);
    capacity_ = static_cast<std::uint32_t>(n);
  }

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

}  // namespace tenon::planner
