# cmake -DOBJDUMP=objdump -DLIBRARY=libspecula_raytrace.a -P check_packet_kernel_code.cmake:
# checks the machine code of the raytrace library, whose packet kernels are compiled for AVX2 and
# AVX-512F (packet_kernel_begin.h) in a library built for baseline x86-64. Fails when
#  - any instruction is a fused multiply-add: AVX-512F has FMA, and a fused multiply-add rounds
#    differently from shade_surface's separate multiply and add (-ffp-contract=off must keep the
#    compiler from fusing any);
#  - any function outside those kernels' namespaces holds an AVX instruction (VEX or EVEX encoded: its
#    mnemonic begins with v): a shared header's inline function emitted with a kernel's
#    instruction set could be the copy the linker keeps, and the binary would stop on a CPU
#    without it;
#  - an AVX-512 or AVX2 entry point holds no 512-bit or 256-bit operand (it would not be the code
#    this check means).
cmake_policy(SET CMP0057 NEW)  # if(IN_LIST) in a -P script
execute_process(COMMAND "${OBJDUMP}" -d --no-show-raw-insn "${LIBRARY}" OUTPUT_VARIABLE listing RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "${OBJDUMP} -d ${LIBRARY} failed: ${result}")
endif()
# Mangled names (no -C): they hold no character that a CMake list would read specially.
string(REGEX MATCHALL "[0-9a-f]+ <[A-Za-z0-9_.$]+>:\n([^\n]+\n)*" functions "${listing}")
set(wide_elsewhere "")
set(fused "")
set(zmm_count 0)
set(wide_entries "")
foreach(function ${functions})
  string(REGEX MATCH "<([^>]+)>" name "${function}")
  set(name "${CMAKE_MATCH_1}")
  string(REGEX MATCHALL "\tvfn?m(add|sub)[a-z0-9]*" function_fused "${function}")
  if(function_fused)
    list(APPEND fused "${name}")
  endif()
  if(name MATCHES "packet_kernel(4avx2|6avx512)")
    # Each AVX2 entry point holds 256-bit operands (it would not be the code this check means).
    if(name MATCHES "4avx2(12shade_packet|13resolve_lanes)")
      set(entry "${CMAKE_MATCH_1}")
      if(function MATCHES "%ymm")
        list(APPEND wide_entries "avx2${entry}")
      endif()
    endif()
    if(name MATCHES "avx512")
      string(REGEX MATCHALL "%zmm" zmm "${function}")
      list(LENGTH zmm function_zmm)
      math(EXPR zmm_count "${zmm_count} + ${function_zmm}")
      # Each kernel entry point by its mangled name's tail: shade_packet, resolve_lanes.
      foreach(entry 12shade_packet 13resolve_lanes)
        if(name MATCHES "6avx512${entry}" AND function_zmm GREATER 0)
          list(APPEND wide_entries "${entry}")
        endif()
      endforeach()
    endif()
  elseif(function MATCHES "\tv[a-z]")
    list(APPEND wide_elsewhere "${name}")
  endif()
endforeach()
list(LENGTH functions function_count)
if(fused)
  list(JOIN fused ", " fused_text)
  message(FATAL_ERROR "${LIBRARY}: fused multiply-adds in ${fused_text}")
endif()
if(wide_elsewhere)
  list(JOIN wide_elsewhere ", " wide_text)
  message(FATAL_ERROR "${LIBRARY}: AVX instructions outside the packet kernels, in ${wide_text}")
endif()
foreach(entry 12shade_packet 13resolve_lanes)
  if(NOT entry IN_LIST wide_entries)
    message(FATAL_ERROR "${LIBRARY}: no AVX-512 kernel ${entry} with 512-bit operands among ${function_count} functions")
  endif()
  if(NOT "avx2${entry}" IN_LIST wide_entries)
    message(FATAL_ERROR "${LIBRARY}: no AVX2 kernel ${entry} with 256-bit operands among ${function_count} functions")
  endif()
endforeach()
message(STATUS "${LIBRARY}: ${function_count} functions, no fused multiply-add, AVX only in the packet kernels "
               "(${zmm_count} 512-bit operands in the AVX-512 ones)")
