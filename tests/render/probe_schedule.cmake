# Probe update scheduling (names ProbeSchedule*): faces per frame for every policy over animated
# frames, against each policy's definition; which probes a visible mirror reads. CPU only.
specula_test(test_probe_schedule SOURCES ${CMAKE_CURRENT_LIST_DIR}/probe_schedule_test.cpp DEPS specula_render)
