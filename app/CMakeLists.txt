# Executables: main() and metadata only; everything else lives in the libraries.
add_subdirectory(deltapick-rig)

if(DELTAPICK_BUILD_GUI)
  # The deltapick operator application.
  qt_add_executable(deltapick main.cpp)
  target_link_libraries(deltapick PRIVATE deltapick::ui deltapick::defaults)
  install(TARGETS deltapick RUNTIME DESTINATION bin)
endif()
