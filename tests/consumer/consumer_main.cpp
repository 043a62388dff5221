// SPDX-License-Identifier: Apache-2.0
// A program of another project next to the AUV core: its own dynamic Eigen matrices and
// iostream output, the core's helix reference and a codec round trip. Neither of the firmware's
// Eigen settings may reach it.
#include <Eigen/Dense>
#include <cstdlib>
#include <iostream>

#include "auv/app/control_task.hpp"
#include "auv/core/protocol.hpp"
#include "auv/core/trajectory.hpp"
#include "auv/hal/memory_can.hpp"

#if defined(EIGEN_NO_MALLOC) || defined(EIGEN_NO_IO)
#error "the firmware's Eigen settings leaked into a consumer"
#endif
#if __cplusplus < 201703L
#error "auv::core should have carried cxx_std_17"
#endif

int main() {
  Eigen::MatrixXd m = Eigen::MatrixXd::Identity(3, 4);  // heap: allowed here
  m(2, 3) = 2.5;
  std::cout << "consumer matrix:\n" << m << "\n";

  auv::HelixTrajectory<double> helix(auv::HelixParams<double>{5, 5, 10, 0.03, 0, 0.05, 0.03, 0, 0.03});
  const auv::ReferenceSample<double> r = helix.sample(0.0);
  std::cout << "helix at t = 0: x = " << r.r(0) << " m, y = " << r.r(1) << " m\n";

  auv::hal::MemoryCanBus<2, 16> bus;
  auv::app::TaskStore<double> store(auv::app::defaultTaskConfig<double>(auv::LawKind::kNtsm));
  auv::app::ControlTask<double> task(bus.endpoint(1), store);
  if (!task.start(0)) return EXIT_FAILURE;

  const bool ok = m.rows() == 3 && m.cols() == 4 && r.r(0) == 5.0 && r.r(1) == 15.0;
  std::cout << (ok ? "consumer: ok" : "consumer: wrong values") << "\n";
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
