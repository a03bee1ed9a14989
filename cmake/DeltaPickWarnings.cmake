# Project-wide compile settings applied per target through deltapick_target_defaults().
add_library(deltapick_defaults INTERFACE)
add_library(deltapick::defaults ALIAS deltapick_defaults)
target_compile_options(deltapick_defaults INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Woverloaded-virtual -Wconversion -Wsign-conversion -Wnull-dereference -Wdouble-promotion
  -Wformat=2 -Wimplicit-fallthrough)
if(DELTAPICK_WERROR)
  target_compile_options(deltapick_defaults INTERFACE -Werror)
endif()
target_compile_definitions(deltapick_defaults INTERFACE
  QT_NO_CONTEXTLESS_CONNECT QT_NO_CAST_FROM_ASCII QT_NO_URL_CAST_FROM_STRING
  QT_NO_NARROWING_CONVERSIONS_IN_CONNECT EIGEN_MPL2_ONLY)
if(DELTAPICK_SANITIZE)
  target_compile_options(deltapick_defaults INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(deltapick_defaults INTERFACE -fsanitize=address,undefined)
endif()
