# SPDX-License-Identifier: Apache-2.0
# Benchmark images (instruction counts per control step under the QEMU TCG plugin; see
# bench_main.cpp). m4f: float with portable_math (auv-bench) and with newlib's float functions
# (auv-bench-libm). m3: Q16.16 (auv-bench) and float soft-float with either math
# (auv-bench-float, auv-bench-float-libm) for comparison.
if(NOT (CMAKE_CROSSCOMPILING AND AUV_BOARD MATCHES "^mps2-"))
  return()
endif()
include(FirmwareImage)

set(_auv_bench_libs auv_selftest_data auv_app auv_hal_memory auv_core)
# -fcallgraph-info=su: GCC's .ci call graph for tools/stack-usage.py's cross-check; of the bench's
# own translation unit (where every template of the control step is instantiated), and with
# link-time optimisation (AUV_FIRMWARE_LTO) of the link's partitions (IMAGE.ltransN.ltrans.ci),
# where the code is generated.
function(_auv_bench name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "DEFS")
  firmware_target_image(${name} SOURCES bench_main.cpp LIBS ${_auv_bench_libs})
  target_compile_options(${name} PRIVATE -fcallgraph-info=su)
  target_link_options(${name} PRIVATE -fcallgraph-info=su)
  if(arg_DEFS)
    target_compile_definitions(${name} PRIVATE ${arg_DEFS})
  endif()
endfunction()

if(AUV_BOARD STREQUAL "mps2-an385")
  _auv_bench(auv-bench DEFS AUV_SELFTEST_FIXED)
  _auv_bench(auv-bench-float)
  _auv_bench(auv-bench-float-libm DEFS AUV_FLOAT_MATH_LIBM)
else()
  _auv_bench(auv-bench)
  _auv_bench(auv-bench-libm DEFS AUV_FLOAT_MATH_LIBM)
endif()
