add_executable(case_column_collapse column_collapse.cpp)
target_link_libraries(case_column_collapse PRIVATE sphcore vv_warnings)
target_compile_definitions(case_column_collapse PRIVATE SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SPH_CASE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
# Quick: a = 0.5-8 at 4 mm and a = 0.5-2 at 2 mm (README "Cost"). Full: 4, 2 and 1 mm for every a
# and the three-grid GCI; two threads (the a = 8 column at 1 mm has 80,000 particles).
vv_add_case(column_collapse COMMAND case_column_collapse KIND stability TIER quick TIMEOUT 1500)
vv_add_case(column_collapse_full COMMAND case_column_collapse KIND stability TIER full TIMEOUT 36000 THREADS 2)
