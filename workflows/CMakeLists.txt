mlf_add_module(workflows
  SOURCES
    case_schema.cpp
    drag_compare.cpp
    pipeline.cpp
    pipeline_report.cpp
    plotting.cpp
    report.cpp
    scene_sizing.cpp
    stage_cache.cpp
    stages.cpp
  DEPENDS
    mlf::core mlf::closures)
target_compile_definitions(mlf_workflows PRIVATE MLF_PLOT_SCRIPT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/plots")

add_executable(mlf
  main.cpp
  cli_case.cpp
  cli_drag.cpp)
target_link_libraries(mlf PRIVATE mlf::workflows CLI11::CLI11)
set_target_properties(mlf PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Each module joins the program when it exists: its library, its case tables, its stage and its
# commands (workflows/cli_<module>.cpp), switched on by MLF_HAVE_<MODULE>.
foreach(module lbm fitting dpm tfm)
  if(TARGET mlf_${module})
    string(TOUPPER ${module} upper)
    target_link_libraries(mlf_workflows PUBLIC mlf::${module})
    target_compile_definitions(mlf_workflows PUBLIC MLF_HAVE_${upper})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli_${module}.cpp)
      target_sources(mlf PRIVATE cli_${module}.cpp)
      target_compile_definitions(mlf PRIVATE MLF_HAVE_${upper}_CLI)
    endif()
  endif()
endforeach()
if(TARGET mlf_dpm AND TARGET mlf_tfm)
  target_sources(mlf_workflows PRIVATE levels.cpp)
endif()
