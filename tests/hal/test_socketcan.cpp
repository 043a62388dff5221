// SPDX-License-Identifier: Apache-2.0
// SocketCAN port against this machine's real kernel: only the paths that do not need a CAN
// interface (open failures with a clear status and errno, calls on a closed port). The paths
// through a working socket are in test_socketcan_fake.cpp and, on a kernel with vcan, in
// auv-can-selftest (CTest can_selftest_vcan0).
#include <cerrno>
#include <cstring>

#include "auv/hal/socketcan.hpp"

#include <CppUTest/TestHarness.h>

using namespace auv::hal;

TEST_GROUP(SocketCanOnThisKernel) {
  SocketCanBus bus;
};

TEST(SocketCanOnThisKernel, InvalidNamesAreRefusedBeforeAnySystemCall) {
  CHECK(CanOpenStatus::InvalidName == bus.open(nullptr).status);
  CHECK(CanOpenStatus::InvalidName == bus.open("").status);
  CHECK(CanOpenStatus::InvalidName == bus.open("sixteen_chars_xx").status);
  CHECK_FALSE(bus.isOpen());
}

TEST(SocketCanOnThisKernel, MissingInterfaceOrMissingCanSupportGivesAClearStatusAndErrno) {
  const CanOpenResult r = bus.open("auvnosuch0");
  CHECK(r.status == CanOpenStatus::NoSuchInterface || r.status == CanOpenStatus::NotSupported);
  CHECK(r.error != 0);
  CHECK(std::strlen(r.step) > 0);
  if (r.status == CanOpenStatus::NotSupported) {
    STRCMP_EQUAL("socket", r.step);
  }
  CHECK_FALSE(bus.isOpen());
  LONGS_EQUAL(-1, bus.fd());
}

TEST(SocketCanOnThisKernel, EveryCallOnAClosedPortSaysNotOpen) {
  auv::CanFrame f;
  CHECK(PushResult::NotOpen == bus.push(~0ULL, f));
  CHECK(PopResult::NotOpen == bus.pop(f));
  CHECK(FilterResult::NotOpen == bus.setFilters(nullptr, 0));
  CHECK_FALSE(bus.waitReadable(0));
  CHECK_FALSE(bus.waitWritable(0));
  bus.close();
}

TEST(SocketCanOnThisKernel, StatusNamesAreReadable) {
  STRCMP_EQUAL("CAN not supported by this kernel", toString(CanOpenStatus::NotSupported));
  STRCMP_EQUAL("no such CAN interface", toString(CanOpenStatus::NoSuchInterface));
}
