add_executable(case_slope_rest slope_rest.cpp)
target_link_libraries(case_slope_rest PRIVATE sphcore vv_warnings)
target_compile_definitions(case_slope_rest PRIVATE SPH_CASE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
# Quick: the 12 and 16 deg faces at 5 mm (two ~1,100-particle runs, about a minute each). Full: the
# 16 deg face's step and spacing study.
vv_add_case(slope_rest COMMAND case_slope_rest KIND stability TIER quick TIMEOUT 900)
vv_add_case(slope_rest_full COMMAND case_slope_rest KIND stability TIER full TIMEOUT 3600)
