#pragma once
// Interposes malloc to count heap allocations while g_counting is set. Include in exactly one
// file of a test binary; off under sanitizers, which own malloc.

#include <atomic>
#include <cstddef>

// GCC says ASan with __SANITIZE_ADDRESS__, clang with __has_feature.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GW_UNDER_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define GW_UNDER_ASAN 1
#endif

#if !defined(GW_UNDER_ASAN)
extern "C" void* __libc_malloc(std::size_t);
namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace
extern "C" void* malloc(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed))
    g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
#define GW_COUNTS_ALLOCATIONS 1

// Heap allocations during the third of three calls of f (the first two warm up).
template <typename F>
long allocations_after_warm_up(F&& f) {
  f();
  f();
  g_allocations = 0;
  g_counting = true;
  f();
  g_counting = false;
  return g_allocations.load();
}
#endif
