# SPDX-License-Identifier: Apache-2.0
# The one warning set of the project (STYLE.md "Build"). Apply with auv_firmware_flags(target)
# to everything in core/, hal/ and firmware/; host-only code gets auv_host_flags(target).

set(AUV_FIRMWARE_WARNINGS
  -Wall -Wextra -Werror -pedantic -Wconversion -Wsign-conversion -Wdouble-promotion
  -Wshadow -Wundef -Wold-style-cast)

function(auv_firmware_flags target)
  get_target_property(_type ${target} TYPE)
  if(_type STREQUAL "INTERFACE_LIBRARY")
    set(_scope INTERFACE)
  else()
    set(_scope PRIVATE)
  endif()
  target_compile_options(${target} ${_scope}
    $<$<COMPILE_LANGUAGE:CXX>:${AUV_FIRMWARE_WARNINGS} -fno-exceptions -fno-rtti>
    $<$<COMPILE_LANGUAGE:C>:-Wall -Wextra -Werror>)
  # Fixed-size Eigen only: any dynamic allocation inside Eigen is a hard error.
  target_compile_definitions(${target} ${_scope} EIGEN_NO_MALLOC EIGEN_NO_IO)
endfunction()

function(auv_host_flags target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror -Wshadow)
endfunction()
