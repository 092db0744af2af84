# Unit tests of the kernel's core parts, one executable per part.
fais_add_unit_test(NAME fais_kernel_los_tests SOURCES test_line_of_sight.cpp LIBS fais::kernel_los fais::gis_core)
fais_add_unit_test(NAME fais_kernel_comms_tests SOURCES test_comms_model.cpp LIBS fais::kernel_comms fais::gis_core)
fais_add_unit_test(NAME fais_kernel_traffic_tests SOURCES test_traffic.cpp LIBS fais::kernel_traffic fais::gis_core)
fais_add_unit_test(NAME fais_kernel_record_tests SOURCES test_run_record.cpp LIBS fais::kernel_record)
