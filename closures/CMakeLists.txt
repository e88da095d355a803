mlf_add_module(closures
  SOURCES
    drag_law.cpp
    ktgf/ktgf_set.cpp
    ktgf/closure_file.cpp
    drag/fitted_drag.cpp
    drag/drag_span.cpp
    drag/fitted_law_check.cpp
    drag/forms/expression_form.cpp
  DEPENDS
    mlf::core)
# muparser evaluates fitted expression laws (closures/drag/forms/expression_form.hpp says why here).
target_link_libraries(mlf_closures PRIVATE muparser::muparser)
