// SPDX-License-Identifier: Apache-2.0
// auv-param: list, read and write the controller's parameters over the bus (ParamReq /
// ParamAck, docs/parameters.md), over SocketCAN (--iface) or over an in-process bus with the
// firmware's own control task and parameter server (--sim SCENARIO).
//
// Host-only: the standard library is used freely. The table of names, units and ranges is the
// firmware's (auv/app/parameters.hpp), so the tool and the controller cannot disagree on it; the
// values always come from the controller.
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "auv/app/control_task.hpp"
#include "auv/core/fixed_eigen.hpp"
#include "auv/core/fixed_math.hpp"
#include "auv/core/param_protocol.hpp"
#include "auv/hal/memory_can.hpp"
#include "auv/host/scenario_cli.hpp"
#include "auv/sim/supervisor_node.hpp"
#include "auv/sim/task_config.hpp"
#if defined(AUV_PARAM_SOCKETCAN)
#include "auv/hal/posix_clock.hpp"
#include "auv/hal/socketcan.hpp"
#endif

namespace {

using auv::CanFrame;
namespace app = auv::app;
namespace proto = auv::proto;
using proto::ParamOp;
using proto::ParamReason;

constexpr int kExitOk = 0;
constexpr int kExitRefused = 1;  ///< the controller refused, or did not answer
constexpr int kExitBadInput = 2;
/// Answer timeout per request over SocketCAN: a controller answers within one period (a commit
/// within two); 500 ms is ten periods at 20 Hz. Retries re-send with the next alive counter.
constexpr int kDefaultTimeoutMs = 500;
constexpr int kRetries = 2;
/// --sim: control periods run per request before giving up (a commit is applied at the next).
constexpr int kSimPeriodsPerRequest = 4;

void usage(std::FILE* f) {
  std::fprintf(f, R"(usage: auv-param (--iface IFACE | --sim SCENARIO) [options] COMMAND ...

Lists, reads and writes the controller's parameters over the bus (ParamReq 0x0D8 / ParamAck
0x186, docs/parameters.md).

commands:
  list                     every parameter: id, name, value in force, unit, range, armed rule
  get NAME|ID ...          the value in force of each (ID: 0x0102 or 258)
  set NAME=VALUE ...       stages each value, then commits them together: the controller
                           applies all of them between two control steps, or none

transport (one of):
  --iface IFACE            SocketCAN interface (e.g. vcan0) with a controller on it (auv-ctl)
  --sim SCENARIO           in-process: the firmware's control task and parameter server on the
                           in-memory bus, configured from the scenario file (e.g.
                           sim_host/scenarios/paper-undisturbed.scn)

options:
  --scalar double|float|fixed   --sim only: the controller's scalar (default double)
  --armed                  --sim only: the simulated vehicle is armed (the armed rules apply)
  --timeout-ms N           --iface only: answer timeout per request, 1..60000 (default 500)
  -h, --help               this text

exit status: 0 done; 1 refused by the controller (the reason is printed) or no answer;
2 bad input (unknown option, parameter or value).
)");
}

[[noreturn]] void badInput(const std::string& msg) {
  std::fprintf(stderr, "auv-param: error: %s\n", msg.c_str());
  std::exit(kExitBadInput);
}

std::uint32_t bitsOf(float f) { return proto::wireBits(f); }
float floatOf(std::uint32_t b) { return proto::wireFloat(b); }

/// %.9g: every binary32 printed so that it reads back as the same binary32.
std::string show(float v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v));
  return buf;
}

std::string idText(std::uint16_t id) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04X", id);
  return buf;
}

/// The range as the table gives it (%g: the bounds are short decimals; the binary32 nearest to
/// each is what the controller compares with).
std::string rangeText(const app::ParamInfo& p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s%g, %g%s", p.min_open ? "(" : "[", static_cast<double>(p.min),
                static_cast<double>(p.max), p.max_open ? ")" : "]");
  return buf;
}

std::string armedText(const app::ParamInfo& p) {
  switch (p.armed) {
    case app::ArmedRule::kAllowed: return "yes";
    case app::ArmedRule::kBoundedStep: {
      char buf[32];
      std::snprintf(buf, sizeof buf, "step<=%g%%", app::ParamDefaults::kArmedGainStepFraction * 100.0);
      return buf;
    }
    case app::ArmedRule::kRefused: return "no";
  }
  return "?";
}

/// Why a parameter cannot change while armed (docs/parameters.md, the armed rules).
const char* armedWhy(const app::ParamInfo& p) {
  switch (p.field) {
    case app::ParamField::kObserverBandwidth:
      return "new observer gains re-initialise the observer, a transient straight into the thrust";
    case app::ParamField::kThrusterFullScale:
      return "the ESCs would apply another force for the same command, a thrust step";
    default:
      return "it would step the thrust";
  }
}

const app::ParamInfo* byId(std::uint16_t id) {
  const std::size_t i = app::paramIndex(id);
  return i < app::kParamCount ? &app::kParams[i] : nullptr;
}

/// NAME or ID (hex 0x.., or decimal) -> table entry; nullptr if there is none.
const app::ParamInfo* resolve(const std::string& s) {
  for (const app::ParamInfo& p : app::kParams) {
    if (s == p.name) return &p;
  }
  if (s.empty() || !(s[0] >= '0' && s[0] <= '9')) return nullptr;
  errno = 0;
  char* end = nullptr;
  const unsigned long v = std::strtoul(s.c_str(), &end, 0);
  if (errno != 0 || *end != '\0' || v > 0xFFFFUL) return nullptr;
  return byId(static_cast<std::uint16_t>(v));
}

std::string reasonText(ParamReason r, const app::ParamInfo* p, std::uint16_t key, float in_force) {
  const std::string unit = p != nullptr && std::strcmp(p->unit, "-") != 0 ? std::string(" ") + p->unit : "";
  switch (r) {
    case ParamReason::Ok:
    case ParamReason::OkInexact:
      return "ok";
    case ParamReason::UnknownId:
      return "the controller has no parameter " + idText(key);
    case ParamReason::OutOfRange:
      return p != nullptr ? "out of range: supported " + rangeText(*p) + unit : "out of range";
    case ParamReason::NotRepresentable:
      return std::string("in range, but the controller's scalar cannot hold it (") +
             (p != nullptr && p->integer ? "a whole number is needed" : "it rounds onto a bound of the range") + ")";
    case ParamReason::RefusedArmed:
      return std::string("refused while armed: ") + (p != nullptr ? armedWhy(*p) : "it would kick the vehicle") +
             "; in force: " + show(in_force) + unit;
    case ParamReason::ArmedStepTooLarge: {
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "refused while armed: the step is more than %g %% of the value in force (%s%s); "
                    "change it in smaller steps",
                    app::ParamDefaults::kArmedGainStepFraction * 100.0, show(in_force).c_str(), unit.c_str());
      return buf;
    }
    case ParamReason::Inconsistent:
      return "breaks a rule between parameters (controller.max_latency_periods <= "
             "controller.sensor_timeout_periods - 2, restart confirmation 2..16)";
    case ParamReason::Busy:
      return "the controller is applying another commit; try again";
    case ParamReason::CountMismatch:
      return "the controller staged " + std::to_string(key) + " set(s), not as many as sent (a frame was lost); nothing applied";
    case ParamReason::BadRequest:
      return "the controller does not know this request";
  }
  return "unknown reason";
}

// ---------------------------------------------------------------------------------------------
// Transports: one request out, its ack back.

class Link {
 public:
  virtual ~Link() = default;
  /// Sends req and waits for the answer. False: no answer (message in error).
  virtual bool exchange(const proto::ParamRequest& req, proto::ParamAck& ack, std::string& error) = 0;
};

/// The controller in-process: the firmware's ControlTask, whose parameter server answers, on the
/// in-memory bus (endpoint 0 this tool and the scenario's supervisor, 1 the task). Each period:
/// with --armed, a navigation sample and the supervisor's frames (the scenario's mission, its
/// start and the Arm in the first period, then the heartbeat), so that the armed rules apply as
/// on a vehicle in flight; then the frames to the task and its tick, which applies a commit.
template <class T>
class SimLink final : public Link {
 public:
  SimLink(const auv::sim::Scenario& sc, const app::TaskConfig<T>& cfg, bool armed)
      : cfg_(cfg), armed_(armed), supervisor_(planOf(sc, armed)), store_(cfg_), task_(bus_.endpoint(1), store_) {
    if (!task_.start(now_us_)) {
      std::fprintf(stderr, "auv-param: error: the simulated control task did not start\n");
      std::exit(kExitBadInput);
    }
    if (armed_) {
      for (int k = 0; k < kSimArmPeriods && !supervisor_.armAccepted(); ++k) period();
      if (!supervisor_.armAccepted()) {
        std::fprintf(stderr, "auv-param: error: the simulated control task refused to arm\n");
        std::exit(kExitBadInput);
      }
    }
  }

  bool exchange(const proto::ParamRequest& req, proto::ParamAck& ack, std::string& error) override {
    CanFrame f;
    enc_.encode(req, f);
    if (bus_.endpoint(0).push(~0ULL, f) != auv::hal::PushResult::Accepted) {
      error = "the in-memory bus refused the request";
      return false;
    }
    for (int k = 0; k < kSimPeriodsPerRequest; ++k) {
      period();
      for (const CanFrame& got : received_) {
        if (dec_.push(got, ack) == proto::FrameStatus::Accepted) return true;
      }
    }
    error = "no answer from the simulated controller";
    return false;
  }

 private:
  /// A few periods for the mission, the start and the arm to be answered.
  static constexpr int kSimArmPeriods = 4;

  static auv::sim::SupervisorPlan planOf(const auv::sim::Scenario& sc, bool armed) {
    auv::sim::SupervisorPlan p = auv::sim::supervisorPlanOf(sc);
    p.arm = armed;
    if (!armed) p.heartbeat_end_us = 0;  // no supervisor on the bus
    return p;
  }

  void period() {
    CanFrame f;
    if (armed_) {
      // A vehicle creeping 0.1 mm per period: fresh, never a stuck source.
      proto::NavSampleRaw s;
      s.sample_index = index_;
      s.x = static_cast<std::int32_t>(index_);
      ++index_;
      CanFrame nav[proto::kNavFrameCount];
      nav_.encode(s, nav);
      for (const CanFrame& g : nav) (void)bus_.endpoint(0).push(~0ULL, g);
    }
    std::vector<CanFrame> sup;
    supervisor_.frames(now_us_, sup);
    for (const CanFrame& g : sup) (void)bus_.endpoint(0).push(~0ULL, g);
    while (bus_.endpoint(1).pop(f) == auv::hal::PopResult::Received) (void)task_.onFrame(f, now_us_);
    task_.onTick(now_us_);
    received_.clear();
    while (bus_.endpoint(0).pop(f) == auv::hal::PopResult::Received) {
      supervisor_.onFrame(f);
      received_.push_back(f);
    }
    now_us_ += cfg_.period_us;
  }

  auv::hal::MemoryCanBus<2, 256> bus_;
  app::TaskConfig<T> cfg_;
  bool armed_;
  auv::sim::SupervisorNode supervisor_;
  app::TaskStore<T> store_;
  app::ControlTask<T> task_;
  proto::NavEncoder nav_;
  proto::ParamRequestEncoder enc_;
  proto::ParamAckDecoder dec_;
  std::vector<CanFrame> received_;
  std::uint64_t now_us_ = 0;
  std::uint16_t index_ = 0;
};

#if defined(AUV_PARAM_SOCKETCAN)
class CanLink final : public Link {
 public:
  bool open(const std::string& iface, int timeout_ms, std::string& error) {
    const auv::hal::CanOpenResult r = bus_.open(iface.c_str());
    if (r.status != auv::hal::CanOpenStatus::Ok) {
      error = "cannot open CAN interface '" + iface + "': " + auv::hal::toString(r.status) +
              (r.error != 0 ? std::string(" (") + r.step + ": " + std::strerror(r.error) + ")" : "");
      return false;
    }
    const auv::hal::CanFilter acks{proto::kParamAckCanId, 0x7FFU, false};
    if (bus_.setFilters(&acks, 1) != auv::hal::FilterResult::Ok) {
      error = "cannot set the receive filter on '" + iface + "'";
      return false;
    }
    timeout_us_ = static_cast<std::uint64_t>(timeout_ms) * 1000U;
    return true;
  }

  bool exchange(const proto::ParamRequest& req, proto::ParamAck& ack, std::string& error) override {
    for (int attempt = 0; attempt <= kRetries; ++attempt) {
      CanFrame f;
      enc_.encode(req, f);  // each attempt with the next alive counter
      const std::uint64_t t0 = clock_.nowUs();
      if (bus_.push(t0 + timeout_us_, f) != auv::hal::PushResult::Accepted) continue;
      const std::uint64_t deadline = t0 + timeout_us_;
      while (clock_.nowUs() < deadline) {
        if (!bus_.waitReadable(deadline)) break;
        CanFrame got;
        while (bus_.pop(got) == auv::hal::PopResult::Received) {
          if (dec_.push(got, ack) == proto::FrameStatus::Accepted) return true;
        }
      }
      // A new controller (or a controller restarted) starts its ack counter again.
      dec_.resetSequence();
    }
    error = "no answer from the controller within " + std::to_string(timeout_us_ / 1000U) + " ms (" +
            std::to_string(kRetries + 1) + " attempts)";
    return false;
  }

 private:
  auv::hal::SocketCanBus bus_;
  auv::hal::PosixMonotonicClock clock_;
  proto::ParamRequestEncoder enc_;
  proto::ParamAckDecoder dec_;
  std::uint64_t timeout_us_ = 0;
};
#endif

// ---------------------------------------------------------------------------------------------
// Commands

int fail(const std::string& what, const std::string& why) {
  std::fprintf(stderr, "auv-param: refused: %s: %s\n", what.c_str(), why.c_str());
  return kExitRefused;
}

int noAnswer(const std::string& error) {
  std::fprintf(stderr, "auv-param: error: %s\n", error.c_str());
  return kExitRefused;
}

int cmdList(Link& link) {
  std::printf("%-6s  %-34s  %-15s  %-11s  %-20s  %s\n", "id", "name", "value", "unit", "range", "armed");
  for (std::uint16_t i = 0;; ++i) {
    proto::ParamAck a;
    std::string error;
    if (!link.exchange({static_cast<std::uint8_t>(ParamOp::List), i, 0}, a, error)) return noAnswer(error);
    if (a.reason == ParamReason::UnknownId) break;  // past the end: key = the number of parameters
    if (!proto::paramOk(a.reason)) return fail("list " + std::to_string(i), reasonText(a.reason, nullptr, a.key, 0));
    const app::ParamInfo* p = byId(a.key);
    const std::string v = show(floatOf(a.value_bits)) + (a.reason == ParamReason::OkInexact ? "~" : "");
    if (p == nullptr) {
      std::printf("%-6s  %-34s  %-15s  (not in this tool's table)\n", idText(a.key).c_str(), "?", v.c_str());
      continue;
    }
    std::printf("%-6s  %-34s  %-15s  %-11s  %-20s  %s\n", idText(a.key).c_str(), p->name, v.c_str(), p->unit,
                rangeText(*p).c_str(), armedText(*p).c_str());
  }
  std::printf("(~: the value in force is not a binary32; the nearest is shown)\n");
  return kExitOk;
}

void printValue(const app::ParamInfo& p, const proto::ParamAck& a, const char* note) {
  std::printf("%s = %s%s%s%s\n", p.name, show(floatOf(a.value_bits)).c_str(),
              std::strcmp(p.unit, "-") != 0 ? (std::string(" ") + p.unit).c_str() : "", note,
              a.reason == ParamReason::OkInexact ? " (inexact: the value in force is not a binary32; nearest shown)"
                                                 : "");
}

int cmdGet(Link& link, const std::vector<const app::ParamInfo*>& params) {
  for (const app::ParamInfo* p : params) {
    proto::ParamAck a;
    std::string error;
    if (!link.exchange({static_cast<std::uint8_t>(ParamOp::Get), p->id, 0}, a, error)) return noAnswer(error);
    if (!proto::paramOk(a.reason)) return fail(std::string("get ") + p->name, reasonText(a.reason, p, a.key, 0));
    printValue(*p, a, "");
  }
  return kExitOk;
}

struct Assignment {
  const app::ParamInfo* p;
  float value;
};

int cmdSet(Link& link, const std::vector<Assignment>& sets) {
  std::string error;
  proto::ParamAck a;
  for (const Assignment& s : sets) {
    if (!link.exchange({static_cast<std::uint8_t>(ParamOp::Set), s.p->id, bitsOf(s.value)}, a, error)) {
      return noAnswer(error);
    }
    if (!proto::paramOk(a.reason)) {
      const int rc = fail(std::string(s.p->name) + " = " + show(s.value),
                          reasonText(a.reason, s.p, a.key, floatOf(a.value_bits)));
      proto::ParamAck ab;
      if (!link.exchange({static_cast<std::uint8_t>(ParamOp::Abort), 0, 0}, ab, error)) return noAnswer(error);
      std::fprintf(stderr, "auv-param: nothing applied (%u staged set(s) discarded)\n", ab.key);
      return rc;
    }
    if (a.value_bits != bitsOf(s.value)) {
      std::printf("%s: %s is held as %s by the controller's scalar\n", s.p->name, show(s.value).c_str(),
                  show(floatOf(a.value_bits)).c_str());
    }
  }
  // Distinct ids: the controller keeps the last Set of an id.
  std::vector<std::uint16_t> ids;
  for (const Assignment& s : sets) {
    bool seen = false;
    for (std::uint16_t id : ids) seen = seen || id == s.p->id;
    if (!seen) ids.push_back(s.p->id);
  }
  if (!link.exchange({static_cast<std::uint8_t>(ParamOp::Commit), static_cast<std::uint16_t>(ids.size()), 0}, a,
                     error)) {
    return noAnswer(error);
  }
  if (!proto::paramOk(a.reason)) {
    const app::ParamInfo* p = a.reason == ParamReason::CountMismatch ? nullptr : byId(a.key);
    const std::string what = p != nullptr ? std::string("commit (") + p->name + " = " + show(floatOf(a.value_bits)) + ")"
                                          : std::string("commit");
    const int rc = fail(what, reasonText(a.reason, p, a.key, 0));
    std::fprintf(stderr, "auv-param: nothing applied\n");
    return rc;
  }
  for (std::uint16_t id : ids) {
    const app::ParamInfo* p = byId(id);
    if (!link.exchange({static_cast<std::uint8_t>(ParamOp::Get), id, 0}, a, error)) return noAnswer(error);
    if (!proto::paramOk(a.reason)) return fail(std::string("get ") + p->name, reasonText(a.reason, p, a.key, 0));
    printValue(*p, a, " (in force)");
  }
  return kExitOk;
}

float parseValue(const std::string& text, const std::string& arg) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno != 0 || !std::isfinite(v)) {
    badInput("'" + arg + "': '" + text + "' is not a finite number");
  }
  if (std::fabs(v) > 3.4028234663852886e38) badInput("'" + arg + "': " + text + " is beyond binary32's range");
  return static_cast<float>(v);
}

template <class T>
std::unique_ptr<Link> makeSim(const auv::sim::Scenario& sc, bool armed) {
  return std::make_unique<SimLink<T>>(sc, auv::sim::taskConfigFromScenario<T>(sc, auv::LawKind::kNtsm), armed);
}

}  // namespace

int main(int argc, char** argv) {
  std::string iface;
  std::string scenario;
  bool sim = false;
  bool armed = false;
  bool timeout_given = false;
  bool scalar_given = false;
  int timeout_ms = kDefaultTimeoutMs;
  auv::sim::ScalarKind scalar = auv::sim::ScalarKind::kDouble;
  std::vector<std::string> rest;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* opt) -> std::string {
      if (i + 1 >= argc) badInput(std::string(opt) + " needs a value (see --help)");
      return argv[++i];
    };
    if (!rest.empty()) {
      rest.push_back(a);
    } else if (a == "-h" || a == "--help") {
      usage(stdout);
      return kExitOk;
    } else if (a == "--iface") {
      iface = value("--iface");
      if (iface.empty()) badInput("--iface needs an interface name");
    } else if (a == "--sim") {
      sim = true;
      scenario = value("--sim");
      if (scenario.empty()) badInput("--sim needs a scenario file");
    } else if (a == "--scalar") {
      const std::string s = value("--scalar");
      if (!auv::sim::parseScalar(s, scalar)) badInput("--scalar '" + s + "': expected double, float or fixed");
      scalar_given = true;
    } else if (a == "--armed") {
      armed = true;
    } else if (a == "--timeout-ms") {
      const std::string s = value("--timeout-ms");
      errno = 0;
      char* end = nullptr;
      const long v = std::strtol(s.c_str(), &end, 10);
      if (s.empty() || *end != '\0' || errno != 0 || v < 1 || v > 60000) {
        badInput("--timeout-ms '" + s + "': expected a whole number of milliseconds in [1, 60000]");
      }
      timeout_ms = static_cast<int>(v);
      timeout_given = true;
    } else if (a.size() > 1 && a[0] == '-') {
      badInput("unknown option '" + a + "' (see --help)");
    } else {
      rest.push_back(a);
    }
  }
  if (sim == !iface.empty()) badInput("give exactly one of --iface IFACE and --sim SCENARIO (see --help)");
  if (!sim && (armed || scalar_given)) badInput("--armed and --scalar apply to --sim only");
  if (sim && timeout_given) badInput("--timeout-ms applies to --iface only");
  if (rest.empty()) badInput("a command is needed: list, get or set (see --help)");
  const std::string cmd = rest[0];
  std::vector<const app::ParamInfo*> gets;
  std::vector<Assignment> sets;
  if (cmd == "list") {
    if (rest.size() != 1) badInput("list takes no arguments");
  } else if (cmd == "get") {
    if (rest.size() < 2) badInput("get needs NAME or ID (see list)");
    for (std::size_t k = 1; k < rest.size(); ++k) {
      const app::ParamInfo* p = resolve(rest[k]);
      if (p == nullptr) badInput("unknown parameter '" + rest[k] + "' (see list)");
      gets.push_back(p);
    }
  } else if (cmd == "set") {
    if (rest.size() < 2) badInput("set needs NAME=VALUE (see list)");
    for (std::size_t k = 1; k < rest.size(); ++k) {
      const std::size_t eq = rest[k].find('=');
      if (eq == std::string::npos) badInput("'" + rest[k] + "': expected NAME=VALUE");
      const app::ParamInfo* p = resolve(rest[k].substr(0, eq));
      if (p == nullptr) badInput("unknown parameter '" + rest[k].substr(0, eq) + "' (see list)");
      sets.push_back({p, parseValue(rest[k].substr(eq + 1), rest[k])});
    }
  } else {
    badInput("unknown command '" + cmd + "': expected list, get or set");
  }

  std::unique_ptr<Link> link;
  if (sim) {
    auv::sim::Scenario sc;
    std::string error;
    if (!auv::host::loadHostScenario(scenario, 0, 0, scalar, sc, error)) badInput(error);
    switch (scalar) {
      case auv::sim::ScalarKind::kDouble: link = makeSim<double>(sc, armed); break;
      case auv::sim::ScalarKind::kFloat: link = makeSim<float>(sc, armed); break;
      case auv::sim::ScalarKind::kFixed: link = makeSim<auv::Q16_16>(sc, armed); break;
    }
  } else {
#if defined(AUV_PARAM_SOCKETCAN)
    auto can = std::make_unique<CanLink>();
    std::string error;
    if (!can->open(iface, timeout_ms, error)) {
      std::fprintf(stderr, "auv-param: error: %s\n", error.c_str());
      return kExitRefused;
    }
    link = std::move(can);
#else
    badInput("--iface: this build has no SocketCAN");
#endif
  }
  if (cmd == "list") return cmdList(*link);
  if (cmd == "get") return cmdGet(*link, gets);
  return cmdSet(*link, sets);
}
