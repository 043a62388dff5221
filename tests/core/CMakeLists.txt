# Unit suites of the firmware core (core/). One executable, one suite file per module.
auv_add_cpputest(
  NAME test_core
  SOURCES
    test_leso.cpp
  LIBS auv_core
  LABELS core)
