#pragma once
// A list of trivially copyable values over a storage policy: the container
// the goal network's per-node lists share (planner/include/tenon/planner/
// goal_network.hpp). The storage says where the elements live and how they
// grow; the list is the same for all:
//   CompactList<T>   one pointer, null when empty (compact_list.hpp);
//   SmallList<T, N>  the first N in place, more on the heap (small_list.hpp).
//
// A storage provides data(), size(), capacity(), SetSize(n) (n <= capacity),
// Grow(n) (room for n > capacity, the elements kept), Release() (empty, no
// heap block) and Take(other) (other's elements; other left empty).

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <initializer_list>
#include <iterator>
#include <type_traits>
#include <utility>
#include <vector>

namespace tenon::planner {

template <typename T, typename Storage>
class PodList {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>,
                "PodList copies its elements as bytes");

 public:
  using value_type = T;
  using size_type = std::size_t;
  using iterator = T*;
  using const_iterator = const T*;

  PodList() = default;
  PodList(std::initializer_list<T> values) { assign(values.begin(), values.end()); }
  PodList(const std::vector<T>& values) { assign(values.begin(), values.end()); }  // NOLINT: as a vector converts
  PodList(const PodList& other) { assign(other.begin(), other.end()); }
  PodList(PodList&& other) noexcept { storage_.Take(other.storage_); }
  PodList& operator=(const PodList& other) {
    if (this != &other) assign(other.begin(), other.end());
    return *this;
  }
  PodList& operator=(PodList&& other) noexcept {
    if (this != &other) {
      storage_.Release();
      storage_.Take(other.storage_);
    }
    return *this;
  }
  PodList& operator=(std::initializer_list<T> values) {
    assign(values.begin(), values.end());
    return *this;
  }
  PodList& operator=(const std::vector<T>& values) {
    assign(values.begin(), values.end());
    return *this;
  }
  ~PodList() { storage_.Release(); }

  /// A copy as a vector, implicitly where the storage says so (the rooms
  /// that hold mating pairs as a vector).
  operator std::vector<T>() const  // NOLINT: implicit, as it was a vector
    requires Storage::kConvertsToVector
  {
    return ToVector();
  }
  std::vector<T> ToVector() const { return std::vector<T>(begin(), end()); }

  size_type size() const { return storage_.size(); }
  bool empty() const { return size() == 0; }
  size_type capacity() const { return storage_.capacity(); }

  T* data() { return storage_.data(); }
  const T* data() const { return storage_.data(); }
  iterator begin() { return data(); }
  iterator end() { return data() + size(); }
  const_iterator begin() const { return data(); }
  const_iterator end() const { return data() + size(); }
  T& operator[](size_type i) { return data()[i]; }
  const T& operator[](size_type i) const { return data()[i]; }
  T& front() { return data()[0]; }
  const T& front() const { return data()[0]; }
  T& back() { return data()[size() - 1]; }
  const T& back() const { return data()[size() - 1]; }

  void reserve(size_type n) {
    if (n > capacity()) storage_.Grow(n);
  }
  void clear() { storage_.SetSize(0); }
  void push_back(const T& value) {
    const T copy = value;  // `value` may be one of ours, and Grow moves them
    const size_type n = size();
    if (n == capacity()) storage_.Grow(std::max<size_type>(2, 2 * capacity()));
    data()[n] = copy;
    storage_.SetSize(n + 1);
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
      storage_.Release();  // nothing to keep: grow from empty
      storage_.Grow(n);
    }
    std::copy(first, last, data());
    storage_.SetSize(n);
  }
  iterator erase(const_iterator position) {
    T* p = begin() + (position - begin());
    std::memmove(static_cast<void*>(p), p + 1, static_cast<size_type>(end() - p - 1) * sizeof(T));
    storage_.SetSize(size() - 1);
    return p;
  }

  friend bool operator==(const PodList& a, const PodList& b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin());
  }

 private:
  Storage storage_;
};

}  // namespace tenon::planner
