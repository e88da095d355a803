foreach(module core closures lbm dpm tfm fitting workflows)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

# The tables that docs/ pages quote agree with the data committed beside them (docs/regenerate.py).
find_program(MLF_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(MLF_DEBIAN_PYTHON)
  add_test(NAME docs_tables_match_data COMMAND ${MLF_DEBIAN_PYTHON} ${PROJECT_SOURCE_DIR}/docs/regenerate.py --check)
  set_tests_properties(docs_tables_match_data PROPERTIES LABELS unit)
endif()
