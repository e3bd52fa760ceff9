#pragma once
// Test support: counts every heap allocation (malloc, which Eigen and
// operator new both use) in a window, by interposing glibc's malloc family.
// Include in exactly one source file of a test executable.

#include <atomic>
#include <cstdlib>

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void __libc_free(void* p);
}

namespace wbc::test::malloc_counter {
inline std::atomic<bool> g_counting{false};
inline std::atomic<long> g_allocations{0};
inline void Count() {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
}
}  // namespace wbc::test::malloc_counter

extern "C" {
void* malloc(std::size_t size) {
  wbc::test::malloc_counter::Count();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  wbc::test::malloc_counter::Count();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  wbc::test::malloc_counter::Count();
  return __libc_realloc(p, size);
}
void free(void* p) { __libc_free(p); }
}

namespace wbc::test {

// Allocations made by f().
template <typename F>
long CountAllocations(F&& f) {
  malloc_counter::g_allocations = 0;
  malloc_counter::g_counting = true;
  f();
  malloc_counter::g_counting = false;
  return malloc_counter::g_allocations.load();
}

}  // namespace wbc::test
