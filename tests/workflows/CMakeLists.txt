# The mlf command line: exit statuses, strict input, and the files a run writes.
mlf_add_cli_test(cli_drag_eval_bvk COMMAND drag eval bvk --phi 0.3 --re 100 --json LABELS unit
                 PASS_REGEX "\"F_d\":19\\.68")
mlf_add_cli_test(cli_drag_list_json COMMAND drag list --json LABELS unit PASS_REGEX "\"name\": \"koch_hill_mfix\"")
mlf_add_test(test_cli SOURCES test_cli.cpp LABELS unit DEPENDS mlf::core)
add_dependencies(test_cli mlf)
mlf_add_test(test_stage_cache_report SOURCES test_stage_cache_report.cpp LABELS unit DEPENDS mlf::workflows)
mlf_add_test(test_pipeline SOURCES test_pipeline.cpp LABELS unit DEPENDS mlf::workflows)
add_dependencies(test_pipeline mlf)
mlf_add_test(test_scene_sizing SOURCES test_scene_sizing.cpp LABELS unit DEPENDS mlf::workflows)
if(TARGET mlf_dpm AND TARGET mlf_lbm AND TARGET mlf_tfm AND TARGET mlf_fitting)
  mlf_add_test(test_pipeline_levels SOURCES test_pipeline_levels.cpp LABELS validation DEPENDS mlf::closures mlf::workflows
               TIMEOUT 300)
  add_dependencies(test_pipeline_levels mlf)
endif()
