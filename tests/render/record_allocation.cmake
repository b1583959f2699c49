# Recording allocates nothing per draw (RecordAllocation.*): its own binary, because it replaces
# the global operator new to count heap allocations.
specula_test(test_record_allocation
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/record_allocation_test.cpp ${CMAKE_CURRENT_LIST_DIR}/render_test_support.cpp
  DEPS specula_render fmt::fmt)
