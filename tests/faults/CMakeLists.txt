# The fault matrix (docs/reliability.md, "Fault matrix"): faults injected into the virtual cell while it
# produces, each measured for its time to the safe state, the operator's message, recovery and the data
# left behind. Three executables, each well under 120 s:
#   test_fault_matrix_drives    the drives: CRC noise, silent drive, drive alarm, following error,
#                               encoder jump, e-stop mid-move, a NaN trajectory, an unreachable part
#   test_fault_matrix_io        the IO board (reset, the PC going silent), the camera (lost, frozen),
#                               a stalled conveyor
#   test_fault_matrix_files     broken configuration, SIGKILL while saving, the IO board unplugged
# Set DELTAPICK_FAULT_MATRIX_JSON=/path/file.json to collect every row as JSON.
include(${PROJECT_SOURCE_DIR}/packaging/firmware/io-board-toolchain.cmake)
if(NOT DELTAPICK_IO_FIRMWARE_AVAILABLE OR NOT TARGET deltapick_headless)
  message(STATUS "fault matrix: skipped (needs the IO-board firmware and core/headless)")
  return()
endif()

# The child process the kill test SIGKILLs while it saves.
add_executable(fault_save_writer fault_save_writer.cpp save_variants.h)
target_link_libraries(fault_save_writer PRIVATE deltapick::config deltapick::vision Qt6::Core deltapick::defaults)
target_include_directories(fault_save_writer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})

deltapick_add_test(NAME test_fault_matrix_files
  SOURCES test_fault_matrix_files.cpp fault_matrix_table.h save_variants.h ${PROJECT_SOURCE_DIR}/tests/io/io_sim_fixture.h
  LIBS deltapick::config deltapick::vision deltapick::io deltapick::rig_ioboard LABELS integration TIMEOUT 120)
add_dependencies(test_fault_matrix_files fault_save_writer io_board_firmware)

if(TARGET deltapick_teach)
  foreach(_t fault_save_writer test_fault_matrix_files)
    target_link_libraries(${_t} PRIVATE deltapick::teach)
    target_compile_definitions(${_t} PRIVATE DELTAPICK_FAULTS_HAVE_TEACH)
  endforeach()
endif()

foreach(_part drives io)
  deltapick_add_test(NAME test_fault_matrix_${_part}
    SOURCES test_fault_matrix_${_part}.cpp cell_fault_harness.h fault_matrix_table.h
    LIBS deltapick::headless LABELS integration TIMEOUT 200)
  add_dependencies(test_fault_matrix_${_part} io_board_firmware)
endforeach()

# libsimavr 1.6 leaks its IRQ pool on avr_terminate() (see tests/io).
set_property(TEST test_fault_matrix_files test_fault_matrix_drives test_fault_matrix_io APPEND PROPERTY ENVIRONMENT
  "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/io/lsan-simavr.supp")
