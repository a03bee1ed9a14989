# The deltapick executable: main() and metadata only; everything else lives in deltapick::ui and core.
qt_add_executable(deltapick main.cpp)
target_link_libraries(deltapick PRIVATE deltapick::ui deltapick::defaults)
install(TARGETS deltapick RUNTIME DESTINATION bin)
