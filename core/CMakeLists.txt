# core/: the libraries of DeltaPick. No QtWidgets here (Qt Core, Network, SerialPort, SerialBus and Sql
# are fine). One sub-folder, one static library per subsystem; deltapick::core links them all.

# deltapick_add_core_library(NAME SOURCES ... [QT components] [LINKS targets])
function(deltapick_add_core_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINKS" ${ARGN})
  add_library(deltapick_${name} STATIC ${ARG_SOURCES})
  add_library(deltapick::${name} ALIAS deltapick_${name})
  target_include_directories(deltapick_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(deltapick_${name} PUBLIC ${ARG_LINKS} PRIVATE deltapick::defaults)
  set_target_properties(deltapick_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(deltapick_core INTERFACE deltapick_${name})
endfunction()

add_library(deltapick_core INTERFACE)
add_library(deltapick::core ALIAS deltapick_core)

# Subsystems, in dependency order. A folder joins the build once it has a CMakeLists.txt.
foreach(subsystem files platform kinematics motion config control modbus drives drivebus rig io vision production cell teach headless)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${subsystem}/CMakeLists.txt)
    add_subdirectory(${subsystem})
  endif()
endforeach()
