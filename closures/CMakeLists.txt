mlf_add_module(closures
  SOURCES
    drag_law.cpp
    ktgf/ktgf_set.cpp
    ktgf/closure_file.cpp
  DEPENDS
    mlf::core)
