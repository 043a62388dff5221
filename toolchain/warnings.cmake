# SPDX-License-Identifier: Apache-2.0
# The one warning set of the project (docs/architecture.md, "Build"). Apply with
# auv_firmware_flags(target) to everything in core/, hal/ and firmware/; host-only code gets
# auv_host_flags(target). Both are PRIVATE: nothing here reaches a project that links our
# libraries.

set(AUV_FIRMWARE_WARNINGS
  -Wall -Wextra -pedantic -Wconversion -Wsign-conversion -Wdouble-promotion
  -Wshadow -Wundef -Wold-style-cast)
# Fixed-size Eigen only, and no Eigen I/O: any dynamic allocation inside Eigen is a hard error.
# The firmware libraries, the firmware images, sim_host/ and tests/ are all built with these, so
# every template is compiled the same way in the repository; consumers are not.
set(AUV_FIRMWARE_EIGEN_DEFINITIONS EIGEN_NO_MALLOC EIGEN_NO_IO)
if(AUV_WARNINGS_AS_ERRORS)
  set(_auv_werror -Werror)
endif()

function(auv_firmware_flags target)
  get_target_property(_type ${target} TYPE)
  if(_type STREQUAL "INTERFACE_LIBRARY")
    message(FATAL_ERROR "auv_firmware_flags(${target}): an INTERFACE library would pass the flags on")
  endif()
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:${AUV_FIRMWARE_WARNINGS} ${_auv_werror} -fno-exceptions -fno-rtti>
    $<$<COMPILE_LANGUAGE:C>:-Wall -Wextra ${_auv_werror}>)
  target_compile_definitions(${target} PRIVATE ${AUV_FIRMWARE_EIGEN_DEFINITIONS})
endfunction()

function(auv_host_flags target)
  target_compile_options(${target} PRIVATE -Wall -Wextra ${_auv_werror} -Wshadow)
endfunction()
