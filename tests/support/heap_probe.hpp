// SPDX-License-Identifier: Apache-2.0
// Heap probe of the unit tests (defined in test_main.cpp, on CppUTest's leak detector): proves
// that firmware code under test never allocates.
#pragma once

namespace auv::test {

/// Allocations counted so far by CppUTest's leak detector (operator new, new[], and malloc in
/// files that include its malloc macros). Only the difference between two calls means anything.
unsigned heapAllocationCount();

/// Fails the running test, at the line that made the scope, if anything allocated on the heap
/// between construction and destruction. Use through AUV_NO_HEAP_SCOPE().
class NoHeapScope {
 public:
  NoHeapScope(const char* file, int line);
  ~NoHeapScope();
  NoHeapScope(const NoHeapScope&) = delete;
  NoHeapScope& operator=(const NoHeapScope&) = delete;

 private:
  const char* file_;
  int line_;
  unsigned start_;
};

}  // namespace auv::test

#define AUV_NO_HEAP_SCOPE(name) ::auv::test::NoHeapScope name(__FILE__, __LINE__)
