# packaging/: what is built to ship next to the application rather than into it, and the install
# rules of the Debian package (package.cmake; layout in docs/install.md).
# firmware/: the IO-board (Arduino Uno) firmware, cross-compiled with avr-gcc.
include(GNUInstallDirs)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/firmware/CMakeLists.txt)
  add_subdirectory(firmware)
endif()

set(_app_id org.deltapick.DeltaPick)
set(_resources ${PROJECT_SOURCE_DIR}/resources)

# Desktop integration: launcher, icon, AppStream metadata. The AppStream release date is the build
# date unless given (string(TIMESTAMP) honours SOURCE_DATE_EPOCH for reproducible packages).
if(DELTAPICK_BUILD_GUI)
  set(DELTAPICK_RELEASE_DATE "" CACHE STRING
    "Release date written to the AppStream metadata (YYYY-MM-DD); empty: the build date")
  set(DELTAPICK_METAINFO_DATE "${DELTAPICK_RELEASE_DATE}")
  if(NOT DELTAPICK_METAINFO_DATE)
    string(TIMESTAMP DELTAPICK_METAINFO_DATE "%Y-%m-%d" UTC)
  endif()
  configure_file(${_resources}/desktop/${_app_id}.metainfo.xml.in
    ${CMAKE_CURRENT_BINARY_DIR}/${_app_id}.metainfo.xml @ONLY)
  install(FILES ${_resources}/desktop/${_app_id}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${_app_id}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
  install(FILES ${_resources}/icons/deltapick.svg
    DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps RENAME ${_app_id}.svg)
endif()

# Serial adapters usable by the dialout group, FTDI latency timer 1 ms. udev reads /usr/lib/udev/rules.d.
install(FILES udev/60-deltapick-serial.rules DESTINATION lib/udev/rules.d)

# An example hardware configuration (the format of docs/configuration.md, every field at its default).
install(FILES examples/hardware.json DESTINATION ${CMAKE_INSTALL_DATADIR}/deltapick/examples)
# A pam_limits snippet that allows the motion thread's real-time priority (docs/hardware-guide.md).
install(FILES examples/deltapick-realtime.conf DESTINATION ${CMAKE_INSTALL_DATADIR}/deltapick/examples)

# The user and integrator documentation.
install(FILES
    ${PROJECT_SOURCE_DIR}/README.md
    ${PROJECT_SOURCE_DIR}/docs/install.md
    ${PROJECT_SOURCE_DIR}/docs/hardware-guide.md
    ${PROJECT_SOURCE_DIR}/docs/io-board-wiring.md
    ${PROJECT_SOURCE_DIR}/docs/io-board-protocol.md
    ${PROJECT_SOURCE_DIR}/docs/configuration.md
    ${PROJECT_SOURCE_DIR}/docs/cell.md
  DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/deltapick)
