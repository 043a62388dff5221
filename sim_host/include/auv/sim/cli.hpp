// SPDX-License-Identifier: Apache-2.0
// Option parsing shared by the host programs (auv-sim, auv-plant, auv-ctl, auv-replay): the
// value of a flag, positive numbers, the scalar and the law, each error one line through the
// program's own bad-input handler (which prints "<prog>: error: ..." and exits 2).
#pragma once

#include <cmath>
#include <cstdlib>
#include <string>

#include "auv/sim/run.hpp"

namespace auv::sim {

struct ArgCursor {
  int argc;
  char** argv;
  int& i;                                     ///< index of the current flag; value() advances it
  void (*bad_input)(const std::string& msg);  ///< must not return

  std::string value(const char* flag) const {
    if (i + 1 >= argc) fail(std::string(flag) + " needs a value");
    return argv[++i];
  }

  double positive(const char* flag) const {
    const std::string v = value(flag);
    char* end = nullptr;
    const double d = std::strtod(v.c_str(), &end);
    if (v.empty() || end == nullptr || *end != '\0' || !std::isfinite(d) || d <= 0)
      fail(std::string(flag) + " needs a positive number, not '" + v + "'");
    return d;
  }

  ScalarKind scalar(const char* flag = "--scalar") const {
    const std::string v = value(flag);
    ScalarKind s{};
    if (!parseScalar(v, s)) fail(std::string(flag) + " must be double, float or fixed, not '" + v + "'");
    return s;
  }

  LawKind law(const char* flag = "--controller") const {
    const std::string v = value(flag);
    LawKind l{};
    if (!parseLaw(v, l)) fail(std::string(flag) + " must be ntsm, ladrc or pid, not '" + v + "'");
    return l;
  }

  [[noreturn]] void fail(const std::string& msg) const {
    bad_input(msg);
    std::exit(2);  // bad_input does not return; this keeps [[noreturn]] honest if it did
  }
};

}  // namespace auv::sim
