// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_INTERNAL_LARGE_BUFFER_ALLOCATOR_H
#define CGAL_SWEEP_INTERNAL_LARGE_BUFFER_ALLOCATOR_H

// An allocator for the builder's large temporary arrays (several bytes per half-edge): on Linux,
// buffers of 2 MB and more are mapped with transparent huge pages requested (madvise), so that
// filling them costs one page fault per 2 MB instead of one per 4 kB. On a 1 M-triangle model
// that is most of the system time of the B-rep build. Elsewhere it is std::allocator.

#include <cstddef>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace CGAL {
namespace Sweep {
namespace internal {

template <class T>
struct Large_buffer_allocator
{
  typedef T value_type;
  Large_buffer_allocator() = default;
  template <class U>
  Large_buffer_allocator(const Large_buffer_allocator<U>&) {}

  static constexpr std::size_t large = std::size_t(2) << 20;

  T* allocate(std::size_t n)
  {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    const std::size_t bytes = n * sizeof(T);
    if(bytes >= large) {
      void* p = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      if(p == MAP_FAILED) throw std::bad_alloc();
      ::madvise(p, bytes, MADV_HUGEPAGE);
      return static_cast<T*>(p);
    }
#endif
    return static_cast<T*>(::operator new(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n)
  {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if(n * sizeof(T) >= large) {
      ::munmap(p, n * sizeof(T));
      return;
    }
#endif
    ::operator delete(p);
  }
  template <class U>
  bool operator==(const Large_buffer_allocator<U>&) const { return true; }
  template <class U>
  bool operator!=(const Large_buffer_allocator<U>&) const { return false; }
};

} // namespace internal
} // namespace Sweep
} // namespace CGAL

#endif
