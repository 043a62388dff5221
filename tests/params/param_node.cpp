// SPDX-License-Identifier: Apache-2.0
// A controller node for the hil test of auv-param: the firmware's ParamServer on a SocketCAN
// interface with a task configuration, wired as docs/parameters.md asks of the control task
// (every frame to onFrame(), applyPending() once per control period). Not a controller: no
// navigation, no thrusters; it keeps the configuration across requests so that a second
// auv-param run reads what the first one set.
//
//   param-node --iface IFACE [--duration-s S] [--armed]
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "auv/app/param_server.hpp"
#include "auv/hal/posix_clock.hpp"
#include "auv/hal/socketcan.hpp"

int main(int argc, char** argv) {
  std::string iface;
  double duration_s = 20.0;
  bool armed = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      std::printf("usage: param-node --iface IFACE [--duration-s S] [--armed]\n"
                  "The parameter server on IFACE for S seconds (default 20); --armed: the armed rules apply.\n");
      return 0;
    }
    if (a == "--iface" && i + 1 < argc) {
      iface = argv[++i];
    } else if (a == "--duration-s" && i + 1 < argc) {
      char* end = nullptr;
      duration_s = std::strtod(argv[++i], &end);
      if (*end != '\0' || !(duration_s > 0 && duration_s <= 3600)) {
        std::fprintf(stderr, "param-node: error: --duration-s: expected (0, 3600]\n");
        return 2;
      }
    } else if (a == "--armed") {
      armed = true;
    } else {
      std::fprintf(stderr, "param-node: error: unknown argument '%s' (see --help)\n", a.c_str());
      return 2;
    }
  }
  if (iface.empty()) {
    std::fprintf(stderr, "param-node: error: --iface IFACE is required\n");
    return 2;
  }
  auv::hal::SocketCanBus bus;
  const auv::hal::CanOpenResult r = bus.open(iface.c_str());
  if (r.status != auv::hal::CanOpenStatus::Ok) {
    std::fprintf(stderr, "param-node: error: cannot open '%s': %s\n", iface.c_str(), auv::hal::toString(r.status));
    return 1;
  }
  const auv::hal::CanFilter req{auv::proto::kParamReqCanId, 0x7FFU, false};
  if (bus.setFilters(&req, 1) != auv::hal::FilterResult::Ok) return 1;
  auv::hal::PosixMonotonicClock clock;
  auv::app::TaskConfig<double> cfg = auv::app::defaultTaskConfig<double>(auv::LawKind::kNtsm);
  auv::app::ParamServer<double> server;
  const std::uint64_t t0 = clock.nowUs();
  const std::uint64_t end = t0 + static_cast<std::uint64_t>(duration_s * 1e6);
  std::uint64_t next_period = t0 + cfg.period_us;
  std::printf("param-node: serving on %s\n", iface.c_str());
  std::fflush(stdout);
  for (std::uint64_t now = t0; now < end; now = clock.nowUs()) {
    (void)bus.waitReadable(next_period < end ? next_period : end);
    now = clock.nowUs();
    auv::CanFrame f;
    auv::CanFrame ack;
    while (bus.pop(f) == auv::hal::PopResult::Received) {
      if (server.onFrame(f, cfg, armed, now, ack)) (void)bus.push(now + cfg.period_us, ack);
    }
    if (now >= next_period) {
      next_period += cfg.period_us;
      if (server.applyPending(cfg, armed, ack).ack) (void)bus.push(now + cfg.period_us, ack);
    }
  }
  return 0;
}
