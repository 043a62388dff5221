// SPDX-License-Identifier: Apache-2.0
#include "auv/selftest/recorded.hpp"

namespace auv::selftest {

const RecordedNav kRecordedNav[] = {
#include "nav_disturbed.inc"
};

const std::size_t kRecordedNavCount = sizeof(kRecordedNav) / sizeof(kRecordedNav[0]);

}  // namespace auv::selftest
