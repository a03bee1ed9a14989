qt_add_executable(deltapick-rig main.cpp)
target_link_libraries(deltapick-rig PRIVATE deltapick::rig deltapick::headless Qt6::Core deltapick::defaults)
target_compile_definitions(deltapick-rig PRIVATE DELTAPICK_VERSION="${PROJECT_VERSION}")
install(TARGETS deltapick-rig RUNTIME DESTINATION bin)
