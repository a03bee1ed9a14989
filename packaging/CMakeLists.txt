# packaging/: what is built to ship next to the application rather than into it.
# firmware/: the IO-board (Arduino Uno) firmware, cross-compiled with avr-gcc.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/firmware/CMakeLists.txt)
  add_subdirectory(firmware)
endif()
