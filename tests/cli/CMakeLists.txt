find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME auv_sim_cli
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_auv_sim.py
          $<TARGET_FILE:auv-sim> ${PROJECT_SOURCE_DIR}/sim_host/scenarios
          ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(auv_sim_cli PROPERTIES LABELS "cli;closed_loop" TIMEOUT 300)

# The shared command-line parsing (ArgCursor) at its edges: a flag last without its value, a
# positive-number flag given 0, negatives, non-numbers (a gap the mutation campaign found).
if(TARGET auv-plant AND TARGET auv-replay)
  add_test(NAME cli_arg_edges
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_arg_edges.py
            $<TARGET_FILE:auv-sim> $<TARGET_FILE:auv-plant> $<TARGET_FILE:auv-replay>)
  set_tests_properties(cli_arg_edges PROPERTIES LABELS "cli" TIMEOUT 120)
endif()
