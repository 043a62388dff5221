# SPDX-License-Identifier: Apache-2.0
# The mutation campaign (tools/mutate.py, catalogue in tools/mutants/, docs/mutation.md).
#
# mutation.catalogue (default set, < 1 s): every mutant's pattern is still in the code and every
# module is covered, so the catalogue is kept current with the code it mutates.
# mutation.smoke (default set, about 1 to 2 minutes): a handful of cheap mutants (one source file
# each, four test executables) that must be killed and one that must survive as equivalent; it
# proves the campaign's machinery (tree copy, incremental rebuild, suite, verdicts) end to end.
# mutation.campaign (label `mutation`, only with -C mutation; hours on 2 cores): the whole
# catalogue against the fast suite, failing below a 95 % kill rate:
#   ctest --test-dir build/host -C mutation -L '^mutation$'
# Its scratch trees and report stay in this folder's campaign/ (a rerun is incremental).
set(_mutate ${PROJECT_SOURCE_DIR}/tools/mutate.py)
set(_py /usr/bin/python3)

add_test(NAME mutation.catalogue COMMAND ${_py} ${_mutate} --check)
set_tests_properties(mutation.catalogue PROPERTIES LABELS "mutation_smoke" TIMEOUT 60)

set(_smoke_kill e2e.counter15,e2e.delta_edge,p.status_mode_limit,scn.duplicates,scn.comment)
set(_smoke_equivalent e2e.max_delta_cap)
add_test(NAME mutation.smoke
  COMMAND ${_py} ${_mutate} --jobs 1 --only ${_smoke_kill},${_smoke_equivalent}
          --targets test_protocol,test_protocol_bounds,test_sim,test_sim_parser_bounds
          --tests "^test_(protocol|protocol_bounds|sim|sim_parser_bounds)$" --min-kill-rate 100
          --timeout 120 --work ${CMAKE_CURRENT_BINARY_DIR}/smoke)
set_tests_properties(mutation.smoke PROPERTIES LABELS "mutation_smoke" TIMEOUT 900)

add_test(NAME mutation.campaign
  COMMAND ${_py} ${_mutate} --work ${CMAKE_CURRENT_BINARY_DIR}/campaign
  CONFIGURATIONS mutation)
set_tests_properties(mutation.campaign PROPERTIES LABELS "mutation" TIMEOUT 86400)
