add_executable(case_time_step_study time_step_study.cpp)
target_link_libraries(case_time_step_study PRIVATE sphcore GSL::gsl vv_warnings)
target_compile_definitions(case_time_step_study PRIVATE
  SPH_CASE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  VV_CASE_ELASTIC_COLUMN="$<TARGET_FILE:case_elastic_column>"
  VV_CASE_BAR_COLLAPSE="$<TARGET_FILE:case_bar_collapse>"
  VV_CASE_SIX_BLOCK="$<TARGET_FILE:case_six_block_collapse>")
add_dependencies(case_time_step_study case_elastic_column case_bar_collapse case_six_block_collapse)
# Full tier: seven time steps of three cases, about 9 min on one core (README.md here).
vv_add_case(time_step_study COMMAND case_time_step_study KIND verification TIER full TIMEOUT 7200)
