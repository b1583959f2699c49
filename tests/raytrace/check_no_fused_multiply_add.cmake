# cmake -DOBJDUMP=objdump -DLIBRARY=libspecula_raytrace.a -P check_no_fused_multiply_add.cmake:
# fails when any instruction of the library is a fused multiply-add. The packet kernels are
# compiled for AVX2 and AVX-512F, which have FMA; a fused multiply-add in them would round
# differently from shade_surface's separate multiply and add, so -ffp-contract=off must keep the
# compiler from fusing any. Also fails when the AVX-512 kernel holds no 512-bit instruction (it
# would not be the kernel this check means to look at).
execute_process(COMMAND "${OBJDUMP}" -d -C --no-show-raw-insn "${LIBRARY}" OUTPUT_VARIABLE listing RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "${OBJDUMP} -d ${LIBRARY} failed: ${result}")
endif()
string(REGEX MATCH "packet_kernel::avx512::shade_packet[^\n]*>:\n([^\n]+\n)+" avx512_kernel "${listing}")
string(REGEX MATCHALL "%zmm" zmm "${avx512_kernel}")
list(LENGTH zmm zmm_count)
if(zmm_count EQUAL 0)
  message(FATAL_ERROR "${LIBRARY}: no AVX-512 packet kernel with 512-bit instructions found")
endif()
string(REGEX MATCHALL "\n[^\n]*\tvfn?m(add|sub)[^\n]*" fused "${listing}")
list(LENGTH fused fused_count)
if(fused_count GREATER 0)
  list(GET fused 0 first)
  string(STRIP "${first}" first)
  message(FATAL_ERROR "${LIBRARY}: ${fused_count} fused multiply-adds, the first: ${first}")
endif()
message(STATUS "${LIBRARY}: no fused multiply-add; the AVX-512 kernel has ${zmm_count} 512-bit operands")
