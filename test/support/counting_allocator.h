// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Test support only: replaces the global operator new/delete with versions that count the
// allocations made while g_counting is true (the real-time tests: a tick allocates nothing).
// Include it in exactly one translation unit of a test binary (each test file is its own
// binary here), outside any namespace.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>

namespace {
bool g_counting = false;
long g_allocations = 0;

void* countedAlloc(std::size_t n) {
  if (g_counting) ++g_allocations;
  void* p = std::malloc(n == 0 ? 1 : n);
  if (p == nullptr) std::abort();
  return p;
}
}  // namespace

void* operator new(std::size_t n) { return countedAlloc(n); }
void* operator new[](std::size_t n) { return countedAlloc(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return countedAlloc(n); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return countedAlloc(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
