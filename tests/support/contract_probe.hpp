// SPDX-License-Identifier: Apache-2.0
// Contract probe of the unit tests (defined in test_main.cpp, beside the contract hook
// auvAssertFailed): the scope in which a test expects a contract violation to be reported,
// instead of failing.
#pragma once

namespace auv::test {

/// While one exists, auvAssertFailed() counts the violation (and returns, as the host hook may)
/// instead of failing the running test: for tests that check a contract is enforced. Not
/// nestable.
class ExpectContractViolations {
 public:
  ExpectContractViolations();
  ~ExpectContractViolations();
  ExpectContractViolations(const ExpectContractViolations&) = delete;
  ExpectContractViolations& operator=(const ExpectContractViolations&) = delete;
  /// Violations reported since construction.
  unsigned count() const;
};

}  // namespace auv::test
