// SPDX-License-Identifier: Apache-2.0
// Prints ParamReq and ParamAck frames encoded by our codec, one a line, for check_params_dbc.py:
//   REQ op key value_bits b0 b1 ... b7
//   ACK reason key value_bits b0 b1 ... b7
// The inputs cover every op and reason, the extremes of the key, and binary32 values of every
// kind (0, -0, subnormal, the parameters' bounds, large); the counter runs through its wrap.
#include <cstdint>
#include <cstdio>

#include "auv/core/param_protocol.hpp"

namespace {
void print(const char* kind, unsigned a, unsigned key, std::uint32_t value, const auv::CanFrame& f) {
  std::printf("%s %u %u %u", kind, a, key, value);
  for (unsigned i = 0; i < 8; ++i) std::printf(" %u", f.data[i]);
  std::printf("\n");
}
}  // namespace

int main(int argc, char** argv) {
  if (argc > 1) {
    std::printf("usage: param-vectors\nPrints ParamReq / ParamAck frames of the codec (see the source).\n");
    return argc == 2 && (argv[1][0] == '-') ? 0 : 2;
  }
  const std::uint32_t values[] = {0U,          0x80000000U, 0x00000001U, 0x3A83126FU /* 1e-3 */,
                                  0x3F800000U, 0x40000000U, 0x447A0000U /* 1000 */, 0x467A0000U /* 16000 */,
                                  0xBF800000U, 0x7F7FFFFFU, 0xFF7FFFFFU, 0x3F93B13BU /* 15/13 */};
  const std::uint16_t keys[] = {0x0000U, 0x0100U, 0x0143U, 0x0300U, 0x0505U, 0xFFFFU};
  auv::proto::ParamRequestEncoder req;
  auv::proto::ParamAckEncoder ack;
  unsigned n = 0;
  for (std::uint8_t op = 0; op <= auv::proto::kParamOpMax; ++op) {
    for (std::uint16_t key : keys) {
      const std::uint32_t v = values[n++ % (sizeof values / sizeof values[0])];
      auv::CanFrame f;
      req.encode({op, key, v}, f);
      print("REQ", op, key, v, f);
    }
  }
  for (std::uint8_t r = 0; r <= auv::proto::kParamReasonMax; ++r) {
    for (std::uint16_t key : keys) {
      const std::uint32_t v = values[n++ % (sizeof values / sizeof values[0])];
      auv::CanFrame f;
      ack.encode({static_cast<auv::proto::ParamReason>(r), key, v}, f);
      print("ACK", r, key, v, f);
    }
  }
  return 0;
}
