// SPDX-License-Identifier: Apache-2.0
// Per-scalar helpers shared by the core suites: machine epsilon and a readable name, so that a
// templated check can state its bound as "so many units of rounding of T" and say which
// instantiation failed.
#pragma once

#include <limits>

namespace auv::test {

template <class T>
struct ScalarInfo;

template <>
struct ScalarInfo<double> {
  static constexpr const char* kName = "double";
};

template <>
struct ScalarInfo<float> {
  static constexpr const char* kName = "float";
};

/// Machine epsilon of T, as a double.
template <class T>
constexpr double epsOf() {
  return static_cast<double>(std::numeric_limits<T>::epsilon());
}

}  // namespace auv::test
