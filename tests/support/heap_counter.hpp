#pragma once
// Counts heap use for the "allocates nothing after start-up" tests: replaces the global
// operator new/delete and, on glibc, malloc and friends (Eigen allocates through
// std::malloc, not operator new). The replacements are definitions: include this header
// in exactly ONE source file of a test binary. They count only while `counting` is set
// and otherwise forward to glibc. Both are per thread: a test that measures its own
// control step is not charged for what DDS receive threads allocate meanwhile.
#include <cstdlib>
#include <new>

namespace tf::testing::heap {
inline thread_local bool counting = false;
inline thread_local long new_calls = 0;     // operator new (all forms)
inline thread_local long malloc_calls = 0;  // malloc, calloc, realloc, memalign, aligned_alloc, posix_memalign

struct Counts {
  long news = 0;
  long mallocs = 0;
};

/// Runs body with counting on and returns what it allocated.
template <typename F>
Counts count_allocations(F&& body) {
  new_calls = 0;
  malloc_calls = 0;
  counting = true;
  body();
  counting = false;
  return {new_calls, malloc_calls};
}
}  // namespace tf::testing::heap


#if defined(__GLIBC__)
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* ptr, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* ptr);

void* malloc(std::size_t size) {
  if (tf::testing::heap::counting) ++tf::testing::heap::malloc_calls;
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  if (tf::testing::heap::counting) ++tf::testing::heap::malloc_calls;
  return __libc_calloc(count, size);
}
void* realloc(void* ptr, std::size_t size) {
  if (tf::testing::heap::counting) ++tf::testing::heap::malloc_calls;
  return __libc_realloc(ptr, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  if (tf::testing::heap::counting) ++tf::testing::heap::malloc_calls;
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  if (tf::testing::heap::counting) ++tf::testing::heap::malloc_calls;
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  if (tf::testing::heap::counting) ++tf::testing::heap::malloc_calls;
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) return 12;  // ENOMEM
  *out = p;
  return 0;
}
void free(void* ptr) { __libc_free(ptr); }
}
#endif

void* operator new(std::size_t size) {
  if (tf::testing::heap::counting) ++tf::testing::heap::new_calls;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return ::operator new(size); }
void* operator new(std::size_t size, std::align_val_t alignment) {
  if (tf::testing::heap::counting) ++tf::testing::heap::new_calls;
  void* p = nullptr;
  if (posix_memalign(&p, static_cast<std::size_t>(alignment), size == 0 ? 1 : size) != 0) throw std::bad_alloc();
  return p;
}
void* operator new[](std::size_t size, std::align_val_t alignment) { return ::operator new(size, alignment); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  if (tf::testing::heap::counting) ++tf::testing::heap::new_calls;
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return ::operator new(size, tag); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
