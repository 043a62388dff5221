# SPDX-License-Identifier: Apache-2.0
# The pure firmware core: math, observers, control laws, codecs. No I/O, no OS, no clock,
# no heap, no exceptions, no RTTI. Templates on the scalar type; core/src instantiates them for
# every scalar the project ships, so that each instantiation is compiled under the firmware
# warning set on every build.
file(GLOB AUV_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(auv_core STATIC ${AUV_CORE_SOURCES})
target_include_directories(auv_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(auv_core PUBLIC auv_eigen)
auv_firmware_flags(auv_core)
target_compile_definitions(auv_core PUBLIC EIGEN_NO_MALLOC EIGEN_NO_IO)
