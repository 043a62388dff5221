# Target checks: the portable float math, and (with the cross toolchain and QEMU) the self-test
# and benchmark images of the m4f / m3 presets run under QEMU against a host reference.
auv_add_cpputest(NAME test_portable_math SOURCES test_portable_math.cpp LIBS auv_core
  LABELS target_math)
