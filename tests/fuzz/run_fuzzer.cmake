# Runs one libFuzzer target for SECONDS on CORPUS (grown in the build tree) seeded from SEEDS
# (directories, read recursively), then prints the run's executions per second and coverage.
# A crash, leak, timeout or sanitizer report makes libFuzzer exit non-zero and fails the test;
# the input that caused it is kept under ARTIFACTS. The seed is fixed, so a run of the same length
# from the same corpus repeats (a finding in CI can be reproduced); longer runs explore further.
file(MAKE_DIRECTORY ${CORPUS} ${ARTIFACTS})
separate_arguments(seed_dirs UNIX_COMMAND "${SEEDS}")
execute_process(
  COMMAND ${FUZZER} -seed=1 -max_total_time=${SECONDS} -max_len=65536 -timeout=10 -rss_limit_mb=2048
          -print_final_stats=1 -artifact_prefix=${ARTIFACTS}/ ${CORPUS} ${seed_dirs}
  RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX MATCHALL "#[0-9]+[^\n]*DONE[^\n]*" done_line "${err}")
string(REGEX MATCH "stat::average_exec_per_sec: *[0-9]+" rate "${err}")
string(REGEX MATCH "stat::number_of_executed_units: *[0-9]+" runs "${err}")
message(STATUS "fuzz ${FUZZER}: ${runs}, ${rate}; ${done_line}")
if(NOT result EQUAL 0)
  string(LENGTH "${err}" n)
  math(EXPR start "${n} - 6000")
  if(start LESS 0)
    set(start 0)
  endif()
  string(SUBSTRING "${err}" ${start} -1 tail)
  message(FATAL_ERROR "libFuzzer exited with ${result}; the input is under ${ARTIFACTS}\n${tail}")
endif()
