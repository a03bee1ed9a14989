cmake_minimum_required(VERSION 3.25)
project(DeltaPick VERSION 0.1.0
        DESCRIPTION "Operator application for camera-guided 4-DOF delta pickers"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(DELTAPICK_WERROR "Treat compiler warnings as errors" OFF)
option(DELTAPICK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DELTAPICK_BUILD_TESTS "Build the QtTest suite" ON)
option(DELTAPICK_BUILD_GUI "Build the Qt Widgets user interface and the deltapick application" ON)

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Test SerialPort SerialBus Network Sql)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
if(DELTAPICK_BUILD_GUI)
  # The window's plots (Qt Charts) and its translations (.ts → .qm with lrelease at build time).
  find_package(Qt6 6.4 REQUIRED COMPONENTS Charts LinguistTools)
endif()
qt_standard_project_setup()

include(cmake/DeltaPickWarnings.cmake)

add_subdirectory(core)
if(DELTAPICK_BUILD_GUI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)

if(DELTAPICK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/packaging/CMakeLists.txt)
  add_subdirectory(packaging)
endif()
# The Debian package (cpack -G DEB): last, so that it sees every install rule.
include(packaging/package.cmake)
