// SPDX-License-Identifier: MIT
#pragma once
// tessera::util::LargeBuffer - an uninitialised, 2 MiB-aligned byte buffer for volume-sized data.
//
// Bricked volumes are hundreds of MiB that are written once, completely: zero-filling them first (as
// std::vector does) doubles the work, and 4 KiB pages cost a page fault each on first touch. The
// buffer asks Linux for transparent huge pages (madvise MADV_HUGEPAGE; a hint, ignored elsewhere).
#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace tessera::util {

// 2 MiB-aligned allocation advised for huge pages; release with std::free.
inline void* allocateHuge(std::size_t bytes) {
  constexpr std::size_t kAlign = std::size_t(2) << 20;
  const std::size_t rounded = (bytes + kAlign - 1) / kAlign * kAlign;
  if (rounded == 0) return nullptr;
  void* p = std::aligned_alloc(kAlign, rounded);
  if (!p) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  madvise(p, rounded, MADV_HUGEPAGE);
#endif
  return p;
}

// A std::allocator for large per-frame arrays (ray states): the same huge-page allocation.
template <typename T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <typename U>
  HugePageAllocator(const HugePageAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(allocateHuge(n * sizeof(T))); }
  void deallocate(T* p, std::size_t) { std::free(p); }
  template <typename U>
  bool operator==(const HugePageAllocator<U>&) const { return true; }
};

class LargeBuffer {
 public:
  LargeBuffer() = default;
  // kSlack readable bytes follow the last one: the packet kernels read each voxel as a 32-bit word.
  static constexpr std::size_t kSlack = 64;
  explicit LargeBuffer(std::size_t bytes) : size_(bytes) {
    data_.reset(static_cast<std::byte*>(allocateHuge(bytes + kSlack)));
  }
  std::byte* data() { return data_.get(); }
  const std::byte* data() const { return data_.get(); }
  std::size_t size() const { return size_; }

 private:
  struct Free {
    void operator()(std::byte* p) const { std::free(p); }
  };
  std::unique_ptr<std::byte, Free> data_;
  std::size_t size_ = 0;
};

}  // namespace tessera::util
