# SPDX-License-Identifier: Apache-2.0
# firmware_target_image(): one bare-metal image for the board of this build (AUV_BOARD).
#
#   include(FirmwareImage)
#   firmware_target_image(auv-selftest
#     SOURCES selftest_main.cpp ...
#     LIBS auv_core ...                # linked before the board port
#     [STACK_SIZE 16384])              # main stack in bytes (default 16 KiB)
#
# Produces <build>/.../auv-selftest.elf (plus .map). The image gets the firmware warning set,
# the board's startup code, linker script and hal implementation (console, cycle counter,
# boardInit/boardExit), and a no-heap link: any reference to malloc/free/calloc/realloc/_sbrk or
# to operator new/delete fails the link with "undefined reference to `__wrap_<symbol>'".
# After the link it prints flash/RAM (arm-none-eabi-size) and runs tools/check-image.sh, which
# fails the build if soft-double helpers or heap symbols ended up in the image.
# Run it with: tools/run-qemu.sh --board an386 build/m4f/.../auv-selftest.elf
#
# In a host build (not cross-compiling) the function does nothing, so firmware folders may
# call it unconditionally.

# Every symbol through which heap memory can be obtained or released (size_t is unsigned int,
# mangled 'j', on arm-none-eabi).
set(AUV_HEAP_SYMBOLS
  malloc free calloc realloc reallocarray memalign aligned_alloc posix_memalign valloc pvalloc
  _malloc_r _free_r _calloc_r _realloc_r _memalign_r _sbrk _sbrk_r
  _Znwj _Znaj _ZnwjRKSt9nothrow_t _ZnajRKSt9nothrow_t
  _ZnwjSt11align_val_t _ZnajSt11align_val_t
  _ZnwjSt11align_val_tRKSt9nothrow_t _ZnajSt11align_val_tRKSt9nothrow_t
  _ZdlPv _ZdaPv _ZdlPvj _ZdaPvj _ZdlPvRKSt9nothrow_t _ZdaPvRKSt9nothrow_t
  _ZdlPvSt11align_val_t _ZdaPvSt11align_val_t _ZdlPvjSt11align_val_t _ZdaPvjSt11align_val_t
  _ZdlPvSt11align_val_tRKSt9nothrow_t _ZdaPvSt11align_val_tRKSt9nothrow_t)

set(AUV_FIRMWARE_IMAGE_SOURCE_DIR ${CMAKE_CURRENT_LIST_DIR}/..)
if(CMAKE_CROSSCOMPILING)
  find_program(AUV_ARM_SIZE arm-none-eabi-size REQUIRED)
endif()

function(firmware_target_image name)
  if(NOT CMAKE_CROSSCOMPILING)
    return()
  endif()
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "STACK_SIZE" "SOURCES;LIBS")
  if(arg_UNPARSED_ARGUMENTS OR NOT arg_SOURCES)
    message(FATAL_ERROR "firmware_target_image(${name} SOURCES ... [LIBS ...] [STACK_SIZE n]): "
                        "bad arguments '${arg_UNPARSED_ARGUMENTS}'")
  endif()
  if(NOT AUV_BOARD MATCHES "^mps2-an38[56]$")
    message(FATAL_ERROR "firmware_target_image: AUV_BOARD='${AUV_BOARD}' is not a supported board "
                        "(mps2-an385, mps2-an386); use the m3 or m4f preset")
  endif()
  set(_root ${AUV_FIRMWARE_IMAGE_SOURCE_DIR})
  set(_ldir ${_root}/firmware/board/mps2/linker)

  add_executable(${name} ${arg_SOURCES})
  set_target_properties(${name} PROPERTIES SUFFIX ".elf")
  auv_firmware_flags(${name})
  # The board port last, so that the libraries' references to the hal are resolved by it.
  target_link_libraries(${name} PRIVATE ${arg_LIBS} auv_board_mps2)

  list(TRANSFORM AUV_HEAP_SYMBOLS PREPEND "-Wl,--wrap=" OUTPUT_VARIABLE _wrap)
  target_link_options(${name} PRIVATE
    -nostartfiles
    -L${_ldir} -T${_ldir}/${AUV_BOARD}.ld
    -Wl,-Map=$<TARGET_FILE_DIR:${name}>/${name}.map
    -Wl,--no-warn-rwx-segments
    ${_wrap})
  if(arg_STACK_SIZE)
    target_link_options(${name} PRIVATE -Wl,--defsym=__stack_size__=${arg_STACK_SIZE})
  endif()
  set_property(TARGET ${name} APPEND PROPERTY LINK_DEPENDS
    ${_ldir}/${AUV_BOARD}.ld ${_ldir}/mps2-sections.ld)

  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${AUV_ARM_SIZE} $<TARGET_FILE:${name}>
    COMMAND ${_root}/tools/check-image.sh $<TARGET_FILE:${name}>
    VERBATIM)
endfunction()
