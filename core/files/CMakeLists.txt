# core/files: writing files atomically (QSaveFile, flushed and checked before the rename).
deltapick_add_core_library(files
  SOURCES
    atomic_file.h atomic_file.cpp
  LINKS Qt6::Core)
