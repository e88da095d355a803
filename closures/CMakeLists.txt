mlf_add_module(closures
  SOURCES
    drag_law.cpp
  DEPENDS
    mlf::core)
