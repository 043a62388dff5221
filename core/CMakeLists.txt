# SPDX-License-Identifier: Apache-2.0
# The pure firmware core: math, observers, control laws, codecs. No I/O, no OS, no clock,
# no heap, no exceptions, no RTTI. Templates on the scalar type; core/src instantiates them for
# every scalar the project ships, so that each instantiation is compiled under the firmware
# warning set on every build.
file(GLOB AUV_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(auv_core STATIC ${AUV_CORE_SOURCES})
add_library(auv::core ALIAS auv_core)
set_target_properties(auv_core PROPERTIES EXPORT_NAME core)
target_include_directories(auv_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                           $<INSTALL_INTERFACE:include>)
target_compile_features(auv_core PUBLIC cxx_std_17)
# Eigen: the include folder found by toolchain/deps.cmake here; an installed package asks for
# Eigen's own CMake package instead (auvConfig.cmake finds it).
target_link_libraries(auv_core PUBLIC $<BUILD_INTERFACE:auv_eigen> $<INSTALL_INTERFACE:Eigen3::Eigen>)
# The fixed-size-only and no-IO Eigen settings are PRIVATE (auv_firmware_flags): a project that
# takes the core keeps its own dynamic matrices and operator<<.
auv_firmware_flags(auv_core)
