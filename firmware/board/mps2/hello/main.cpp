// SPDX-License-Identifier: Apache-2.0
// auv-hello: the smallest complete target image. Prints a banner, checks a fixed-size Eigen
// expression, times a counted loop with the cycle counter and the benchmark markers, and exits 0.
// Exit 1 means the Eigen result was wrong.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

#include "auv/hal/board.hpp"
#include "auv/hal/console.hpp"
#include "auv/hal/cycle_counter.hpp"

namespace {

volatile std::uint32_t g_sink = 0;

// A loop whose instruction count is linear in `iterations` (the volatile store cannot be folded).
__attribute__((noinline)) void spin(std::uint32_t iterations) {
  for (std::uint32_t i = 0; i < iterations; ++i) {
    g_sink = g_sink + i;
  }
}

// m * v + v x w with small integers, so that the float result is exact: expect (2, 11, 6).
bool eigenFixedSizeWorks() {
  Eigen::Matrix3f m;
  m << 1.0f, 2.0f, 0.0f,
       0.0f, 1.0f, 3.0f,
       2.0f, 0.0f, 1.0f;
  const Eigen::Vector3f v(1.0f, 2.0f, 3.0f);
  const Eigen::Vector3f w(0.0f, 1.0f, 0.0f);
  const Eigen::Vector3f r = m * v + v.cross(w);
  using auv::hal::consolePrint;
  using auv::hal::consoleWriteDec;
  consolePrint("eigen: m*v + v x w = (");
  for (int i = 0; i < 3; ++i) {
    // Via int32: libgcc converts float to int64 (__aeabi_f2lz) with soft-double arithmetic.
    consoleWriteDec(static_cast<std::int32_t>(r(i)));
    consolePrint(i < 2 ? ", " : ")\n");
  }
  return r == Eigen::Vector3f(2.0f, 11.0f, 6.0f);
}

void timeLoop(std::uint32_t iterations) {
  using namespace auv::hal;
  const std::uint32_t t0 = cycleCounterNow();
  auv_bench_mark_begin();
  spin(iterations);
  auv_bench_mark_end();
  const std::uint32_t t1 = cycleCounterNow();
  consolePrint("loop iterations=");
  consoleWriteDec(iterations);
  consolePrint(" ticks=");
  consoleWriteDec(t1 - t0);
  consolePrint("\n");
}

}  // namespace

int main() {
  using namespace auv::hal;
  boardInit();
  consolePrint("auv-hello on ");
  consolePrint(boardName());
  consolePrint(", tick ");
  consoleWriteDec(cycleCounterHz());
  consolePrint(" Hz\n");

  const bool eigen_ok = eigenFixedSizeWorks();

  // Empty interval first: the fixed cost of the markers themselves.
  auv_bench_mark_begin();
  auv_bench_mark_end();
  timeLoop(1000);
  timeLoop(2000);
  timeLoop(4000);

  consolePrint("stack used ");
  consoleWriteDec(boardStackUsedBytes());
  consolePrint(" of ");
  consoleWriteDec(boardStackSizeBytes());
  consolePrint(" bytes\n");
  consolePrint(eigen_ok ? "auv-hello: OK\n" : "auv-hello: EIGEN MISMATCH\n");
  return eigen_ok ? 0 : 1;
}
